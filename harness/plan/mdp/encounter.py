"""The grid planners' encounter mode: any ownship, any intruders, no goal and no landing.

What both planners (:mod:`~harness.plan.mdp.encounter2d`, :mod:`~harness.plan.mdp.encounter3d`)
share, and the order of one update:

1. **Threats** (:class:`~harness.plan.mdp.threats.ThreatBook`): the perception's predicted
   conflicts within the acting range (every one the detector predicts unless the section
   gives ``detection_range_m``), held until clear. Tracks only, never intruder truth.
2. **The route** (:class:`harness.plan.route.Route`): the active leg of the pilot's
   waypoints when the first threat is acted on, or, without waypoints, the track the ownship
   flies then, kept for the rest of the run. Grid axes are the route's (x across, y along,
   z up).
3. **When to plan**: at the first threat, then only when the conflict set changes
   (:class:`~harness.plan.mdp.threats.ConflictMark`): a threat new or lost, or a threat's
   position at its planned conflict time, predicted again from its latest track, more than
   ``miss_tolerance_m`` (a quarter of d_safe) from the one planned for. The route-relative
   prediction does not move with the ownship's own avoidance, so the plan is not chased.
4. **The plan**: the subclass places its grid ahead along the route over the predicted
   conflicts (:mod:`~harness.plan.mdp.placement`), intruders moving
   (:mod:`~harness.plan.mdp.timed`), solves, and cuts the policy's path to corners; the
   path ends at the goal on the route and goes on along it (a last waypoint 600 s of flight
   on), so that the follower's carrot chasing on that leg holds the route's line. No harm:
   a path that, flown at the ground speed against the tracks predicted at constant
   velocity, comes into a near-miss core (:func:`harness.plan.clearance.core_closeness`)
   deeper than flying on parallel to the route would, is replaced by that straight line (a
   cell's reward is taken at its shortest-path time, and a detour reaches it later).
5. **Hand-back**: when the last threat is clear (a change of the set) the 3-D planner
   plans once more with no intruder: the return to the route (phase ``rejoin``); once the
   ownship is past its goal the phase is ``cruise`` again. The 2-D planner (``hold_return``)
   flies the return as the route hold itself, ``cruise`` once on the line. The route is
   held: every
   2 s, the course onto the route's line (:meth:`~harness.plan.route.Route.
   intercept_course_rad`, the bearing of a point 30 s ahead on it, at most 30° off), or the
   route's own course once within 50 m of the line and 3° of its course, as a heading in
   the ownship's wind. (A path's last leg alone leaves the follower's carrot chasing to take
   the line, which on a grid of kilometre cells, the RCAM's, swings kilometres about it.)
   With the pilot's waypoints, ``cruise`` is the hand-back: the pilot flies them on from the
   leg reached, and the next threat fixes the leg active then (:meth:`hand_back`).
   The first such plan is a decision; its re-aims are ``Plan.revises``.
"""

import math
import time
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from harness.geometry import crab_angle_rad, wrap_2pi, wrap_pi
from harness.plan.base import HeadingTarget, PathTarget, Perception, Plan
from harness.plan.clearance import core_closeness
from harness.plan.mdp.grid3d import GridFrame
from harness.plan.mdp.record import MdpPlanRecord, drain
from harness.plan.mdp.threats import ConflictMark, ThreatBook, line_cpa_points
from harness.plan.route import FlightRoute, Route, route_of
from harness.tracks.track import Track
from harness.world.limits import AircraftLimits
from harness.world.state import AircraftState

CRUISE = "cruise"  # no threat: the route
AVOID = "avoid"  # a path around the threats
REJOIN = "rejoin"  # the threats clear: back to the route
PHASES = (CRUISE, AVOID, REJOIN)
MISS_TOLERANCE_OF_D_SAFE = 0.25  # the default tolerance, of d_safe [-]
_HOLD_PERIOD_S = 2.0  # [s] the route hold re-checks the cross-track distance this often
_HOLD_DEADBAND_DEG = 0.5  # a smaller change of the held course is not flown [deg]
_ON_ROUTE_M = 50.0  # [m] on the route's line within this cross-track distance
_ON_COURSE_DEG = 3.0  # and its course within this [deg]
_BEYOND_ROUTE_S = 60.0  # [s] the no-harm plan flies its track this far on, then on again

__all__ = ["AVOID", "CRUISE", "PHASES", "REJOIN", "EncounterPlanner", "Solved"]


@dataclass(frozen=True)
class Solved:
    """One solve of the encounter mode, in ENU.

    Attributes
    ----------
    waypoints_enu_m : numpy.ndarray
        The corners to fly, shape (W, d) [m], the goal and one point beyond it on the route
        last.
    goal_along_m : float
        The goal's distance along the route [m].
    record : MdpPlanRecord
        Its record (time, phase and sent filled in by the caller).
    """

    waypoints_enu_m: np.ndarray
    goal_along_m: float
    record: MdpPlanRecord


@dataclass
class EncounterPlanner:
    """The shared loop of the encounter mode (module docstring); subclasses solve.

    Parameters
    ----------
    detection_range_m : float | None
        Acting range [m]; None: every predicted conflict.
    miss_tolerance_m : float | None
        The conflict set's tolerance [m]; None: a quarter of d_safe.
    d_safe_m : float | None
        The zone's d_safe [m]; None: the perception's.
    zone_margin : float
        Zone radius = d_safe × (1 + zone_margin) [-].
    limits : AircraftLimits | None
        The follower's envelope (bank limit, pitch limits).
    heading_rate_radps : float
        Heading rate of the route hold's turns [rad/s] (the pilot's bound, set by the
        builder).
    """

    detection_range_m: float | None
    miss_tolerance_m: float | None
    d_safe_m: float | None
    zone_margin: float
    limits: AircraftLimits | None
    name: str = "mdp"
    phases: tuple[str, ...] = PHASES
    phase: str = CRUISE
    records: list[MdpPlanRecord] = field(default_factory=list)
    solve_wall_s: list[float] = field(default_factory=list)
    solve_cpu_s: list[float] = field(default_factory=list)
    horizontal: bool = True  # the acting range measured horizontally
    route: Route | None = None
    flight_route: FlightRoute | None = None  # the pilot's waypoints: the route a leg of them
    heading_rate_radps: float = math.radians(2.0)
    hold_return: bool = False  # the return flown by the route hold instead of a path
    _hold_next_s: float = -math.inf
    _hold_course_rad: float | None = None
    _threats: ThreatBook = field(default_factory=ThreatBook)
    _mark: ConflictMark | None = None
    _goal_along_m: float = math.inf
    _drained: int = 0

    # -- the loop ---------------------------------------------------------------------------
    def update(self, own: AircraftState, perception: Perception) -> Plan | None:
        """A plan at the first threat and whenever the conflict set changes (module
        docstring); None otherwise."""
        self._threats.update(own, perception, self.detection_range_m, horizontal=self.horizontal)
        if self.route is None:
            if not self._threats.key:
                return None
            self.route = route_of(self.flight_route, own)
        d_safe = self.d_safe_m if self.d_safe_m is not None else perception.d_safe_m
        if self._mark is not None:
            tol = self.miss_tolerance_m or MISS_TOLERANCE_OF_D_SAFE * d_safe
            if not self._mark.changed(self._threats, tol):
                if self.phase == REJOIN and self.hold_return:
                    return self._hold_route(own)
                if self.phase == REJOIN and self._along_m(own) >= self._goal_along_m:
                    self.phase = CRUISE  # past the return's goal: hold the route
                if self.phase == CRUISE and not self._threats.key:
                    return self._hold_route(own)
                return None
        return self._plan(own, d_safe)

    def hand_back(self, own: AircraftState) -> None:
        """The pilot flies its waypoints again: the next threat fixes the leg active then."""
        self.phase, self.route, self._mark = CRUISE, None, None
        self._hold_course_rad, self._hold_next_s = None, -math.inf
        self._goal_along_m = math.inf

    def _hold_route(self, own: AircraftState) -> Plan | None:
        """The route hold of the hand-back (module docstring, 5), every ``_HOLD_PERIOD_S``."""
        route = self.route
        if route is None or own.t_s + 1e-9 < self._hold_next_s:
            return None
        self._hold_next_s = own.t_s + _HOLD_PERIOD_S
        x = route.cross_track_m(own)
        on_line = abs(x) <= _ON_ROUTE_M and abs(wrap_pi(own.course_rad - route.course_rad)) <= (
            math.radians(_ON_COURSE_DEG)
        )
        course = route.course_rad if on_line else route.intercept_course_rad(own)
        last = self._hold_course_rad
        phase = self.phase
        if self.phase == REJOIN and on_line:
            phase = CRUISE  # the held return ends on the route: a decision
        elif last is not None and abs(wrap_pi(course - last)) < math.radians(_HOLD_DEADBAND_DEG):
            return None
        self._hold_course_rad = course
        air = own.air_velocity_enu_mps
        crab = crab_angle_rad(course, own.wind_mps[:2], float(np.hypot(air[0], air[1])))
        target = HeadingTarget(wrap_2pi(course + crab), self.heading_rate_radps)
        note = f"{x:.0f} m right of the route: hold it on {math.degrees(course) % 360.0:.1f}°"
        revises = last is not None and phase == self.phase
        self.phase = phase
        return Plan(own.t_s, phase, target, note=note, revises=revises)

    def summary(self) -> dict[str, float | None]:
        """Solves (each one a plan sent) and the cells solved per solve."""
        cells = [r.cells_solved for r in self.records]
        return {
            "solves": float(len(self.records)),
            "plans_sent": float(sum(r.sent for r in self.records)),
            "cells_solved_median": float(np.median(cells)) if cells else None,
        }

    def drain_records(self) -> list[dict[str, Any]]:
        """The records of the solves since the last call (logged on ``/planner``)."""
        out = drain(self.records, self._drained)
        self._drained = len(self.records)
        return out

    # -- shared geometry ----------------------------------------------------------------------
    @property
    def frame(self) -> GridFrame:
        """The route's axes (x across, y along, z up) in ENU."""
        assert self.route is not None
        return GridFrame(np.array([*self.route.origin_en_m, 0.0]), self.route.course_rad)

    def route_up_m(self, own: AircraftState) -> float:
        """The route's height, ENU up [m]: where the ownship was when it was fixed (its
        altitude held), moved by the difference of the ownship's altitude and height now
        (ENU up falls away from the altitude with the distance from the origin)."""
        assert self.route is not None
        return self.route.altitude_m - (own.alt_msl_m - float(own.pos_enu_m[2]))

    def _along_m(self, own: AircraftState) -> float:
        return float(self.frame.to_local(own.pos_enu_m)[1])

    def conflict_points(
        self, own: AircraftState, tracks: list[Track], dims: int
    ) -> tuple[np.ndarray, np.ndarray]:
        """Each threat at its closest approach to the ownship flying the route from its foot
        on it at its ground speed: route axes, shape (n, 3) [m], and the times [s]."""
        frame = self.frame
        q = frame.to_local(own.pos_enu_m)
        foot = frame.to_enu(np.array([0.0, q[1], self.route_up_m(own)]))
        assert self.route is not None
        c = self.route.course_rad
        v = max(own.ground_speed_mps, 1.0) * np.array([math.sin(c), math.cos(c), 0.0])
        pts, times = line_cpa_points(tracks, own.t_s, foot[:dims], v[:dims])
        full = np.zeros((len(pts), 3))
        full[:, :dims] = pts
        if dims == 2:
            full[:, 2] = self.route_up_m(own)
        return frame.to_local(full).reshape(-1, 3), times

    def moving(self, own: AircraftState, tracks: list[Track]) -> tuple[np.ndarray, np.ndarray]:
        """The threats now in route axes: positions [m] and velocities [m/s], (n, 3)."""
        frame = self.frame
        pos = [frame.to_local(t.pos_enu_m + t.vel_enu_mps * (own.t_s - t.t_s)) for t in tracks]
        vel = [frame.vector_to_local(t.vel_enu_mps) for t in tracks]
        return np.array(pos, dtype=float).reshape(-1, 3), np.array(vel, dtype=float).reshape(-1, 3)

    # -- planning -----------------------------------------------------------------------------
    def solve(
        self, own: AircraftState, tracks: list[Track], zone_m: float
    ) -> Solved:  # pragma: no cover - each subclass solves
        """Place, build and solve the MDP for ``tracks`` (none: the return to the route)."""
        raise NotImplementedError

    def _no_harm(self, own: AircraftState, tracks: list[Track], solved: Solved) -> Solved:
        """The solve, or the route itself when the policy's path, flown at the ground speed
        against the tracks predicted at constant velocity, comes into a near-miss core
        (:func:`harness.plan.clearance.core_closeness`) deeper than the route from here
        would (module docstring, 4): the MDP's cells are reached at their shortest-path
        times, and a detour reaches them later, when a fast intruder is elsewhere."""
        speed = own.ground_speed_mps
        here = np.asarray(own.pos_enu_m, dtype=float)
        path = core_closeness(here, solved.waypoints_enu_m, speed, tracks, own.t_s)
        if path >= 1.0:
            return solved
        assert self.route is not None
        frame = self.frame
        q = frame.to_local(here)
        ahead = max(_BEYOND_ROUTE_S * max(speed, 1.0), 1000.0)
        line = np.array([[float(q[0]), float(q[1]) + ahead, float(q[2])],
                         [float(q[0]), float(q[1]) + 2.0 * ahead, float(q[2])]])  # fmt: skip
        dims = solved.waypoints_enu_m.shape[1]
        straight = frame.to_enu(line)[:, :dims]
        if core_closeness(here, straight, speed, tracks, own.t_s) <= path:
            return solved
        record = replace(solved.record, waypoints_enu_m=straight, goal_enu_m=straight[0])
        return Solved(straight, float(q[1]) + ahead, record)

    def _plan(self, own: AircraftState, d_safe_m: float) -> Plan | None:
        tracks = self._threats.sorted()
        self._hold_course_rad, self._hold_next_s = None, -math.inf
        if not tracks and self.hold_return:
            # The return flown as the route hold from now (module docstring, 5).
            self._mark = ConflictMark.of([], [])
            self.phase = REJOIN
            return self._hold_route(own)
        t0, c0 = time.perf_counter(), time.thread_time()
        solved = self.solve(own, tracks, d_safe_m * (1.0 + self.zone_margin))
        if tracks:
            solved = self._no_harm(own, tracks, solved)
        wall, cpu = time.perf_counter() - t0, time.thread_time() - c0
        _, times = self.conflict_points(own, tracks, 3) if tracks else (None, np.zeros(0))
        self._mark = ConflictMark.of(tracks, list(times))
        self._goal_along_m = solved.goal_along_m
        phase = AVOID if tracks else REJOIN
        self.phase = phase
        r = solved.record
        self.records.append(
            MdpPlanRecord(
                own.t_s, phase, r.start_cell, r.intruders_enu_m, r.waypoints_enu_m,
                r.goal_enu_m, r.threats, r.cells_solved, wall, cpu, True, r.decimals,
                r.iterations, r.path_cells, r.problem, r.frame,
            )
        )  # fmt: skip
        self.solve_wall_s.append(wall)
        self.solve_cpu_s.append(cpu)
        wp = solved.waypoints_enu_m
        via = " ".join("(" + ", ".join(f"{v:.0f}" for v in p) + ")" for p in wp)
        note = (
            f"MDP path {len(self.records)} ({self.name}, encounter mode) around "
            f"{len(tracks)} threat(s), zone {d_safe_m * (1.0 + self.zone_margin):.0f} m; "
            f"waypoints {via}"
        )
        return Plan(own.t_s, phase, PathTarget(wp.copy()), note=note)
