"""The scenario's local East-North-Up frame and its link to WGS-84 geodetic coordinates."""

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
import pymap3d

from harness.geodesy import (
    WGS84_A_M,
    WGS84_E2,
    WGS84_F,
    geodetic_to_ecef_m,
    local_enu_to_ecef,
)

__all__ = [
    "WGS84_A_M",
    "WGS84_E2",
    "WGS84_F",
    "EnuFrame",
    "geodetic_to_ecef_m",
    "local_enu_to_ecef",
]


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
    _origin: tuple[float, float, float] = field(init=False, repr=False, compare=False)
    _rows: tuple[tuple[float, float, float], ...] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        # The origin's ECEF position and the ECEF → ENU rotation, computed once (pymap3d,
        # the reference), and kept as plain floats for the per-tick conversions.
        origin = np.array(pymap3d.geodetic2ecef(self.lat0_deg, self.lon0_deg, self.alt0_m))
        columns = [pymap3d.uvw2enu(*axis, self.lat0_deg, self.lon0_deg) for axis in np.eye(3)]
        rotation = np.array(columns, dtype=float).T
        object.__setattr__(self, "_origin_ecef_m", origin)
        object.__setattr__(self, "_ecef_to_enu", rotation)
        object.__setattr__(self, "_origin", tuple(float(x) for x in origin))
        object.__setattr__(self, "_rows", tuple(tuple(float(x) for x in row) for row in rotation))

    def enu_xyz(self, lat_deg: float, lon_deg: float, alt_m: float) -> tuple[float, float, float]:
        """Geodetic position to ENU (east, north, up) [m], as three floats."""
        x, y, z = geodetic_to_ecef_m(lat_deg, lon_deg, alt_m)
        ox, oy, oz = self._origin
        dx, dy, dz = x - ox, y - oy, z - oz
        (a, b, c), (d, e, f), (g, h, i) = self._rows
        return a * dx + b * dy + c * dz, d * dx + e * dy + f * dz, g * dx + h * dy + i * dz

    def local_xyz(
        self, e_local: float, n_local: float, u_local: float, lat_deg: float, lon_deg: float
    ) -> tuple[float, float, float]:
        """A vector given in the local ENU frame at (lat, lon) rotated into this frame, as
        three floats (same unit)."""
        dx, dy, dz = local_enu_to_ecef(e_local, n_local, u_local, lat_deg, lon_deg)
        (a, b, c), (d, e, f), (g, h, i) = self._rows
        return a * dx + b * dy + c * dz, d * dx + e * dy + f * dz, g * dx + h * dy + i * dz

    def position_and_vectors(
        self,
        lat_deg: float,
        lon_deg: float,
        alt_m: float,
        vectors: tuple[tuple[float, float, float], ...],
    ) -> tuple[tuple[float, float, float], ...]:
        """A geodetic position in this frame and vectors given in the local ENU frame there
        rotated into this frame, in one pass: :meth:`enu_xyz` followed by :meth:`local_xyz`
        for each vector, with the same arithmetic (the sines and cosines of the latitude and
        longitude computed once: the per-tick state read).

        Parameters
        ----------
        lat_deg, lon_deg, alt_m : float
            Geodetic position [deg, deg, m].
        vectors : tuple of (east, north, up) tuples
            Vectors in the local ENU frame at that position (any unit).

        Returns
        -------
        tuple of (x, y, z) tuples
            The position [m], then each vector (same unit), in this frame.
        """
        lat, lon = math.radians(lat_deg), math.radians(lon_deg)
        slat, clat, slon, clon = math.sin(lat), math.cos(lat), math.sin(lon), math.cos(lon)
        n = WGS84_A_M / math.sqrt(1.0 - WGS84_E2 * slat * slat)
        ox, oy, oz = self._origin
        dx = (n + alt_m) * clat * clon - ox
        dy = (n + alt_m) * clat * slon - oy
        dz = (n * (1.0 - WGS84_E2) + alt_m) * slat - oz
        (a, b, c), (d, e, f), (g, h, i) = self._rows
        out = [(a * dx + b * dy + c * dz, d * dx + e * dy + f * dz, g * dx + h * dy + i * dz)]
        for ve, vn, vu in vectors:
            t = clat * vu - slat * vn
            dx, dy, dz = clon * t - slon * ve, slon * t + clon * ve, slat * vu + clat * vn
            out.append(
                (a * dx + b * dy + c * dz, d * dx + e * dy + f * dz, g * dx + h * dy + i * dz)
            )
        return tuple(out)

    def to_enu(self, lat_deg: float, lon_deg: float, alt_m: float) -> np.ndarray:
        """Geodetic position to ENU [m], shape (3,)."""
        return np.array(self.enu_xyz(lat_deg, lon_deg, alt_m))

    def local_to_enu(self, v_local_enu: np.ndarray, lat_deg: float, lon_deg: float) -> np.ndarray:
        """Rotate a vector given in the local ENU frame at (lat, lon) into this frame."""
        e, n, u = (float(x) for x in v_local_enu)
        return np.array(self.local_xyz(e, n, u, lat_deg, lon_deg))

    def enu_to_local(
        self, v_enu: np.ndarray, lat_deg: np.ndarray, lon_deg: np.ndarray
    ) -> np.ndarray:
        """Rotate vectors given in this frame into the local ENU frame at each (lat, lon),
        the inverse of :meth:`local_to_enu` (whose north is true north there).

        Parameters
        ----------
        v_enu : numpy.ndarray
            Vectors in this frame, shape (K, 3) (any unit).
        lat_deg, lon_deg : numpy.ndarray
            Where each local frame is [deg], shape (K,).

        Returns
        -------
        numpy.ndarray
            The vectors' local east, north, up components, shape (K, 3) (same unit).
        """
        ecef = np.asarray(v_enu, dtype=float).reshape(-1, 3) @ self._ecef_to_enu  # R^T v
        lat, lon = np.radians(np.asarray(lat_deg)), np.radians(np.asarray(lon_deg))
        slat, clat, slon, clon = np.sin(lat), np.cos(lat), np.sin(lon), np.cos(lon)
        x, y, z = ecef[:, 0], ecef[:, 1], ecef[:, 2]
        t = clon * x + slon * y
        return np.column_stack((-slon * x + clon * y, -slat * t + clat * z, clat * t + slat * z))

    def __call__(self, lat_deg: float, lon_deg: float, alt_m: float) -> np.ndarray:
        """Geodetic position to ENU [m] (the link's ``GeodeticToEnu`` protocol)."""
        return self.to_enu(lat_deg, lon_deg, alt_m)

    def to_geodetic(self, enu_m: "np.ndarray | Sequence[float]") -> tuple[float, float, float]:
        """ENU position [m] to (lat [deg], lon [deg], altitude [m])."""
        e, n, u = (float(x) for x in enu_m)
        lat, lon, alt = pymap3d.enu2geodetic(e, n, u, self.lat0_deg, self.lon0_deg, self.alt0_m)
        return float(lat), float(lon), float(alt)
