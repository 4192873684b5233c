"""The DO-365 bands planner: fly out of the instantaneous conflict bands, then back to the route.

At every update the planner computes the bands (:func:`harness.plan.bands.guidance.compute`)
against the perceived tracks within ``detection_range_m`` (``harness.plan.bands.route``) and the
ownship's own navigation state — never intruder truth. Its phases:

- ``cruise`` (idle): on the route. When the present course enters a direction band (or a loss
  of well clear has begun), the route — the active leg of the pilot's waypoints, else the
  course, line and altitude flown then — is fixed and a resolution flown.
- ``avoid``: the conflict-free direction nearest the route's direction, ``buffer_deg`` beyond
  the band edge (:func:`~harness.plan.bands.resolution.escape_directions`), on the side the
  shorter turn reaches unless the other is nearer the route by ``side_margin_deg``
  (:func:`~harness.plan.bands.resolution.choose_side`): a :class:`HeadingTarget`, the course
  corrected for the wind.
- ``vertical``: when every direction is in conflict, the conflict-free vertical speed nearest
  the present one, ``vertical_buffer_mps`` beyond the edge (a climb on a tie): an
  :class:`AltitudeProfile` at that rate for one lookahead. The heading is kept, and a later
  turn keeps the climb: the direction bands are those at the present vertical speed.
- ``recover``: inside a loss of well clear (an intruder's loss interval starts now), or with no
  conflict-free direction or vertical speed, the recovery guidance
  (:mod:`harness.plan.bands.recovery`): the recovery direction nearest the present course, or
  the recovery vertical speed nearest the present one, whichever recovers sooner (the larger
  separation on a tie, the direction on a further tie).
- ``return``: the route — its direction, level — has been conflict-free for ``clear_for_s``:
  back to the route's altitude (a profile at half the largest vertical speed), then onto its
  line (:meth:`~harness.plan.route.Route.intercept_course_rad`, re-checked every 2 s),
  then ``cruise`` on the route's course. An intercept course in a band gives way to the
  route's course. The return is one decision: its first plan, the re-aims of its intercept
  after it marked ``revises`` (counted apart from the plans in the run summary). With an
  approach flown, the hand-back is a :class:`Rejoin` instead.

A resolution is kept while it stays conflict-free, and for at least ``hold_s`` even when the
bands reach it (no chattering). A band on the course during the return starts a new
resolution against the same route.
"""

import math
from dataclasses import dataclass, field

import numpy as np

from harness.geometry import crab_angle_rad, wrap_2pi, wrap_pi
from harness.plan.bands.edges import contains
from harness.plan.bands.guidance import Bands, compute, conflicts
from harness.plan.bands.recovery import Recovery, recovery
from harness.plan.bands.resolution import (
    RIGHT,
    choose_side,
    escape_directions,
    escape_vertical_speeds,
    nearest_inside,
)
from harness.plan.bands.route import Route, Traffic, perceived_traffic
from harness.plan.bands.spec import BandsSpec
from harness.plan.bands.volume import WellClearVolume
from harness.plan.base import (
    AltitudeProfile,
    HeadingTarget,
    Perception,
    Plan,
    PlanRecordMessage,
    PlanTarget,
    Rejoin,
)
from harness.plan.route import FlightRoute, route_of
from harness.world.runway import Runway
from harness.world.state import AircraftState

CRUISE = "cruise"  # on the route, no band acted on
AVOID = "avoid"  # flying a conflict-free direction
VERTICAL = "vertical"  # flying a conflict-free vertical speed
RECOVER = "recover"  # recovery guidance inside a loss of well clear
RETURN = "return"  # the route clear: back to its altitude and line
PHASES = (CRUISE, AVOID, VERTICAL, RECOVER, RETURN)
_RETURN_PERIOD_S = 2.0  # [s] the return re-checks the cross-track distance this often
_RETURN_DEADBAND_DEG = 0.5  # a smaller change of the intercept course is not flown [deg]
_ON_COURSE_DEG = 3.0  # the return ends with the course this close to the route's [deg]
_ALTITUDE_TOLERANCE_M = 15.0  # [m] at the route's altitude within this


@dataclass
class BandsPlanner:
    """Resolutions out of the DO-365B bands (module docstring).

    Parameters
    ----------
    spec : BandsSpec
        Its parameters.
    heading_rate_radps : float
        Largest heading rate of its turns [rad/s].
    approach : Runway | None
        The runway the pilot flies an approach to (the hand-back is then a rejoin), or None.
    flight_route : FlightRoute | None
        The pilot's waypoints: the route of an avoidance is the leg active when it begins.
    """

    spec: BandsSpec
    heading_rate_radps: float
    approach: Runway | None = None
    flight_route: FlightRoute | None = None
    name: str = "bands"
    phases: tuple[str, ...] = PHASES
    phase: str = CRUISE
    avoidances: int = 0
    vertical_resolutions: int = 0
    recoveries: int = 0
    hand_backs: int = 0
    route: Route | None = None
    course_rad: float | None = None  # the resolution course flown, None when none is
    vertical_speed_mps: float | None = None  # the resolution vertical speed, or None
    _planned_s: float = -math.inf  # [s] time of the last plan
    _clear_since_s: float | None = None  # [s] since when the route is conflict-free
    _next_return_s: float = 0.0  # [s] next check of the return
    _altitude_pending: bool = False
    _return_planned: bool = False  # the present return has made its first plan
    _largest_rad: float = 0.0
    _planned_course_rad: float | None = None  # [rad] the course of the last heading plan
    _records: list[PlanRecordMessage] = field(default_factory=list)

    def __post_init__(self) -> None:
        s = self.spec
        self._volume = WellClearVolume(s.dmod_m, s.hmd_m, s.zthr_m, s.tthr_s)

    # -- the state machine ------------------------------------------------------------------
    def update(self, own: AircraftState, perception: Perception) -> Plan | None:
        """A new plan when the resolution changes, else None (module docstring)."""
        traffic = perceived_traffic(own, perception, self.spec.detection_range_m)
        s = self.spec
        bands = compute(
            own.pos_enu_m,
            own.vel_enu_mps,
            traffic.pos_enu_m,
            traffic.vel_enu_mps,
            lookahead_s=s.lookahead_s,
            dmod_m=s.dmod_m,
            hmd_m=s.hmd_m,
            zthr_m=s.zthr_m,
            tthr_s=s.tthr_s,
            max_vertical_speed_mps=s.max_vertical_speed_mps,
        )
        plan = self._step(own, bands, traffic)
        if plan is not None:
            self._record(own, plan, bands, traffic)
        return plan

    def _step(self, own: AircraftState, bands: Bands, traffic: Traffic) -> Plan | None:
        recovering = self.spec.recovery and bands.in_loss
        threatened = recovering or bands.direction_in_conflict(own.course_rad)
        if self.phase == CRUISE:
            if not threatened:
                return None
            self.route = route_of(self.flight_route, own)
            plan = self._resolve(own, bands, traffic)
            self.avoidances += plan is not None
            if plan is None:
                self.route = None
            return plan
        if self.phase == RETURN:
            if threatened:
                self.avoidances += 1
                return self._resolve(own, bands, traffic)
            return self._return(own, bands)
        if recovering:
            return self._recover(own, traffic, hold=self.phase == RECOVER)
        if self._route_free(own, traffic):
            self._clear_since_s = own.t_s if self._clear_since_s is None else self._clear_since_s
            if own.t_s - self._clear_since_s >= self.spec.clear_for_s - 1e-9:
                return self._hand_back(own)
        else:
            self._clear_since_s = None
        if self.phase != RECOVER and (
            self._still_free(bands) or own.t_s - self._planned_s < self.spec.hold_s
        ):
            return None
        return self._resolve(own, bands, traffic)

    def _still_free(self, bands: Bands) -> bool:
        """The resolution flown is still out of the bands."""
        if self.phase == AVOID and self.course_rad is not None:
            return not bands.direction_in_conflict(self.course_rad)
        if self.phase == VERTICAL and self.vertical_speed_mps is not None:
            return not bands.vertical_speed_in_conflict(self.vertical_speed_mps)
        return False

    def _route_free(self, own: AircraftState, traffic: Traffic) -> bool:
        """The route's direction, level, at the present ground speed, loses well clear with
        no track within the lookahead."""
        assert self.route is not None
        g, c = own.ground_speed_mps, self.route.course_rad
        v = np.array([[g * math.sin(c), g * math.cos(c), 0.0]])
        p, q = traffic.pos_enu_m, traffic.vel_enu_mps
        return not bool(conflicts(own.pos_enu_m, v, p, q, self.spec.lookahead_s, self._volume)[0])

    # -- resolutions ------------------------------------------------------------------------
    def _resolve(self, own: AircraftState, bands: Bands, traffic: Traffic) -> Plan | None:
        """The resolution the bands leave: a direction, else a vertical speed, else recovery."""
        assert self.route is not None
        s = self.spec
        if s.recovery and bands.in_loss:
            return self._recover(own, traffic, hold=False)
        wanted = self.route.course_rad
        escape = escape_directions(bands.direction_rad, wanted, math.radians(s.buffer_deg))
        if escape is not None:
            right, left = escape
            side = choose_side(right, left, wanted, own.course_rad, math.radians(s.side_margin_deg))
            course = right if side == RIGHT else left
            note = f"route {math.degrees(wanted):.1f}° in a band: fly {math.degrees(course):.1f}°"
            return self._fly_course(own, course, AVOID, note)
        vz = float(own.vel_enu_mps[2])
        escapes = escape_vertical_speeds(
            bands.vertical_speed_mps, vz, s.vertical_buffer_mps, s.max_vertical_speed_mps
        )
        options = [v for v in escapes if v is not None]
        if options:
            rate = min(options, key=lambda v: (abs(v - vz), -v))  # the nearest; a climb on a tie
            self.vertical_resolutions += 1
            note = f"every direction in conflict: fly {rate:+.2f} m/s"
            return self._fly_vertical(own, rate, VERTICAL, note)
        return self._recover(own, traffic, hold=False) if s.recovery else None

    def _recover(self, own: AircraftState, traffic: Traffic, hold: bool) -> Plan | None:
        """The recovery direction or vertical speed (module docstring); with ``hold``, the
        present one is kept while it stays in the recovery bands, and for ``hold_s``."""
        s = self.spec
        rec = recovery(
            own.pos_enu_m,
            own.vel_enu_mps,
            traffic.pos_enu_m,
            traffic.vel_enu_mps,
            lookahead_s=s.lookahead_s,
            dmod_m=s.dmod_m,
            hmd_m=s.hmd_m,
            zthr_m=s.zthr_m,
            tthr_s=s.tthr_s,
            max_vertical_speed_mps=s.max_vertical_speed_mps,
        )
        by_direction = bool(rec.direction_rad) and (
            (rec.direction_recovery_s, -rec.direction_separation)
            <= (rec.vertical_recovery_s, -rec.vertical_separation)
        )
        if hold and (own.t_s - self._planned_s < s.hold_s or self._kept(rec, by_direction)):
            return None
        if by_direction:
            buffer = math.radians(s.buffer_deg)
            course = nearest_inside(rec.direction_rad, own.course_rad, buffer, circular=True)
            assert course is not None
            self.recoveries += 1
            note = (
                f"loss of well clear: recover on {math.degrees(course):.1f}° "
                f"(clear in {rec.direction_recovery_s:.1f} s)"
            )
            return self._fly_course(own, course, RECOVER, note)
        vz = float(own.vel_enu_mps[2])
        rate = nearest_inside(rec.vertical_speed_mps, vz, s.vertical_buffer_mps, circular=False)
        if rate is None:
            return None
        self.recoveries += 1
        note = (
            f"loss of well clear: recover at {rate:+.2f} m/s "
            f"(clear in {rec.vertical_recovery_s:.1f} s)"
        )
        return self._fly_vertical(own, rate, RECOVER, note)

    def _kept(self, rec: Recovery, by_direction: bool) -> bool:
        """The resolution flown is among the recovery bands of the kind chosen."""
        if by_direction and self.course_rad is not None:
            return contains(rec.direction_rad, self.course_rad)
        if not by_direction and self.vertical_speed_mps is not None:
            return contains(rec.vertical_speed_mps, self.vertical_speed_mps)
        return False

    # -- the hand-back ----------------------------------------------------------------------
    def _hand_back(self, own: AircraftState) -> Plan:
        assert self.route is not None
        self.hand_backs += 1
        self.course_rad = self.vertical_speed_mps = None
        self._clear_since_s = None
        if self.approach is not None:
            self.route = None
            reason = "the route is clear of the bands"
            return self._plan(own, CRUISE, Rejoin(reason), "route clear: rejoin the approach")
        self.phase = RETURN
        self._return_planned = False
        self._next_return_s = own.t_s
        self._altitude_pending = abs(own.alt_msl_m - self.route.altitude_m) > _ALTITUDE_TOLERANCE_M
        plan = self._return(own, None)
        assert plan is not None  # the first step always plans
        return plan

    def _return(self, own: AircraftState, bands: Bands | None) -> Plan | None:
        """One step back to the route: its altitude first, then its line."""
        route = self.route
        assert route is not None
        if self._altitude_pending:
            self._altitude_pending = False
            rate = 0.5 * self.spec.max_vertical_speed_mps
            t0, h0 = own.t_s, own.alt_msl_m
            knots = ((t0, h0), (t0 + abs(route.altitude_m - h0) / rate, route.altitude_m))
            note = f"route clear: back to {route.altitude_m:.0f} m"
            return self._plan(own, RETURN, AltitudeProfile(knots), note)
        if own.t_s + 1e-9 < self._next_return_s:
            return None
        self._next_return_s = own.t_s + _RETURN_PERIOD_S
        x = route.cross_track_m(own)
        on_course = abs(wrap_pi(own.course_rad - route.course_rad)) <= math.radians(_ON_COURSE_DEG)
        if abs(x) <= self.spec.rejoin_tolerance_m and on_course:
            self.route = self.course_rad = None
            return self._heading_plan(own, route.course_rad, CRUISE, "back on the route")
        course = route.intercept_course_rad(own)
        if bands is not None and bands.direction_in_conflict(course):
            course = route.course_rad
        last = self.course_rad
        if last is not None and abs(wrap_pi(course - last)) < math.radians(_RETURN_DEADBAND_DEG):
            return None
        note = f"{x:.0f} m right of the route: intercept on {math.degrees(course):.1f}°"
        return self._fly_course(own, course, RETURN, note)

    # -- plans and records ------------------------------------------------------------------
    def _fly_course(self, own: AircraftState, course_rad: float, phase: str, note: str) -> Plan:
        self.course_rad = course_rad
        if self.route is not None and phase != RETURN:
            deviation = abs(wrap_pi(course_rad - self.route.course_rad))
            self._largest_rad = max(self._largest_rad, deviation)
        return self._heading_plan(own, course_rad, phase, note)

    def _heading_plan(self, own: AircraftState, course_rad: float, phase: str, note: str) -> Plan:
        """A heading plan that flies ``course_rad`` [rad] over ground in the ownship's wind."""
        air = own.air_velocity_enu_mps
        crab = crab_angle_rad(course_rad, own.wind_mps[:2], float(np.hypot(air[0], air[1])))
        target = HeadingTarget(wrap_2pi(course_rad + crab), self.heading_rate_radps)
        self._planned_course_rad = course_rad
        return self._plan(own, phase, target, note)

    def _fly_vertical(self, own: AircraftState, rate_mps: float, phase: str, note: str) -> Plan:
        self.vertical_speed_mps = rate_mps
        t, h = own.t_s, own.alt_msl_m
        knots = ((t, h), (t + self.spec.lookahead_s, h + rate_mps * self.spec.lookahead_s))
        return self._plan(own, phase, AltitudeProfile(knots), note)

    def _plan(self, own: AircraftState, phase: str, target: PlanTarget, note: str) -> Plan:
        """The plan, and the phase it begins; every return plan after a hand-back's first
        re-aims the same return (``Plan.revises``), so a count of decisions counts one."""
        revises = phase == RETURN and self._return_planned
        self._return_planned = phase == RETURN
        self.phase = phase
        self._planned_s = own.t_s
        return Plan(own.t_s, phase, target, note=note, revises=revises)

    def _record(self, own: AircraftState, plan: Plan, bands: Bands, traffic: Traffic) -> None:
        target = plan.target
        course = self._planned_course_rad if isinstance(target, HeadingTarget) else None
        vertical = isinstance(target, AltitudeProfile) and plan.phase != RETURN
        route = self.route
        self._records.append(
            {
                "t_s": own.t_s,
                "phase": plan.phase,
                "course_deg": None if course is None else math.degrees(course),
                "vertical_speed_mps": self.vertical_speed_mps if vertical else None,
                "route_course_deg": None if route is None else math.degrees(route.course_rad),
                "direction_bands_deg": [
                    [math.degrees(a), math.degrees(b)] for a, b in bands.direction_rad
                ],
                "vertical_speed_bands_mps": [[a, b] for a, b in bands.vertical_speed_mps],
                "in_loss": bands.in_loss,
                "tracks": list(traffic.icaos),
                "note": plan.note,
            }
        )

    def drain_records(self) -> list[PlanRecordMessage]:
        """The records of the plans made since the last call, oldest first."""
        out, self._records = self._records, []
        return out

    def summary(self) -> dict[str, float | None]:
        """Numbers of avoidances, vertical resolutions, recoveries and hand-backs, and the
        largest deviation from the route's course [deg] (None without an avoidance)."""
        return {
            "avoidances": float(self.avoidances),
            "vertical_resolutions": float(self.vertical_resolutions),
            "recoveries": float(self.recoveries),
            "hand_backs": float(self.hand_backs),
            "max_deviation_deg": math.degrees(self._largest_rad) if self.avoidances else None,
        }


__all__ = ["AVOID", "CRUISE", "PHASES", "RECOVER", "RETURN", "VERTICAL", "BandsPlanner"]
