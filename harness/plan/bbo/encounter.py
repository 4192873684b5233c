"""The chapter 5 planner in any encounter: BBO paths along the route around the predicted
conflicts, then back onto the route.

**The route** is what the ownship flies when it first acts on a conflict: the track it
started on while it is still on it (within ``ON_ROUTE_DEG`` of that course and
``ON_ROUTE_RADII`` turn radii of that line), else its present track
(:class:`harness.plan.route.Route`): a line, course and altitude. With the pilot's waypoints
it is the leg active when the avoidance begins.

**The threats** are the conflicts of ``perception.conflicts`` (never intruder truth), those
within ``detection_range_m`` when it is given; a threat stays one until it is clear (the
closest approach behind and the range opening past D_safe, :func:`clear_of`), or, its track
lost, ``lost_track_margin_s`` after its predicted CPA — whether or not the detector still
predicts the conflict once the ownship has turned.

**A plan** (:func:`harness.plan.bbo.placement.place_problem`,
:func:`harness.plan.bbo.route_search.search_route`) is made when the threats change: a new
threat, one lost or cleared while others remain, or one whose track predicts it at the
planned time of its CPA more than ``replan_tolerance_m`` (D_safe × ``REPLAN_FRACTION``)
from where the plan placed it (a speed change, a turn). It is flown as a
:class:`PathTarget`: the waypoints after the ownship and the tail point on the route
(horizontal: east–north, the altitude kept; vertical: on the route's line with their
altitudes MSL).

**No harm.** A path that, flown at the ground speed against the tracks predicted at constant
velocity, comes into a near-miss core (:func:`harness.plan.clearance.core_closeness`) deeper
than flying on along the present track would, is not flown: the track is. (The zones move
with the tracks, but a path's timing is the plan's, not the follower's: against an intruder
much faster than the ownship a small timing error is hundreds of metres of its path.)

**The hand-back.** Once every threat is clear the planner flies back onto the route: the
same problem with no threat, the shortest flyable path from where the ownship is onto the
route (phase ``return``). Every path ends with a waypoint ``ROUTE_AHEAD_S`` of flight
along the route after its tail point, so that the follower's carrot chasing keeps the
ownship on the line once the path is flown. With the pilot's waypoints, the planner is back
in ``cruise`` once the ownship is on the leg's line (within ``ON_LINE_M`` and
``ON_ROUTE_DEG`` of its course), and the pilot flies the waypoints on from there.
"""

import math
import time
from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from harness.geometry import wrap_pi
from harness.plan.base import PathTarget, Perception, Plan, PlanRecordMessage
from harness.plan.bbo.placement import Performance, Threat, place_problem
from harness.plan.bbo.record import RoutePlanRecord, route_plan_message
from harness.plan.bbo.route_search import search_route
from harness.plan.bbo.spec import BboSpec
from harness.plan.clearance import clear_of, core_closeness
from harness.plan.route import FlightRoute, Route
from harness.world.state import AircraftState

CRUISE = "cruise"  # no conflict acted on yet
AVOID = "avoid"  # flying a BBO path around the threats
RETURN = "return"  # the threats clear: back on the route
PHASES = (CRUISE, AVOID, RETURN)
REPLAN_FRACTION = 0.25  # replan tolerance / D_safe
LOST_TRACK_MARGIN_S = 10.0  # [s] as the landing's
ON_ROUTE_DEG = 3.0  # [deg] still on the start route within this of its course
ON_ROUTE_RADII = 0.25  # ... and this many turn radii of its line
ON_LINE_M = 50.0  # [m] back on the leg's line within this cross-track distance
ROUTE_AHEAD_S = 600.0  # [s] a path's last waypoint, this far along the route after its tail

__all__ = ["AVOID", "CRUISE", "PHASES", "RETURN", "RoutePlanner"]


@dataclass
class _Threat:
    threat: Threat
    t_ref_s: float | None = None  # the planned time of its CPA [s]
    planned_enu_m: np.ndarray | None = None  # its position then, as the plan predicted [m]

    def predicted_enu_m(self, t_s: float) -> np.ndarray:
        tr = self.threat.track
        return np.asarray(tr.pos_enu_m + tr.vel_enu_mps * (t_s - tr.t_s), dtype=float)


@dataclass
class RoutePlanner:
    """BBO paths along the route around the predicted conflicts (module docstring).

    Parameters
    ----------
    spec : BboSpec
        Its scenario section (fields left out are derived).
    rng : numpy.random.Generator
        Its own random stream.
    performance : Performance
        The ownship's bank, heading-rate and pitch limits.
    start : AircraftState
        The ownship at the start (its start route).
    plane : {"horizontal", "vertical"}
        Axis of the waypoint offsets.
    flight_route : FlightRoute | None
        The pilot's waypoints: the route of an avoidance is the leg active when it begins.
    """

    spec: BboSpec
    rng: np.random.Generator
    performance: Performance
    start: AircraftState
    plane: Literal["horizontal", "vertical"] = "horizontal"
    flight_route: FlightRoute | None = None
    name: str = "bbo"
    phases: tuple[str, ...] = PHASES
    phase: str = CRUISE
    route: Route | None = None
    records: list[RoutePlanRecord] = field(default_factory=list)
    returns: int = 0
    solve_wall_s: list[float] = field(default_factory=list)
    solve_cpu_s: list[float] = field(default_factory=list)
    _threats: dict[int, _Threat] = field(default_factory=dict)
    _drained: int = 0

    def update(self, own: AircraftState, perception: Perception) -> Plan | None:
        """A new path when the threats change, the hand-back once they are clear."""
        tracks = {t.icao: t for t in perception.tracks}
        changed = False
        margin = self.spec.lost_track_margin_s
        margin = LOST_TRACK_MARGIN_S if margin is None else margin
        for icao, th in list(self._threats.items()):
            track = tracks.get(icao)
            if track is not None:
                th.threat = Threat(track, th.threat.conflict)
            elif own.t_s >= th.threat.conflict.t_cpa_s + margin:
                del self._threats[icao]  # lost, and long past its predicted CPA
                changed = True
        reach = self.spec.detection_range_m
        for c in perception.conflicts:
            track = tracks.get(c.icao)
            if track is None:
                continue
            if reach is not None and math.dist(track.pos_enu_m[:2], own.pos_enu_m[:2]) > reach:
                continue
            if c.icao in self._threats:
                self._threats[c.icao].threat = Threat(track, c)
            else:
                self._threats[c.icao] = _Threat(Threat(track, c))
                changed = True
        for icao in list(self._threats):
            if icao in tracks and clear_of(own, tracks[icao], perception.d_safe_m):
                del self._threats[icao]
                changed = True
        if not self._threats:
            if self.phase == RETURN and self._back_on_leg(own):
                self.phase = CRUISE  # the pilot flies its waypoints on (module docstring)
            return self._hand_back(own, perception.d_safe_m) if self.phase == AVOID else None
        if self.phase == AVOID and not changed and not self._moved(perception.d_safe_m):
            return None
        return self._plan(own, perception.d_safe_m)

    def drain_records(self) -> list[PlanRecordMessage]:
        """The ``/planner`` objects of the plans made since the last call."""
        out = [
            route_plan_message(r, self._drained + k)
            for k, r in enumerate(self.records[self._drained :])
        ]
        self._drained = len(self.records)
        return out

    def summary(self) -> dict[str, float | None]:
        """BBO plans, the last one's cost and length [m], its generations and history
        length, whether it was clean (1/0), the hand-backs, and the median solve time [s]."""
        if not self.records:
            return {"plans": 0.0, "best_cost_m": None, "gap_percent": None,
                    "generations": None, "returns": float(self.returns)}  # fmt: skip
        last = self.records[-1]
        return {
            "plans": float(len(self.records)),
            "best_cost_m": last.cost,
            "length_m": last.length_m,
            "gap_percent": None,  # no DP optimum for moving zones
            "generations": float(last.generations),
            "history_length": float(len(last.history)),
            "clean": 1.0 if last.clean else 0.0,
            "returns": float(self.returns),
            "median_solve_s": float(np.median(self.solve_wall_s)),
        }

    # -- decisions ------------------------------------------------------------------------
    def _moved(self, d_safe_m: float) -> bool:
        """A threat predicted at its planned CPA time farther than the tolerance from where
        the plan placed it."""
        tol = self.spec.replan_tolerance_m
        tol = REPLAN_FRACTION * d_safe_m if tol is None else tol
        for th in self._threats.values():
            if th.t_ref_s is None or th.planned_enu_m is None:
                return True
            if float(np.linalg.norm(th.predicted_enu_m(th.t_ref_s) - th.planned_enu_m)) > tol:
                return True
        return False

    def hand_back(self, own: AircraftState) -> None:
        """The pilot flies its waypoints again: the next avoidance fixes the leg active then."""
        self.phase, self.route = CRUISE, None

    def _back_on_leg(self, own: AircraftState) -> bool:
        """With the pilot's waypoints, the ownship is on the route's line and course."""
        route = self.route
        if self.flight_route is None or route is None:
            return False
        off = abs(wrap_pi(own.course_rad - route.course_rad))
        return abs(route.cross_track_m(own)) <= ON_LINE_M and off <= math.radians(ON_ROUTE_DEG)

    def _route_for(self, own: AircraftState) -> Route:
        """The active leg of the pilot's waypoints; without them, the start route while the
        ownship is still on it, else its present track."""
        if self.flight_route is not None:
            return self.flight_route.leg()
        start = Route.of(self.start)
        radius = self.performance.turn_radius_m(max(own.ground_speed_mps, 1.0))
        off_course = abs(wrap_pi(own.course_rad - start.course_rad))
        on_line = abs(start.cross_track_m(own)) <= ON_ROUTE_RADII * radius
        if off_course <= math.radians(ON_ROUTE_DEG) and on_line:
            return start
        return Route.of(own)

    # -- plans ----------------------------------------------------------------------------
    def _plan(self, own: AircraftState, d_safe_m: float) -> Plan:
        if self.route is None:
            self.route = self._route_for(own)
        threats = {i: th.threat for i, th in self._threats.items()}
        wall0, cpu0 = time.perf_counter(), time.process_time()
        problem = place_problem(
            own, self.route, threats, d_safe_m, self.spec, self.performance, self.plane
        )
        found = search_route(problem, self.spec, self.rng)
        self.solve_wall_s.append(time.perf_counter() - wall0)
        self.solve_cpu_s.append(time.process_time() - cpu0)
        self.records.append(RoutePlanRecord.of(own.t_s, problem, found))
        for th in self._threats.values():
            th.t_ref_s = max(th.threat.conflict.t_cpa_s, own.t_s)
            th.planned_enu_m = th.predicted_enu_m(th.t_ref_s)
        self.phase = AVOID if threats else RETURN
        en, alt = problem.waypoints_enu(found.offsets_m)
        # Along the route after the tail point: the follower's carrot keeps it on the line.
        u = np.array([math.sin(self.route.course_rad), math.cos(self.route.course_rad)])
        en = np.vstack([en, en[-1] + ROUTE_AHEAD_S * problem.ground_speed_mps * u])
        if alt is not None:
            alt = np.append(alt, alt[-1])
        zones = ", ".join(f"{i:06X}" for i in problem.icaos)
        what = f"around {zones}" if zones else "back onto the route"
        if threats and self._worse_than_the_track(own, en, alt, threats):
            # No harm: a path that passes nearer a near miss than the track flown now would
            # is not flown; the track is (module docstring).
            ahead = ROUTE_AHEAD_S * problem.ground_speed_mps
            v = np.array([math.sin(own.course_rad), math.cos(own.course_rad)])
            here = np.asarray(own.pos_enu_m[:2], dtype=float)
            en = np.vstack([here + ahead * v, here + 2.0 * ahead * v])
            alt = None
            what = f"kept on its track: every path around {zones} passes nearer a near miss"
        note = (
            f"BBO path {len(self.records)} ({self.plane}, k = {problem.waypoints}, "
            f"{problem.range_m:.0f} m) {what}: cost {found.cost:.0f} m, length "
            f"{found.length_m:.0f} m" + ("" if found.clean else "; no clean path found")
        )
        return Plan(own.t_s, self.phase, PathTarget(en, altitudes_msl_m=alt), note=note)

    @staticmethod
    def _worse_than_the_track(
        own: AircraftState, en: np.ndarray, alt: np.ndarray | None, threats: dict[int, Threat]
    ) -> bool:
        """The path flown at the ground speed comes into a near-miss core
        (:func:`harness.plan.clearance.core_closeness`) deeper than flying on along the
        present track would."""
        tracks = [t.track for t in threats.values()]
        speed = own.ground_speed_mps
        here = np.asarray(own.pos_enu_m, dtype=float)
        wp = en if alt is None else np.column_stack([en, alt - (own.alt_msl_m - here[2])])
        path = core_closeness(here, wp, speed, tracks, own.t_s)
        if path >= 1.0:
            return False
        v = np.array([math.sin(own.course_rad), math.cos(own.course_rad)])
        line = here[:2] + np.outer([1000.0, 2000.0], v) * max(speed, 1.0) / 10.0
        return core_closeness(here, line, speed, tracks, own.t_s) > path

    def _hand_back(self, own: AircraftState, d_safe_m: float) -> Plan:
        """Back onto the route: the same problem with no threat."""
        self.returns += 1
        return self._plan(own, d_safe_m)
