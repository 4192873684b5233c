"""The sense-and-avoid pilot: plan → smooth → control, from the perception alone.

It flies the ownship. At each sense-and-avoid tick the run loop hands it the station's
perception (tracks and the conflict set, never intruder truth); its planner — any planner of
``harness.plan.registry`` — may answer with a new plan, which the plan follower
(``harness.pilots.follower``) smooths into heading and altitude references within the
aircraft's limits; the inner controller flies them every pilot tick. Its ``update`` takes the
ownship's own state only: no truth of the other aircraft reaches it.

**Its route** is timed commands to its autopilot, flown until the first plan, or waypoints
(:class:`~harness.plan.route.FlightRoute`), flown as a path by the follower. With waypoints,
the planner's avoidance leaves and returns to the active leg, and once the planner hands back
(its idle phase, or one of its ``holding_phases``: :class:`~harness.plan.base.Planner`) the
pilot flies on from the leg the ownship has reached — direct to that leg's end, then the
rest; past the last waypoint, on along the last leg — and does not fly the planner's plans
of those phases while it does.
"""

import math
import time
from collections.abc import Sequence

import numpy as np

from harness.geometry import wrap_pi
from harness.link.ownship import CollisionAction
from harness.metrics.avoidance import AvoidanceSummary, PlannerTiming
from harness.metrics.control import ControlSummary
from harness.metrics.path_tracking import PathTrackingSummary
from harness.metrics.route import RouteTrack
from harness.metrics.timed_tracking import TimedTrackingSummary
from harness.pilots.events import EventKind, PilotEvent, PilotTargets
from harness.pilots.follower import PlanFollower
from harness.pilots.inner import AutopilotLoop, InnerLoop
from harness.pilots.scripted import fire_command
from harness.plan.base import (
    AltitudeProfile,
    GoAround,
    HandsBack,
    HeadingTarget,
    PathTarget,
    Perception,
    Plan,
    Planner,
    PlanRecordMessage,
    RecordingPlanner,
    Rejoin,
)
from harness.plan.registry import check_plan
from harness.plan.route import FlightRoute
from harness.scenario.model import Command
from harness.world.aircraft import ControlCommand
from harness.world.state import AircraftState

ON_ALONG_S = 3600.0  # [s] the route's path ends this far in flight beyond its last waypoint


class SenseAvoidPilot:
    """Flies the ownship along the plans of a collision-avoidance planner.

    Parameters
    ----------
    aircraft_id : str
        The ownship's id.
    planner : Planner | None
        The planner, built with ``follower`` as its manoeuvre predictor; None flies the
        original plan.
    follower : PlanFollower
        Turns plans into the inner loop's references.
    inner : InnerLoop
        The flight controller.
    initial : AircraftState
        The ownship's state at the start.
    avoid : bool
        False flies the original plan whatever is perceived (the baseline run).
    method : str | None
        The method's name as built from the scenario section (a built-in's type, a
        plug-in's name), for the log and the summary; None: the planner's own ``name``.
    entry : str | None
        The ``module:attr`` of the builder it was built with.
    route : sequence of Command
        The ownship's own route, timed commands to its autopilot (``inner`` an
        :class:`~harness.pilots.inner.AutopilotLoop`), flown until the first plan.
    waypoints : FlightRoute | None
        The ownship's own route as waypoints (the planner's ``PlannerContext.route``, the
        same object), flown from the start and again after each hand-back.
    """

    def __init__(
        self,
        aircraft_id: str,
        planner: Planner | None,
        follower: PlanFollower,
        inner: InnerLoop,
        initial: AircraftState,
        avoid: bool = True,
        method: str | None = None,
        entry: str | None = None,
        route: Sequence[Command] = (),
        waypoints: FlightRoute | None = None,
    ) -> None:
        self.id = aircraft_id
        if route and waypoints is not None:
            raise ValueError("a sense-and-avoid route is commands or waypoints, not both")
        self._route = sorted(route, key=lambda c: float(c.at_s or 0.0))
        if self._route and not isinstance(inner, AutopilotLoop):
            raise ValueError("a sense-and-avoid route of commands needs the autopilot loop")
        self.planner = planner
        self.method = method or (planner.name if planner is not None else "none")
        self.entry = entry
        self.follower = follower
        self.inner = inner
        self.initial = initial
        self.avoid = avoid
        # One list with the inner loop's: an approach's phases and the plans, in time order.
        self.events: list[PilotEvent] = inner.events
        self.plans: list[Plan] = []
        self.planner_timing = PlannerTiming()
        # A planner that times its own solves appends to these lists (the same objects).
        for name in ("solve_wall_s", "solve_cpu_s"):
            times = getattr(planner, name, None)
            if isinstance(times, list):
                setattr(self.planner_timing, name, times)
        # Decided once: a protocol isinstance check is too slow for every tick.
        self._recorder = planner if isinstance(planner, RecordingPlanner) else None
        self.waypoints = waypoints
        self._on_route = False  # the follower flies the waypoints
        self._route_base = 0  # the active leg when the follower's path of them began
        self._route_done = False  # the last waypoint reached
        if planner is not None:
            self._holding = (planner.phases[0], *getattr(planner, "holding_phases", ()))
        else:
            self._holding = ()
        if waypoints is not None:
            self._fly_waypoints(initial, f"route: {waypoints.legs} waypoint(s)")

    def perceive(self, own: AircraftState, perception: Perception) -> None:
        """One sense-and-avoid tick: let the planner act on what the station perceived."""
        self.follower.check(own)
        if self._on_route:
            self._track_waypoints(own)
        if not self.avoid or self.planner is None:
            return
        start = time.perf_counter()
        plan = self.planner.update(own, perception)
        self.planner_timing.add(time.perf_counter() - start, plan is not None)
        if self.waypoints is not None and self.planner.phase in self._holding:
            # The hand-back (module docstring): the waypoints are flown, not the plan.
            if plan is not None and not self._on_route:
                check_plan(plan, self.planner, f"aircraft {self.id!r}: planner {self.method!r}")
                self.plans.append(plan)
                n = len(self.plans) - 1
                self.events.append(PilotEvent(own.t_s, self.id, plan.phase, n, plan.note))
            if not self._on_route and self.plans:
                self._resume_waypoints(own)
            return
        if plan is None:
            return
        check_plan(plan, self.planner, f"aircraft {self.id!r}: planner {self.method!r}")
        self.plans.append(plan)
        self._on_route = False
        self.follower.follow(plan, own)
        self.events.append(PilotEvent(own.t_s, self.id, plan.phase, len(self.plans) - 1, plan.note))

    # -- the waypoints --------------------------------------------------------------------
    def _fly_waypoints(self, own: AircraftState, note: str) -> None:
        """Fly the waypoints from the active leg's end on, and on along the last leg (a
        point ``ON_ALONG_S`` of flight beyond the last waypoint: the follower's carrot keeps
        the ownship on that line once the route is flown)."""
        route = self.waypoints
        assert route is not None
        last = route.legs - 1
        leg = route.leg(last)
        u = np.array([np.sin(leg.course_rad), np.cos(leg.course_rad)])
        beyond = route.points_en_m[-1] + ON_ALONG_S * max(own.ground_speed_mps, 1.0) * u
        if route.leg_index == last and route.past_end(own, last, self.follower.reach_m):
            waypoints, altitudes = beyond[None, :], route.altitudes_m[-1:]
            if not self._route_done:  # an avoidance carried the ownship past the last one
                self._route_done = True
                self._waypoint_event(own, route.legs)
            note = f"{note}: on along the last leg, {np.degrees(leg.course_rad):.1f}°"
        else:
            waypoints, altitudes = route.ahead()
            waypoints = np.vstack([waypoints, beyond])
            altitudes = np.append(altitudes, altitudes[-1])
            note = f"{note}: direct to waypoint {route.leg_index + 1}"
        self.follower.follow(Plan(own.t_s, "route", PathTarget(waypoints, None, altitudes)), own)
        # The path error of chapter 6.1 (Figs. 6.4-6.7) is a plan's: the route is not one.
        self.follower.errors.stop()
        self._on_route, self._route_base = True, route.leg_index
        self.events.append(PilotEvent(own.t_s, self.id, EventKind.ROUTE, route.leg_index, note))

    def route_track(self) -> RouteTrack | None:
        """Its waypoints as flown without avoidance (the route metrics' reference): the
        follower's smoothed track through them from the start, on along the last leg, with
        the waypoints' altitudes; None without waypoints."""
        route = self.waypoints
        if route is None:
            return None
        track = self.follower.planned_track_m(self.initial, route.points_en_m[1:])
        leg = route.leg(route.legs - 1)
        u = np.array([np.sin(leg.course_rad), np.cos(leg.course_rad)])
        far = ON_ALONG_S * max(self.initial.ground_speed_mps, 1.0)  # [m] on along it
        track = np.vstack([track, route.points_en_m[-1] + far * u])
        probe = RouteTrack(track, np.zeros(1), route.altitudes_m[:1])
        along: list[float] = []
        k = 0
        for point in route.points_en_m:
            k, _, s, _ = probe.locate(float(point[0]), float(point[1]), k)
            along.append(max(s, along[-1] if along else 0.0))
        alts = route.altitudes_m
        return RouteTrack(track, np.maximum.accumulate(np.array(along)), alts)

    def _track_waypoints(self, own: AircraftState) -> None:
        """The active leg follows the follower's path of the waypoints; each one reached is
        an event."""
        route = self.waypoints
        assert route is not None
        if self._route_done:
            return
        leg = self.follower.path_leg
        index = route.legs if leg is None else self._route_base + leg  # legs: the beyond point
        while route.leg_index < min(index, route.legs - 1):
            route.leg_index += 1
            self._waypoint_event(own, route.leg_index)
        if index >= route.legs:
            self._route_done = True  # the last one reached: on along the last leg
            self._waypoint_event(own, route.legs)

    def _waypoint_event(self, own: AircraftState, index: int) -> None:
        assert self.waypoints is not None
        note = f"waypoint {index} of {self.waypoints.legs} reached"
        self.events.append(PilotEvent(own.t_s, self.id, EventKind.WAYPOINT, index, note))

    def _resume_waypoints(self, own: AircraftState) -> None:
        """The planner has handed back: on from the leg reached (module docstring)."""
        route = self.waypoints
        assert route is not None and self.planner is not None
        for index in route.catch_up(own, self.follower.reach_m):
            self._waypoint_event(own, index)
        if isinstance(self.planner, HandsBack):
            self.planner.hand_back(own)
        self._fly_waypoints(own, f"{self.method} handed back")

    def records_plans(self) -> bool:
        """True when its planner keeps a record of each plan (logged on ``/planner``)."""
        return self._recorder is not None

    def drain_plan_records(self) -> list[PlanRecordMessage]:
        """The planner's records of its plans since the last call, with ``aircraft`` and
        ``planner`` added."""
        if self._recorder is None or self.planner is None:
            return []
        name = self.method
        return [
            {"t_s": r["t_s"], "aircraft": self.id, "planner": name, **r}
            for r in self._recorder.drain_records()
        ]

    def avoidance_summary(self) -> AvoidanceSummary:
        """The phases the planner went through, its first turn and its own figures; the
        plans that only revise the one in force are counted apart."""
        decisions = [p for p in self.plans if not p.revises]
        first = None
        heading_plans = [p for p in self.plans if isinstance(p.target, HeadingTarget)]
        if heading_plans:
            target = heading_plans[0].target
            assert isinstance(target, HeadingTarget)
            first = math.degrees(wrap_pi(target.heading_rad - self.initial.heading_rad))
        planner = self.planner
        return AvoidanceSummary(
            aircraft=self.id,
            planner=self.method,
            plans=len(decisions),
            phases=[(p.phase, p.t_s) for p in decisions],
            first_turn_deg=first,
            details=planner.summary() if planner is not None else {},
            planner_entry=self.entry,
            revisions=len(self.plans) - len(decisions),
        )

    def path_tracking_summary(self) -> PathTrackingSummary | None:
        """The flown track against the smoothed path of each plan (None without a path)."""
        return self.follower.errors.summary(self.id)

    def timed_tracking_summary(self) -> TimedTrackingSummary | None:
        """The flown track against the timed reference, never reset (None without a path)."""
        return self.follower.timed_errors.summary(self.id)

    def control_summary(self) -> ControlSummary | None:
        """The inner loop's flight-control statistics (the energy controller keeps them)."""
        return self.inner.control_summary()

    def collision_action(self) -> CollisionAction:
        """What the ownship is doing about its threats, for the ground station's COLLISION:
        REPORT while it flies its route (no planner, no avoidance, no plan yet, its
        waypoints flown, or the planner in its first phase, its cruise); ASCEND_OR_DESCEND
        while its plan changes altitude (an altitude profile, a go-around, a path whose
        altitudes differ by more than a metre); MOVE_HORIZONTALLY while it flies any other plan."""
        planner = self.planner
        if not self.avoid or planner is None or not self.plans or self._on_route:
            return CollisionAction.REPORT
        if planner.phases and planner.phase == planner.phases[0]:
            return CollisionAction.REPORT
        target = self.plans[-1].target
        if isinstance(target, AltitudeProfile | GoAround):
            return CollisionAction.ASCEND_OR_DESCEND
        if isinstance(target, Rejoin):
            return CollisionAction.REPORT
        if isinstance(target, PathTarget):
            wp = np.asarray(target.waypoints_enu_m, dtype=float)
            alts = target.altitudes_msl_m
            if alts is None and wp.ndim == 2 and wp.shape[1] == 3:
                alts = wp[:, 2]
            if alts is not None and float(np.ptp(alts)) > 1.0:
                return CollisionAction.ASCEND_OR_DESCEND
        return CollisionAction.MOVE_HORIZONTALLY

    def observe(self, events: list[PilotEvent]) -> None:
        """Other pilots' events do not change this pilot."""

    def update(self, own: AircraftState) -> ControlCommand:
        """The controls for this tick, from the ownship's own state (the route's commands
        that are due first, until the first plan)."""
        if self._route:
            self._fly_route(own)
        return self.inner.fly(own)

    def _fly_route(self, own: AircraftState) -> None:
        """Fire the route's due commands; from the first plan on, the planner flies (the
        rest of the route is dropped, said once)."""
        if self.plans:
            n = len(self._route)
            self._route = []
            self.events.append(PilotEvent(
                own.t_s, self.id, EventKind.COMMAND, -1,
                f"the planner flies from here: {n} route command(s) left unflown",
            ))  # fmt: skip
            return
        inner = self.inner
        assert isinstance(inner, AutopilotLoop)
        while self._route and own.t_s >= float(self._route[0].at_s or 0.0) - 1e-9:
            c = self._route.pop(0)
            note = fire_command(inner.autopilot, c)
            self.events.append(PilotEvent(own.t_s, self.id, EventKind.COMMAND, 0, note))

    def targets(self) -> PilotTargets:
        """Targets and references of the inner loops."""
        return self.inner.targets()

    def reference(self) -> dict[str, float] | None:
        """The inner loop's reference, the index of the planner's phase in its ``phases``
        and, while a path is flown, its desired point (``path_east_m``, ``path_north_m``)."""
        planner = self.planner
        index = planner.phases.index(planner.phase) if planner is not None else 0
        out = {**self.inner.reference(), "phase_index": float(index)}
        desired = self.follower.desired_en_m
        if desired is not None:  # the desired point of the path flown (Fig. 6.4)
            out["path_east_m"], out["path_north_m"] = float(desired[0]), float(desired[1])
        return out
