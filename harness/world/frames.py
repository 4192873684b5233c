"""The scenario's local East-North-Up frame and its link to WGS-84 geodetic coordinates."""

from collections.abc import Sequence
from dataclasses import dataclass, field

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
        ecef = np.array(pymap3d.geodetic2ecef(lat_deg, lon_deg, alt_m), dtype=float)
        enu: np.ndarray = self._ecef_to_enu @ (ecef - self._origin_ecef_m)
        return enu

    def local_to_enu(self, v_local_enu: np.ndarray, lat_deg: float, lon_deg: float) -> np.ndarray:
        """Rotate a vector given in the local ENU frame at (lat, lon) into this frame."""
        uvw = np.array(pymap3d.enu2uvw(*v_local_enu, lat_deg, lon_deg), dtype=float)
        out: np.ndarray = self._ecef_to_enu @ uvw
        return out

    def __call__(self, lat_deg: float, lon_deg: float, alt_m: float) -> np.ndarray:
        """Geodetic position to ENU [m] (the link's ``GeodeticToEnu`` protocol)."""
        return self.to_enu(lat_deg, lon_deg, alt_m)

    def to_geodetic(self, enu_m: "np.ndarray | Sequence[float]") -> tuple[float, float, float]:
        """ENU position [m] to (lat [deg], lon [deg], altitude [m])."""
        e, n, u = (float(x) for x in enu_m)
        lat, lon, alt = pymap3d.enu2geodetic(e, n, u, self.lat0_deg, self.lon0_deg, self.alt0_m)
        return float(lat), float(lon), float(alt)
