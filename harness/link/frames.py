"""Geodetic ↔ local ENU for the link, behind a small protocol.

The link never imports the world: a decoder takes any ``GeodeticToEnu`` callable, such as the
scenario's ``harness.world.frames.EnuFrame``.
"""

from typing import Protocol

import numpy as np

from harness.geodesy import offset_geodetic_deg


class GeodeticToEnu(Protocol):
    """Anything that maps geodetic coordinates to the scenario's ENU frame."""

    def __call__(self, lat_deg: float, lon_deg: float, alt_m: float) -> np.ndarray:
        """Return the ENU position [m], shape (3,), of a geodetic point (deg, deg, m)."""
        ...


def offset_geodetic(
    lat_deg: float, lon_deg: float, alt_m: float, d_enu_m: np.ndarray
) -> tuple[float, float, float]:
    """Move a geodetic point by an offset in its own local ENU frame (WGS-84).

    A scenario frame whose origin is a distance r away is tilted by about r / 6.4e6 rad
    against the point's frame, so an offset |d| lands |d| r / 6.4e6 off in that frame: 8 mm
    for 50 m of noise 1 km from the origin.

    Parameters
    ----------
    lat_deg, lon_deg, alt_m : float
        Starting point [deg, deg, m].
    d_enu_m : numpy.ndarray
        Offset (east, north, up) [m], shape (3,).

    Returns
    -------
    tuple of float
        The moved point (lat [deg], lon [deg], alt [m]); a zero offset returns the point
        itself, exactly (pymap3d's ``enu2geodetic`` in plain floats,
        :func:`harness.geodesy.offset_geodetic_deg`).
    """
    e, n, u = (float(x) for x in d_enu_m)
    return offset_geodetic_deg(float(lat_deg), float(lon_deg), float(alt_m), e, n, u)
