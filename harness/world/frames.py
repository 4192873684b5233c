"""The scenario's local East-North-Up frame and its link to WGS-84 geodetic coordinates."""

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pymap3d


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

    def to_enu(self, lat_deg: float, lon_deg: float, alt_m: float) -> np.ndarray:
        """Geodetic position to ENU [m], shape (3,)."""
        e, n, u = pymap3d.geodetic2enu(
            lat_deg, lon_deg, alt_m, self.lat0_deg, self.lon0_deg, self.alt0_m
        )
        return np.array([e, n, u], dtype=float)

    def __call__(self, lat_deg: float, lon_deg: float, alt_m: float) -> np.ndarray:
        """Geodetic position to ENU [m] (the link's ``GeodeticToEnu`` protocol)."""
        return self.to_enu(lat_deg, lon_deg, alt_m)

    def to_enu_many(
        self, lat_deg: np.ndarray, lon_deg: np.ndarray, alt_m: np.ndarray
    ) -> np.ndarray:
        """Geodetic positions to ENU [m], vectorised: inputs shape (N,), output (N, 3)."""
        e, n, u = pymap3d.geodetic2enu(
            lat_deg, lon_deg, alt_m, self.lat0_deg, self.lon0_deg, self.alt0_m
        )
        return np.stack([np.asarray(e), np.asarray(n), np.asarray(u)], axis=-1)

    def to_geodetic(self, enu_m: "np.ndarray | Sequence[float]") -> tuple[float, float, float]:
        """ENU position [m] to (lat [deg], lon [deg], altitude [m])."""
        e, n, u = (float(x) for x in enu_m)
        lat, lon, alt = pymap3d.enu2geodetic(e, n, u, self.lat0_deg, self.lon0_deg, self.alt0_m)
        return float(lat), float(lon), float(alt)

    def ned_to_enu(self, v_ned: np.ndarray) -> np.ndarray:
        """Rotate a local NED vector to ENU (valid near the origin: frames share the vertical)."""
        return np.array([v_ned[1], v_ned[0], -v_ned[2]], dtype=float)
