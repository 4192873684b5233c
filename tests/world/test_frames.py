"""The ENU frame: geodetic round trips and distances."""

import numpy as np
import pytest

from harness.world.frames import EnuFrame


@pytest.mark.parametrize(
    "enu", [(0.0, 0.0, 0.0), (15000.0, -20000.0, 3000.0), (-500.0, 40.0, 12.0)]
)
def test_enu_geodetic_round_trip_is_millimetric(enu: tuple[float, float, float]) -> None:
    frame = EnuFrame(45.5, -73.6, 0.0)
    lat, lon, alt = frame.to_geodetic(np.array(enu))
    assert np.allclose(frame.to_enu(lat, lon, alt), enu, atol=1e-3)


def test_one_minute_of_latitude_is_about_a_nautical_mile() -> None:
    frame = EnuFrame(45.0, 0.0, 0.0)
    north = frame.to_enu(45.0 + 1.0 / 60.0, 0.0, 0.0)[1]
    assert north == pytest.approx(1852.0, rel=0.005)


def test_the_plain_float_conversions_agree_with_pymap3d() -> None:
    import pymap3d

    from harness.world.frames import geodetic_to_ecef_m, local_enu_to_ecef

    rng = np.random.default_rng(3)
    for lat, lon, alt in zip(
        rng.uniform(-89, 89, 200),
        rng.uniform(-180, 180, 200),
        rng.uniform(-400, 20000, 200),
        strict=True,
    ):
        assert np.allclose(
            geodetic_to_ecef_m(lat, lon, alt), pymap3d.geodetic2ecef(lat, lon, alt), atol=1e-6
        )
        v = rng.normal(0, 100, 3)
        assert np.allclose(
            local_enu_to_ecef(*v, lat, lon), pymap3d.enu2uvw(*v, lat, lon), atol=1e-9
        )
