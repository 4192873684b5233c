"""The DGG's original track: the route it returns to, the cross-track error, and the hold.

**The original track** is the route the ownship started on (its first position and course)
when it is still on it at the first avoidance — within 3° of that course and 1 km of that
line — else the low-passed course flown then, from where it is: the drift gusts and
turbulence add before the conflict is then taken out too, and the rejoin ends on the route
rather than on a line beside it.

**With the pilot's waypoints** (:class:`harness.plan.route.FlightRoute`) the original track
is the active leg, fixed at each avoidance's start.

**Holding the track.** Back on it, the heading ψ_i alone leaves every drift a gust or
turbulence puts across the track in place (in light and moderate turbulence chapter 4
scenario 1 ended 246–388 m off it); so once the last turn has settled the planner re-checks
the cross-track error x every 2 s and flies the course ψ_i − atan(x / L), L the distance of
30 s of flight (the bearing of a point that far ahead on the track, as carrot chasing), at
most 10° off ψ_i.
"""

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from harness.geometry import wrap_pi
from harness.plan.dgg.geometry import air_speed_h_mps
from harness.plan.route import Route
from harness.world.state import AircraftState

_ON_ROUTE_DEG = 3.0  # within this of its first course, the ownship is on its route [deg]
_ON_ROUTE_M = 1000.0  # [m] within this of its first line, the ownship is on its route
_HOLD_LOOKAHEAD_S = 30.0  # [s] the track hold aims this far ahead along the original track
_HOLD_MAX_DEG = 10.0  # the track hold's largest course correction [deg]


@dataclass
class OriginalTrack:
    """The route the ownship started on, and the track ψ_i it returns to once it avoids.

    Attributes
    ----------
    psi_i : float | None
        ψ_i, the course of the original track [rad]; None before the first avoidance.
    origin : numpy.ndarray | None
        A point of the original track, ENU [m], shape (2,); None before the first avoidance.
    leg : Callable[[], Route] | None
        The active leg of the pilot's waypoints, the original track when given.
    """

    psi_i: float | None = None
    origin: np.ndarray | None = None
    leg: Callable[[], Route] | None = None
    _route: tuple[np.ndarray, float] | None = None  # start position [m] and course [rad]

    def note_start(self, own: AircraftState) -> None:
        """Remember the route the ownship starts on (its first position and course)."""
        if self._route is None:
            self._route = (np.array(own.pos_enu_m[:2], dtype=float), own.course_rad)

    def fix(self, own: AircraftState, low_passed_course_rad: float) -> None:
        """Fix ψ_i and the track's point at the first avoidance (later calls keep them).

        The route the ownship started on while it is still on it — within ``_ON_ROUTE_DEG``
        of its course and ``_ON_ROUTE_M`` of its line; otherwise (the ownship has turned
        since) ``low_passed_course_rad`` [rad], the course flown until now, from here.
        """
        if self.psi_i is not None:
            return
        if self.leg is not None:
            route = self.leg()
            self.psi_i, self.origin = route.course_rad, route.origin_en_m.copy()
            return
        here = np.array(own.pos_enu_m[:2], dtype=float)
        self.psi_i, self.origin = low_passed_course_rad, here
        if self._route is not None:
            start, course = self._route
            right = np.array([math.cos(course), -math.sin(course)])
            off_m = float((here - start) @ right)
            off_rad = wrap_pi(low_passed_course_rad - course)
            if abs(off_rad) <= math.radians(_ON_ROUTE_DEG) and abs(off_m) <= _ON_ROUTE_M:
                self.psi_i, self.origin = course, start

    @property
    def heading_rad(self) -> float:
        """ψ_i [rad] (0 before the first avoidance)."""
        return self.psi_i if self.psi_i is not None else 0.0

    def cross_track_m(self, own: AircraftState) -> float:
        """Signed distance right of the original track [m] (0 before any avoidance)."""
        if self.origin is None:
            return 0.0
        psi_i = self.heading_rad
        d = np.asarray(own.pos_enu_m[:2]) - self.origin
        along = np.array([math.sin(psi_i), math.cos(psi_i)])
        right = np.array([along[1], -along[0]])
        return float(d @ right)


def hold_offset_rad(cross_track_m: float, ground_speed_mps: float) -> float:
    """The hold's course offset from ψ_i [rad]: −atan(x / L), L the distance of
    ``_HOLD_LOOKAHEAD_S`` of flight at ``ground_speed_mps`` [m/s], within ±``_HOLD_MAX_DEG``;
    ``cross_track_m`` x [m] is positive right of the track."""
    lookahead_m = _HOLD_LOOKAHEAD_S * max(ground_speed_mps, 1.0)
    bound = math.radians(_HOLD_MAX_DEG)
    return min(max(-math.atan2(cross_track_m, lookahead_m), -bound), bound)


def turn_drift_m(
    own: AircraftState, psi_i_rad: float, course: Callable[[np.ndarray], np.ndarray]
) -> float:
    """Distance a turn flown from now covers towards the track ψ_i from its right [m].

    ``course`` gives the track through the air [rad] at times [s] (the pilot's smoother);
    the wind adds its own drift across the track. Only the turn's own drift counts: relative
    to the velocity it ends on (along the track in calm air or a steady wind), so a wind
    estimate off by a little does not add its error times the whole 600 s horizon.
    A course with a ``turn_drift_m(t_s, horizon_s, step_s, speed_h_mps, psi_i_rad)`` method
    (the follower's :class:`~harness.pilots.follower.PredictedCourse`) computes the sum
    itself; any other course goes through :func:`turn_drift_reference_m`.
    """
    step, horizon = 0.25, 600.0
    drift = getattr(course, "turn_drift_m", None)
    if callable(drift):  # the same sum in one compiled pass (PredictedCourse)
        drifted: float = drift(own.t_s, horizon, step, air_speed_h_mps(own), psi_i_rad)
        return drifted
    return turn_drift_reference_m(own.t_s, air_speed_h_mps(own), psi_i_rad, course, horizon, step)


def turn_drift_reference_m(
    t_s: float,
    speed_h_mps: float,
    psi_i_rad: float,
    course: Callable[[np.ndarray], np.ndarray],
    horizon_s: float = 600.0,
    step_s: float = 0.25,
) -> float:
    """:func:`turn_drift_m` in numpy: ``course`` sampled every ``step_s`` [s] for
    ``horizon_s`` [s] from ``t_s`` [s], at the horizontal airspeed ``speed_h_mps`` [m/s]
    (the reference a course's compiled ``turn_drift_m`` is held to, bit for bit, by
    ``tests/smooth/test_reference_step.py``)."""
    step = step_s
    t = t_s + np.arange(0.0, horizon_s, step)
    heading = course(t)
    # (v − v_end)·r with v = V(sin h, cos h) + w and r = (cos ψ_i, −sin ψ_i): the wind
    # cancels, and V(sin h cos ψ_i − cos h sin ψ_i) = V sin(h − ψ_i), one sine a sample.
    across = speed_h_mps * np.sin(heading - psi_i_rad)
    return float(np.sum(-(across - across[-1]) * step))
