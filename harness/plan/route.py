"""The ownship's route: the line an avoidance leaves and hands back to, and the pilot's waypoints.

**A route** (:class:`Route`) is a course over ground, a point of its line and an altitude.
A planner fixes one when an avoidance begins — the active leg of the pilot's waypoints
(:class:`FlightRoute`), or the ownship's present track when the pilot has none
(:func:`route_of`) — and returns onto its line. The return flies the course
ψ_r − atan(x / L) (carrot chasing: the bearing of a point L ahead on the line, L the distance
of 30 s of flight, x the distance right of the line), at most 30° off ψ_r.

**The pilot's waypoints** (``pilot: {type: sense_and_avoid, waypoints: [...]}``) are legs
from the ownship's start through each waypoint in turn. The pilot flies them as a path; while
a plan is in force the active leg stays the one the avoidance began on, and once the planner
hands back the pilot flies on from the leg the ownship has reached: direct to that leg's end
waypoint, then the rest.
"""

import math
from dataclasses import dataclass

import numpy as np

from harness.geometry import wrap_2pi
from harness.world.state import AircraftState

RETURN_LOOKAHEAD_S = 30.0  # [s] the return aims this far ahead along the route's line
RETURN_MAX_DEG = 30.0  # the return's largest intercept angle [deg]


@dataclass(frozen=True)
class Route:
    """The route of an avoidance.

    Attributes
    ----------
    course_rad : float
        ψ_r, its course over ground, clockwise from north [rad].
    origin_en_m : numpy.ndarray
        A point of its line, ENU (east, north) [m], shape (2,).
    altitude_m : float
        Its altitude MSL [m].
    """

    course_rad: float
    origin_en_m: np.ndarray
    altitude_m: float

    @classmethod
    def of(cls, own: AircraftState) -> "Route":
        """The route the ownship flies now."""
        return cls(own.course_rad, np.array(own.pos_enu_m[:2], dtype=float), own.alt_msl_m)

    def cross_track_m(self, own: AircraftState) -> float:
        """Signed distance right of the route's line [m]."""
        c = self.course_rad
        d = np.asarray(own.pos_enu_m[:2], dtype=float) - self.origin_en_m
        return float(d[0] * math.cos(c) - d[1] * math.sin(c))

    def intercept_course_rad(self, own: AircraftState) -> float:
        """The course back onto the line: ψ_r − atan(x / L), within ±``RETURN_MAX_DEG`` [rad]."""
        lookahead_m = RETURN_LOOKAHEAD_S * max(own.ground_speed_mps, 1.0)
        bound = math.radians(RETURN_MAX_DEG)
        offset = min(max(-math.atan2(self.cross_track_m(own), lookahead_m), -bound), bound)
        return wrap_2pi(self.course_rad + offset)


@dataclass
class FlightRoute:
    """The pilot's waypoint route and the leg it is on.

    Leg ``i`` runs from point ``i`` to point ``i + 1``; point 0 is the ownship's start.

    Attributes
    ----------
    points_en_m : numpy.ndarray
        The start and the waypoints, ENU (east, north) [m], shape (K + 1, 2), K ≥ 1.
    altitudes_m : numpy.ndarray
        Their altitudes MSL [m], shape (K + 1,): the start's, then each waypoint's (a
        waypoint without one keeps the previous altitude).
    leg_index : int
        The active leg.
    """

    points_en_m: np.ndarray
    altitudes_m: np.ndarray
    leg_index: int = 0

    def __post_init__(self) -> None:
        pts = np.asarray(self.points_en_m, dtype=float)
        if pts.ndim != 2 or pts.shape[1] != 2 or pts.shape[0] < 2:
            raise ValueError(f"a route needs (K + 1, 2) points, K >= 1; got {pts.shape}")
        if np.shape(self.altitudes_m) != (pts.shape[0],):
            raise ValueError(
                f"a route needs {pts.shape[0]} altitudes, got {np.shape(self.altitudes_m)}"
            )
        self.points_en_m = pts
        self.altitudes_m = np.asarray(self.altitudes_m, dtype=float)

    @property
    def legs(self) -> int:
        """The number of legs (of waypoints), K."""
        return int(self.points_en_m.shape[0]) - 1

    def leg(self, index: int | None = None) -> Route:
        """Leg ``index`` (the active one by default) as a :class:`Route`: its course, its
        first point and the altitude it flies to."""
        i = self.leg_index if index is None else index
        a, b = self.points_en_m[i], self.points_en_m[i + 1]
        course = wrap_2pi(math.atan2(float(b[0] - a[0]), float(b[1] - a[1])))
        return Route(course, a.copy(), float(self.altitudes_m[i + 1]))

    def past_end(self, own: AircraftState, index: int, reach_m: float) -> bool:
        """The ownship is past the end of leg ``index`` along it, or within ``reach_m`` [m]
        of its end waypoint."""
        a, b = self.points_en_m[index], self.points_en_m[index + 1]
        pos = np.asarray(own.pos_enu_m[:2], dtype=float)
        leg = b - a
        length = float(np.hypot(*leg))
        if length < 1e-6 or float(np.hypot(*(b - pos))) < reach_m:
            return True
        return float((pos - a) @ leg) >= length * length

    def catch_up(self, own: AircraftState, reach_m: float) -> list[int]:
        """Make the leg the ownship has reached the active one (every leg whose end it is
        past, but the last); the waypoints passed, by index from 1."""
        passed = []
        while self.leg_index < self.legs - 1 and self.past_end(own, self.leg_index, reach_m):
            self.leg_index += 1
            passed.append(self.leg_index)
        return passed

    def ahead(self) -> tuple[np.ndarray, np.ndarray]:
        """The waypoints from the active leg's end on, ENU (east, north) [m], shape (n, 2),
        and their altitudes MSL [m], shape (n,)."""
        i = self.leg_index + 1
        return self.points_en_m[i:].copy(), self.altitudes_m[i:].copy()


def route_of(route: FlightRoute | None, own: AircraftState) -> Route:
    """The route an avoidance begun now leaves and returns to: the active leg of the pilot's
    waypoints, or the ownship's present track when it has none."""
    return Route.of(own) if route is None else route.leg()


__all__ = ["RETURN_LOOKAHEAD_S", "RETURN_MAX_DEG", "FlightRoute", "Route", "route_of"]
