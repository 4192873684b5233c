"""How far an aircraft ends from its original route: the straight line it started on."""

import math
from dataclasses import dataclass

import numpy as np

from harness.geometry import wrap_pi
from harness.world.state import AircraftState


@dataclass(frozen=True)
class RouteSummary:
    """An aircraft's distance from its initial track.

    Attributes
    ----------
    aircraft : str
        Aircraft id.
    max_cross_track_m : float
        Largest distance from the initial track line [m] (positive right of it).
    final_cross_track_m : float
        Signed distance from the initial track line at the end [m].
    final_heading_error_rad : float
        Final heading minus initial heading, wrapped to [−π, π) [rad].
    """

    aircraft: str
    max_cross_track_m: float
    final_cross_track_m: float
    final_heading_error_rad: float


class RouteMonitor:
    """Follows an aircraft's cross-track distance from the line it started on.

    Parameters
    ----------
    aircraft : str
        Aircraft id.
    start : AircraftState
        The state at the start (position and course define the line).
    """

    def __init__(self, aircraft: str, start: AircraftState) -> None:
        self.aircraft = aircraft
        self._origin = np.array(start.pos_enu_m[:2], dtype=float)
        course = start.course_rad
        self._right = np.array([math.cos(course), -math.sin(course)])
        # The same as floats, for the per-tick update.
        self._origin_xy = (float(self._origin[0]), float(self._origin[1]))
        self._right_xy = (float(self._right[0]), float(self._right[1]))
        self._heading0 = start.heading_rad
        self._max = 0.0
        self._last = 0.0
        self._last_heading_err = 0.0

    def update(self, s: AircraftState) -> None:
        """Add one sample."""
        e, n = float(s.pos_enu_m[0]), float(s.pos_enu_m[1])
        ct = (e - self._origin_xy[0]) * self._right_xy[0] + (
            n - self._origin_xy[1]
        ) * self._right_xy[1]
        self._last = ct
        if abs(ct) > abs(self._max):
            self._max = ct
        self._last_heading_err = wrap_pi(s.heading_rad - self._heading0)

    def summary(self) -> RouteSummary:
        """The route metrics so far."""
        return RouteSummary(self.aircraft, self._max, self._last, self._last_heading_err)
