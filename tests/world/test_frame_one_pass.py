"""The state read's one-pass conversion (EnuFrame.position_and_vectors) is exactly the plain
conversions it fuses: enu_xyz for the position, local_xyz for each vector."""

import numpy as np

from harness.world.frames import EnuFrame


def test_one_pass_gives_the_plain_conversions_bit_for_bit() -> None:
    rng = np.random.default_rng(11)
    for lat0, lon0 in ((52.0, 4.7), (-33.9, 151.2), (0.0, 0.0), (69.3, -140.0)):
        frame = EnuFrame(lat0, lon0, 0.0)
        for _ in range(500):
            lat = lat0 + float(rng.uniform(-0.5, 0.5))
            lon = lon0 + float(rng.uniform(-0.5, 0.5))
            alt = float(rng.uniform(-50.0, 12000.0))
            vel = tuple(float(x) for x in rng.uniform(-300.0, 300.0, 3))
            wind = tuple(float(x) for x in rng.uniform(-30.0, 30.0, 3))
            pos, v, w = frame.position_and_vectors(lat, lon, alt, (vel, wind))  # type: ignore[arg-type]
            assert pos == frame.enu_xyz(lat, lon, alt)
            assert v == frame.local_xyz(*vel, lat, lon)
            assert w == frame.local_xyz(*wind, lat, lon)
