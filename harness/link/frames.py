"""Geodetic ↔ local ENU conversions for the link, behind a small protocol.

The link never imports the world: a decoder takes any ``GeodeticToEnu`` callable. ``LocalEnuFrame``
is a default implementation (WGS-84, pymap3d) about a fixed origin.
"""

import math
from dataclasses import dataclass
from typing import Protocol

import numpy as np
import pymap3d

WGS84_A_M = 6378137.0  # [m] semi-major axis
WGS84_F = 1.0 / 298.257223563  # flattening
WGS84_E2 = WGS84_F * (2.0 - WGS84_F)  # first eccentricity squared


class GeodeticToEnu(Protocol):
    """Anything that maps geodetic coordinates to the scenario's ENU frame."""

    def __call__(self, lat_deg: float, lon_deg: float, alt_m: float) -> np.ndarray:
        """Return the ENU position [m], shape (3,), of a geodetic point (deg, deg, m)."""
        ...


@dataclass(frozen=True, slots=True)
class LocalEnuFrame:
    """A local east-north-up frame tangent to the WGS-84 ellipsoid at an origin.

    Attributes
    ----------
    origin_lat_deg, origin_lon_deg : float
        Geodetic origin [deg].
    origin_alt_m : float
        Origin altitude [m]; altitudes are taken as heights above the ellipsoid.
    """

    origin_lat_deg: float
    origin_lon_deg: float
    origin_alt_m: float = 0.0

    def __call__(self, lat_deg: float, lon_deg: float, alt_m: float) -> np.ndarray:
        """Geodetic (deg, deg, m) to ENU [m], shape (3,)."""
        return self.geodetic_to_enu(lat_deg, lon_deg, alt_m)

    def geodetic_to_enu(self, lat_deg: float, lon_deg: float, alt_m: float) -> np.ndarray:
        """Geodetic (deg, deg, m) to ENU [m], shape (3,)."""
        e, n, u = pymap3d.geodetic2enu(
            lat_deg, lon_deg, alt_m, self.origin_lat_deg, self.origin_lon_deg, self.origin_alt_m
        )
        return np.array([e, n, u], dtype=np.float64)

    def enu_to_geodetic(self, enu_m: np.ndarray) -> tuple[float, float, float]:
        """ENU [m], shape (3,), to geodetic (lat [deg], lon [deg], alt [m])."""
        lat, lon, alt = pymap3d.enu2geodetic(
            float(enu_m[0]),
            float(enu_m[1]),
            float(enu_m[2]),
            self.origin_lat_deg,
            self.origin_lon_deg,
            self.origin_alt_m,
        )
        return float(lat), float(lon), float(alt)


def offset_geodetic(
    lat_deg: float, lon_deg: float, alt_m: float, d_enu_m: np.ndarray
) -> tuple[float, float, float]:
    """Move a geodetic point by a small local ENU offset.

    The offset is taken in the point's own tangent frame, using the WGS-84 meridional and
    prime-vertical radii of curvature there (exact to first order). A scenario frame whose
    origin is a distance r away is tilted by about r / 6.4e6 rad against it, so an offset
    |d| moves |d| r / 6.4e6 off in that frame: 8 mm for 50 m of noise 1 km from the origin.

    Parameters
    ----------
    lat_deg, lon_deg, alt_m : float
        Starting point [deg, deg, m].
    d_enu_m : numpy.ndarray
        Offset (east, north, up) [m], shape (3,).

    Returns
    -------
    tuple of float
        The moved point (lat [deg], lon [deg], alt [m]).
    """
    lat = math.radians(lat_deg)
    s = math.sin(lat)
    w = math.sqrt(1.0 - WGS84_E2 * s * s)
    r_meridian = WGS84_A_M * (1.0 - WGS84_E2) / w**3 + alt_m
    r_normal = WGS84_A_M / w + alt_m
    dlat = float(d_enu_m[1]) / r_meridian
    dlon = float(d_enu_m[0]) / (r_normal * max(math.cos(lat), 1e-12))
    return lat_deg + math.degrees(dlat), lon_deg + math.degrees(dlon), alt_m + float(d_enu_m[2])
