"""The typed estimate of one intruder: ENU position, velocity and their covariance."""

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True, slots=True)
class Track:
    """A tracked intruder at one instant (read-only arrays).

    Attributes
    ----------
    icao : int
        24-bit ICAO address (the track's key).
    callsign : str
        Last callsign heard ("" if none).
    t_s : float
        Time of this estimate [s] (the last update, or the time it was predicted to).
    pos_enu_m : numpy.ndarray
        Estimated ENU position [m], shape (3,).
    vel_enu_mps : numpy.ndarray
        Estimated ENU velocity [m/s], shape (3,).
    cov : numpy.ndarray
        Covariance of ``[pos_enu_m, vel_enu_mps]`` [m², m²/s, m²/s²], shape (6, 6).
    last_update_s : float
        Time of the last report used [s].
    n_updates : int
        Number of reports used.
    """

    icao: int
    callsign: str
    t_s: float
    pos_enu_m: np.ndarray
    vel_enu_mps: np.ndarray
    cov: np.ndarray
    last_update_s: float
    n_updates: int

    @property
    def age_s(self) -> float:
        """Time since the last report [s]."""
        return self.t_s - self.last_update_s

    @property
    def pos_sigma_m(self) -> np.ndarray:
        """Position standard deviation on each ENU axis [m], shape (3,)."""
        return np.sqrt(np.diag(self.cov)[:3])

    @property
    def vel_sigma_mps(self) -> np.ndarray:
        """Velocity standard deviation on each ENU axis [m/s], shape (3,)."""
        return np.sqrt(np.diag(self.cov)[3:])


def frozen_array(a: np.ndarray) -> np.ndarray:
    """A read-only float64 copy of an array."""
    out = np.array(a, dtype=np.float64, copy=True)
    out.flags.writeable = False
    return out
