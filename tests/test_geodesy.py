"""The plain-float WGS-84 conversions against pymap3d, their reference: under 1 mm."""

import math

import numpy as np
import pymap3d
import pytest

from harness.geodesy import (
    ecef_to_geodetic_deg,
    geodetic_to_ecef_m,
    local_enu_to_ecef,
    offset_geodetic_deg,
)
from harness.world.frames import EnuFrame

MM = 1e-3  # [m]


def _points(n: int, seed: int) -> list[tuple[float, float, float]]:
    rng = np.random.default_rng(seed)
    return list(
        zip(
            rng.uniform(-89.9, 89.9, n).tolist(),
            rng.uniform(-180.0, 180.0, n).tolist(),
            rng.uniform(-400.0, 20000.0, n).tolist(),
            strict=True,
        )
    )


def _ecef_gap_m(a: tuple[float, float, float], b: tuple[float, float, float]) -> float:
    """Distance between two geodetic points [m], through ECEF (pymap3d)."""
    pa = np.array(pymap3d.geodetic2ecef(*a))
    pb = np.array(pymap3d.geodetic2ecef(*b))
    return float(np.linalg.norm(pa - pb))


def test_ecef_to_geodetic_matches_pymap3d_within_a_millimetre() -> None:
    for lat, lon, alt in _points(500, 1):
        xyz = geodetic_to_ecef_m(lat, lon, alt)
        mine = ecef_to_geodetic_deg(*xyz)
        ref = tuple(float(v) for v in pymap3d.ecef2geodetic(*xyz))
        assert _ecef_gap_m(mine, ref) < MM
        # And it inverts geodetic_to_ecef_m.
        assert _ecef_gap_m(mine, (lat, lon, alt)) < MM


def test_ecef_to_geodetic_on_the_axis_and_the_equator() -> None:
    b = 6356752.314245179
    assert ecef_to_geodetic_deg(0.0, 0.0, b + 100.0) == pytest.approx((90.0, 0.0, 100.0))
    assert ecef_to_geodetic_deg(0.0, 0.0, -b - 5.0) == pytest.approx((-90.0, 0.0, 5.0))
    lat, lon, alt = ecef_to_geodetic_deg(6378137.0 + 10.0, 0.0, 0.0)
    assert (lat, lon, alt) == pytest.approx((0.0, 0.0, 10.0), abs=1e-9)
    # Below the ellipsoid the height is negative.
    assert ecef_to_geodetic_deg(6378137.0 - 50.0, 0.0, 0.0)[2] == pytest.approx(-50.0)


def test_an_offset_in_the_local_frame_matches_pymap3d_within_a_millimetre() -> None:
    rng = np.random.default_rng(2)
    for lat, lon, alt in _points(300, 3):
        d = rng.normal(0.0, 200.0, 3).tolist()
        mine = offset_geodetic_deg(lat, lon, alt, *d)
        ref = tuple(float(v) for v in pymap3d.enu2geodetic(*d, lat, lon, alt))
        assert _ecef_gap_m(mine, ref) < MM


def test_a_zero_offset_returns_the_point_itself_exactly() -> None:
    for p in _points(20, 4):
        assert offset_geodetic_deg(*p, 0.0, 0.0, 0.0) == p


def test_the_frame_fast_conversions_match_pymap3d() -> None:
    frame = EnuFrame(45.5, -73.6, 20.0)
    rng = np.random.default_rng(5)
    for _ in range(300):
        lat = 45.5 + rng.uniform(-0.3, 0.3)
        lon = -73.6 + rng.uniform(-0.3, 0.3)
        alt = rng.uniform(0.0, 12000.0)
        ref = pymap3d.geodetic2enu(lat, lon, alt, 45.5, -73.6, 20.0)
        assert np.linalg.norm(np.subtract(frame.enu_xyz(lat, lon, alt), ref)) < MM
        assert np.linalg.norm(frame.to_enu(lat, lon, alt) - np.array(ref)) < MM
        v = rng.normal(0.0, 150.0, 3).tolist()
        ref_v = pymap3d.uvw2enu(*pymap3d.enu2uvw(*v, lat, lon), 45.5, -73.6)
        assert np.allclose(frame.local_xyz(*v, lat, lon), ref_v, rtol=0.0, atol=1e-9)
        assert math.isclose(
            float(np.linalg.norm(frame.local_xyz(*v, lat, lon))), float(np.linalg.norm(v))
        )


def test_local_enu_to_ecef_is_a_rotation() -> None:
    e, n, u = local_enu_to_ecef(3.0, 4.0, 12.0, 45.0, 10.0)
    assert math.sqrt(e * e + n * n + u * u) == pytest.approx(13.0)
