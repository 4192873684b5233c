"""The scenario's local East-North-Up frame and its link to WGS-84 geodetic coordinates."""

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
import pymap3d

WGS84_A_M = 6378137.0  # [m] semi-major axis
WGS84_F = 1.0 / 298.257223563  # flattening
WGS84_E2 = WGS84_F * (2.0 - WGS84_F)  # first eccentricity squared


def geodetic_to_ecef_m(lat_deg: float, lon_deg: float, alt_m: float) -> tuple[float, float, float]:
    """WGS-84 geodetic to ECEF [m] — pymap3d's ``geodetic2ecef`` for one point, in plain floats
    (the per-call overhead of the general version is most of a state read's cost)."""
    lat, lon = math.radians(lat_deg), math.radians(lon_deg)
    s, c = math.sin(lat), math.cos(lat)
    n = WGS84_A_M / math.sqrt(1.0 - WGS84_E2 * s * s)
    return (
        (n + alt_m) * c * math.cos(lon),
        (n + alt_m) * c * math.sin(lon),
        (n * (1.0 - WGS84_E2) + alt_m) * s,
    )


def local_enu_to_ecef(
    e: float, n: float, u: float, lat_deg: float, lon_deg: float
) -> tuple[float, float, float]:
    """A vector in the local ENU frame at (lat, lon) rotated into ECEF (pymap3d's ``enu2uvw``)."""
    lat, lon = math.radians(lat_deg), math.radians(lon_deg)
    slat, clat, slon, clon = math.sin(lat), math.cos(lat), math.sin(lon), math.cos(lon)
    t = clat * u - slat * n
    return clon * t - slon * e, slon * t + clon * e, slat * u + clat * n


@dataclass(frozen=True)
class EnuFrame:
    """A local tangent-plane frame at a geodetic origin (WGS-84).

    Attributes
    ----------
    lat0_deg, lon0_deg : float
        Origin latitude and longitude [deg].
    alt0_m : float
        Origin altitude above the ellipsoid [m].
    """

    lat0_deg: float
    lon0_deg: float
    alt0_m: float
    _origin_ecef_m: np.ndarray = field(init=False, repr=False, compare=False)
    _ecef_to_enu: np.ndarray = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        # The origin's ECEF position and the ECEF → ENU rotation, computed once.
        origin = np.array(pymap3d.geodetic2ecef(self.lat0_deg, self.lon0_deg, self.alt0_m))
        columns = [pymap3d.uvw2enu(*axis, self.lat0_deg, self.lon0_deg) for axis in np.eye(3)]
        object.__setattr__(self, "_origin_ecef_m", origin)
        object.__setattr__(self, "_ecef_to_enu", np.array(columns, dtype=float).T)

    def to_enu(self, lat_deg: float, lon_deg: float, alt_m: float) -> np.ndarray:
        """Geodetic position to ENU [m], shape (3,)."""
        ecef = np.array(geodetic_to_ecef_m(lat_deg, lon_deg, alt_m))
        enu: np.ndarray = self._ecef_to_enu @ (ecef - self._origin_ecef_m)
        return enu

    def local_to_enu(self, v_local_enu: np.ndarray, lat_deg: float, lon_deg: float) -> np.ndarray:
        """Rotate a vector given in the local ENU frame at (lat, lon) into this frame."""
        e, n, u = (float(x) for x in v_local_enu)
        out: np.ndarray = self._ecef_to_enu @ np.array(local_enu_to_ecef(e, n, u, lat_deg, lon_deg))
        return out

    def __call__(self, lat_deg: float, lon_deg: float, alt_m: float) -> np.ndarray:
        """Geodetic position to ENU [m] (the link's ``GeodeticToEnu`` protocol)."""
        return self.to_enu(lat_deg, lon_deg, alt_m)

    def to_geodetic(self, enu_m: "np.ndarray | Sequence[float]") -> tuple[float, float, float]:
        """ENU position [m] to (lat [deg], lon [deg], altitude [m])."""
        e, n, u = (float(x) for x in enu_m)
        lat, lon, alt = pymap3d.enu2geodetic(e, n, u, self.lat0_deg, self.lon0_deg, self.alt0_m)
        return float(lat), float(lon), float(alt)
