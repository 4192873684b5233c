"""How far an aircraft ends from its original route: the straight line it started on."""

import math
from dataclasses import dataclass

import numpy as np

from harness.geometry import wrap_pi
from harness.world.state import AircraftState

OFF_ROUTE_CROSS_TRACK_M = 100.0  # [m] off the route beyond this cross-track distance
OFF_ROUTE_ALTITUDE_M = 30.0  # [m] or beyond this altitude difference (100 ft)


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
    extra_path_m : float
        The operational cost of a manoeuvre in distance: the horizontal path flown less the
        distance made good along the initial track (its along-track progress) [m]; zero
        for a straight flight along the track.
    max_heading_change_rad : float
        Largest |heading − initial heading|, wrapped [rad].
    max_altitude_change_m : float
        Largest |altitude − initial altitude| [m].
    time_off_route_s : float
        Time spent more than ``OFF_ROUTE_CROSS_TRACK_M`` from the track line or more than
        ``OFF_ROUTE_ALTITUDE_M`` from the initial altitude [s].
    """

    aircraft: str
    max_cross_track_m: float
    final_cross_track_m: float
    final_heading_error_rad: float
    extra_path_m: float = 0.0
    max_heading_change_rad: float = 0.0
    max_altitude_change_m: float = 0.0
    time_off_route_s: float = 0.0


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
        self._along_xy = (-self._right_xy[1], self._right_xy[0])  # the course's unit vector
        self._alt0 = start.alt_msl_m
        self._prev: tuple[float, float, float] = (start.t_s, self._origin_xy[0], self._origin_xy[1])
        self._path_m = 0.0
        self._along_m = 0.0
        self._max_heading = 0.0
        self._max_alt = 0.0
        self._off_s = 0.0

    def update(self, s: AircraftState) -> None:
        """Add one sample."""
        e, n = float(s.pos_enu_m[0]), float(s.pos_enu_m[1])
        ct = (e - self._origin_xy[0]) * self._right_xy[0] + (
            n - self._origin_xy[1]
        ) * self._right_xy[1]
        self._last = ct
        if abs(ct) > abs(self._max):
            self._max = ct
        err = wrap_pi(s.heading_rad - self._heading0)
        self._last_heading_err = err
        self._max_heading = max(self._max_heading, abs(err))
        dalt = abs(s.alt_msl_m - self._alt0)
        self._max_alt = max(self._max_alt, dalt)
        t0, e0, n0 = self._prev
        self._prev = (s.t_s, e, n)
        self._path_m += math.hypot(e - e0, n - n0)
        self._along_m = (e - self._origin_xy[0]) * self._along_xy[0] + (
            n - self._origin_xy[1]
        ) * self._along_xy[1]
        if abs(ct) > OFF_ROUTE_CROSS_TRACK_M or dalt > OFF_ROUTE_ALTITUDE_M:
            self._off_s += s.t_s - t0

    def summary(self) -> RouteSummary:
        """The route metrics so far."""
        return RouteSummary(
            self.aircraft,
            self._max,
            self._last,
            self._last_heading_err,
            extra_path_m=self._path_m - self._along_m,
            max_heading_change_rad=self._max_heading,
            max_altitude_change_m=self._max_alt,
            time_off_route_s=self._off_s,
        )
