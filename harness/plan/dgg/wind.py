"""The ownship's steady wind and course for planning: first-order low-passes of the air
mass's velocity and of the ground velocity it measures.

A plan's crab angle and its original track should follow the steady wind and the course
flown, not the gust of the instant: turbulence moves the air by metres per second within
seconds (MIL-F-8785C), and one such sample taken as the wind would bias a plan's heading by
a degree for the rest of the manoeuvre.
"""

import math
from dataclasses import dataclass

import numpy as np

from harness.geometry import wrap_2pi
from harness.world.state import AircraftState

WIND_TAU_S = 30.0  # [s] the wind estimate's time constant
COURSE_TAU_S = 10.0  # [s] the ground velocity's, for the course


@dataclass
class WindEstimator:
    """Low-passed wind and ground velocity of the ownship.

    Attributes
    ----------
    wind_tau_s, course_tau_s : float
        Time constants of the wind and of the ground velocity [s].
    """

    wind_tau_s: float = WIND_TAU_S
    course_tau_s: float = COURSE_TAU_S
    _t_s: float | None = None
    _wind: np.ndarray | None = None
    _vel: np.ndarray | None = None

    def update(self, own: AircraftState) -> AircraftState:
        """Add a sample; the state with its wind replaced by the estimate.

        Parameters
        ----------
        own : AircraftState
            The ownship's navigation state (its ``wind_enu_mps``, zero when None).
        """
        wind = np.asarray(own.wind_mps, dtype=float)
        vel = np.asarray(own.vel_enu_mps, dtype=float)
        if self._t_s is None or self._wind is None or self._vel is None:
            self._wind, self._vel = wind.copy(), vel.copy()
        else:
            dt = max(own.t_s - self._t_s, 0.0)
            self._wind = self._wind + dt / (self.wind_tau_s + dt) * (wind - self._wind)
            self._vel = self._vel + dt / (self.course_tau_s + dt) * (vel - self._vel)
        self._t_s = own.t_s
        return own.with_wind(self._wind.copy())

    @property
    def course_rad(self) -> float:
        """Course of the low-passed ground velocity [rad] (0 before any sample)."""
        if self._vel is None:
            return 0.0
        return wrap_2pi(math.atan2(float(self._vel[0]), float(self._vel[1])))
