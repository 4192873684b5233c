"""The plan follower: any planner's plan → flatness references within the aircraft's limits.

A :class:`~harness.plan.base.Plan` names one of three targets; the follower turns each into
components added, from now on, to the references the inner loop already flies:

- a heading (:class:`HeadingTarget`): one heading step (eqs. 29–37), whose settling time is
  the smallest that keeps the plan's heading rate and the roll and roll-rate limits
  (eqs. 75–78);
- an altitude profile (:class:`AltitudeProfile`): slope changes at its knots, one settling
  time for all (eq. 29's filter of a piecewise-linear schedule), the smallest that keeps the
  flight-path, pitch-rate and elevator limits (eqs. 44–51 through γ = asin(ḣ/V));
- a path (:class:`PathTarget`): heading steps onto the bearing of each waypoint in turn,
  flown by (the smoothed turn onto the next leg starts where it ends on that leg), and for
  a path with heights the altitude profile through them (the plan's altitudes MSL, or 3-D
  waypoints' ENU heights converted to altitude), paced by their times or by the ground
  speed. The follower checks the path at every sense-and-avoid tick and steers
  towards a point ahead on the leg (carrot chasing) when it has drifted off it.

Components superpose (eq. 29 is linear): a new plan leaves the reference continuous in value
and rate however far the previous one had got.
"""

import math
from dataclasses import dataclass, replace

import numpy as np

from harness.errors import HarnessError
from harness.geometry import wrap_pi
from harness.metrics.path_tracking import PathErrorLog
from harness.metrics.timed_tracking import TimedPathErrorLog
from harness.pilots.fly_by import (
    ActivePath,
    carrot_en_m,
    heading_for,
    heading_limits,
    passed_waypoint,
    path_altitudes_m,
    path_knots,
)
from harness.pilots.inner import InnerLoop
from harness.pilots.path_tracker import PathTracker
from harness.plan.base import (
    AltitudeProfile,
    CourseProfile,
    GoAround,
    HeadingTarget,
    PathTarget,
    Plan,
    Rejoin,
)
from harness.smooth.basis import Component, Shape
from harness.smooth.path import TURN_DT_S, bearing_rad, corner_lead_m, smoothed_path_m
from harness.smooth.reference import COMPILED, ScalarReference
from harness.smooth.superpose import profile_components, superpose, truncated
from harness.units import G_MPS2
from harness.world.frames import EnuFrame
from harness.world.limits import AircraftLimits
from harness.world.state import AircraftState


class PlanError(HarnessError, RuntimeError):
    """A plan the pilot cannot fly (a planner's mistake)."""


_bearing = bearing_rad


@dataclass(frozen=True)
class PredictedCourse:
    """The course over ground [rad] of a heading reference flown at an airspeed and angle of
    attack (:meth:`PlanFollower.predict_course`): ψ* − α x / √(1 + x²), x = V ψ̇*/g.

    Attributes
    ----------
    heading : ScalarReference
        The heading reference the pilot would fly [rad].
    airspeed_mps : float
        V [m/s] (at least 1).
    alpha_rad : float
        Angle of attack α [rad].
    """

    heading: ScalarReference
    airspeed_mps: float
    alpha_rad: float

    def __call__(self, t: np.ndarray) -> np.ndarray:
        """The course [rad] at times ``t`` [s], shape (N,)."""
        s = self.heading.eval(t)
        x = self.airspeed_mps * s.rate / G_MPS2
        out: np.ndarray = s.value - self.alpha_rad * (x / np.sqrt(1.0 + x * x))
        return out

    def turn_drift_m(
        self, t_s: float, horizon_s: float, step_s: float, speed_h_mps: float, psi_i_rad: float
    ) -> float:
        """:func:`harness.plan.dgg.track.turn_drift_m` of this course from ``t_s`` [s]: the
        distance the turn covers towards the track ψ_i from its right [m] at the horizontal
        airspeed ``speed_h_mps`` [m/s], sampled every ``step_s`` [s] for ``horizon_s`` [s]
        (compiled where it is built: the course and the sum in one pass, numpy's operations
        in numpy's order; :func:`~harness.plan.dgg.track.turn_drift_reference_m` otherwise)."""
        if COMPILED is None:
            from harness.plan.dgg.track import turn_drift_reference_m

            return turn_drift_reference_m(t_s, speed_h_mps, psi_i_rad, self, horizon_s, step_s)
        drift: float = COMPILED.course_drift(
            self.heading.flat, self.heading.initial, t_s, math.ceil(horizon_s / step_s),
            step_s, self.airspeed_mps, self.alpha_rad, G_MPS2, speed_h_mps, psi_i_rad,
        )  # fmt: skip
        return drift


class PlanFollower:
    """Turns plans into the inner loop's heading and altitude references.

    Parameters
    ----------
    inner : InnerLoop
        The flight controller that flies the references.
    limits : AircraftLimits
        The aircraft's roll, roll-rate, pitch and elevator limits.
    initial : AircraftState
        The state at the start (the first references hold it).
    frame : EnuFrame
        The scenario's ENU frame (a 3-D path's heights are ENU "up": the follower flies the
        altitude of each waypoint, which falls below "up" with the distance from the origin
        as the Earth curves away from the tangent plane, about 18 m at 15 km).
    reach_m : float
        Distance at which the last waypoint counts as reached [m].
    aim_tolerance_rad : float
        Bearing error to the carrot that, once the heading reference is this close to its
        target, makes the follower steer again [rad].
    lookahead_s : float
        How far ahead on the leg the carrot is, in time of flight [s].
    settle_tolerance_rad : float | None
        How close the heading reference must be to its target before the carrot is steered
        to [rad]; None: ``aim_tolerance_rad``.
    min_settling_s : float
        Floor on the settling time of an altitude profile's corners [s] (the energy pilot's
        ``min_settling_s``: its pitch loop is not fast enough for the sharpest reference the
        limits allow).
    tracker : PathTracker | None
        Track paths instead of flying them by (module docstring): their course as one timed
        reference, corrected at every control tick by this tracker (an inner loop with
        ``set_path_guidance``: the energy controller); None flies them by.
    """

    def __init__(
        self,
        inner: InnerLoop,
        limits: AircraftLimits,
        initial: AircraftState,
        frame: EnuFrame,
        reach_m: float = 50.0,
        aim_tolerance_rad: float = math.radians(1.0),
        lookahead_s: float = 20.0,
        min_settling_s: float = 5.0,
        settle_tolerance_rad: float | None = None,
        tracker: PathTracker | None = None,
    ) -> None:
        self.lookahead_s = lookahead_s
        self.tracker = tracker
        self._tracking = False  # the tracker guides the inner loop
        self.inner = inner
        self.frame = frame
        self.reach_m = reach_m
        self.aim_tolerance_rad = aim_tolerance_rad
        self.settle_tolerance_rad = (
            aim_tolerance_rad if settle_tolerance_rad is None else settle_tolerance_rad
        )
        self.min_settling_s = min_settling_s
        self.limits = limits
        self.heading = ScalarReference(initial.heading_rad, (), "heading_rad")
        self.altitude = inner.altitude_reference()
        self._path: ActivePath | None = None
        # The flown track against the smoothed path of the plan in force (Figs. 6.4–6.7).
        self.errors = PathErrorLog()
        # ... and against the timed reference, never reset (the strict reading).
        self.timed_errors = TimedPathErrorLog()
        self.desired_en_m: np.ndarray | None = None

    @property
    def path_leg(self) -> int | None:
        """The leg of the path being flown (0: towards its first waypoint), None when no path
        is flown (none given, or its last waypoint reached)."""
        return None if self._path is None else self._path.leg

    # -- plans ----------------------------------------------------------------------------
    def follow(self, plan: Plan, own: AircraftState) -> None:
        """Fly a new plan from now on.

        A go-around goes to the approach being flown; any other plan takes over from an
        approach's guidance, from the heading, altitude and airspeed it flies now.
        """
        target = plan.target
        if not isinstance(target, PathTarget | AltitudeProfile):
            self._end_tracking(own.t_s)  # a heading, a go-around or a rejoin ends a path
        if isinstance(target, GoAround):
            if not self.inner.go_around(own.t_s, target.reason):
                raise PlanError(f"t = {own.t_s:.2f} s: a go-around, but no approach is flown")
            self._path = None  # the approach guidance flies the circuit
            self._stop_errors(own.t_s)
            return
        if isinstance(target, Rejoin):
            self._path = None
            self._stop_errors(own.t_s)
            if self.inner.rejoin(own.t_s):
                heading = self.inner.heading_reference()
                if heading is not None:
                    self.heading = heading
                self.altitude = self.inner.altitude_reference()
            return
        if self.inner.release(own.t_s):
            self._end_tracking(own.t_s)
            heading = self.inner.heading_reference()
            assert heading is not None
            self.heading = heading
            self.altitude = self.inner.altitude_reference()
            self._path = None
        if isinstance(target, HeadingTarget):
            self._path = None
            self._stop_errors(own.t_s)
            change = wrap_pi(target.heading_rad - self._heading_target(own.t_s))
            self._set_heading(self._with_step(own, change, target.heading_rate_radps))
        elif isinstance(target, AltitudeProfile):
            self._set_altitude(self._with_profile(own, target.knots))
        elif isinstance(target, PathTarget):
            wp = np.asarray(target.waypoints_enu_m, dtype=float)
            times = None if target.times_s is None else np.asarray(target.times_s, dtype=float)
            self._path = ActivePath(wp, times, None, 0, np.array(own.pos_enu_m[:2], float))
            self._path.altitudes_m = path_altitudes_m(target, wp, self.frame)
            if self.tracker is not None:
                self._track_path(own)
            else:
                self._fly_path(own)
                if wp.shape[1] == 2:  # the lateral path error of chapter 6.1 (Figs. 6.4-6.7)
                    self._start_desired_path(own, wp[:, :2])
                else:
                    self._stop_errors(own.t_s)
        if plan.airspeed_mps is not None:
            self.inner.set_airspeed(plan.airspeed_mps, own.t_s)

    def planned_track_m(self, own: AircraftState, waypoints_en_m: np.ndarray) -> np.ndarray:
        """The ground track [m], shape (M, 2), of a path of ``waypoints_en_m`` (east, north
        [m], shape (K, 2)) flown from ``own`` on its course at its ground speed: the turn
        onto the first leg, the legs, and their fly-by corners at the follower's limits."""
        limits = heading_limits(self._limits_now(), own.airspeed_mps, None)
        pos = np.asarray(own.pos_enu_m[:2], dtype=float)
        v = max(own.ground_speed_mps, 1.0)
        return smoothed_path_m(pos, own.course_rad, waypoints_en_m, limits, v, self.reach_m)

    def _start_desired_path(self, own: AircraftState, waypoints_en_m: np.ndarray) -> None:
        """The smoothed path this plan's references fly (the error's reference): the
        heading reference now in force until it settles, flown from here at the present
        ground speed, then the legs and their fly-by corners."""
        v = max(own.ground_speed_mps, 1.0)
        end = max(self.heading.end_s, own.t_s)
        t = np.arange(own.t_s, end + TURN_DT_S, TURN_DT_S)
        psi = self.heading.eval(t).value
        step = v * TURN_DT_S * np.column_stack([np.sin(psi), np.cos(psi)])
        pos = np.asarray(own.pos_enu_m[:2], dtype=float)
        first = pos + np.vstack([np.zeros((1, 2)), np.cumsum(step[:-1], axis=0)])
        limits = heading_limits(self._limits_now(), own.airspeed_mps, None)
        track = smoothed_path_m(pos, float(psi[-1]), waypoints_en_m, limits, v, self.reach_m, first)
        self.errors.start(track)
        self.timed_errors.start(own.t_s, track, v, pos)

    def _track_path(self, own: AircraftState) -> None:
        """Track the path just set: its course as one timed reference from the one in force
        (:func:`~harness.smooth.timed_path.timed_path`), the tracker guiding the inner loop
        along its trajectory; its altitude profile as a fly-by's."""
        path, tracker = self._path, self.tracker
        assert path is not None and tracker is not None
        pos = np.asarray(own.pos_enu_m[:2], dtype=float)
        course_now = self.heading
        if not self._tracking:  # a heading reference: the course is the heading less the crab
            crab = heading_for(own, course_now.target) - course_now.target
            course_now = ScalarReference(
                course_now.initial - crab, course_now.components, "course_rad"
            )
        limits = heading_limits(self._limits_now(), own.airspeed_mps, None)
        planned = tracker.plan(own, course_now, path.waypoints_enu_m[:, :2], limits, self.reach_m)
        v = planned.speed_mps
        self._set_heading(planned.course)
        tracker.reference.start(own.t_s, planned.track_en_m, v, pos)
        if not self._tracking:
            self.inner.set_path_guidance(tracker, own.t_s)
            self._tracking = True
        if path.altitudes_m is not None:
            self._set_altitude(self._with_profile(own, path_knots(own, path)))
        if path.waypoints_enu_m.shape[1] == 2:  # chapter 6.1's error (Figs. 6.4-6.7)
            self.errors.start(planned.track_en_m)
            self.timed_errors.start(own.t_s, planned.track_en_m, v, pos)
        else:
            self._stop_errors(own.t_s)

    def _end_tracking(self, t_s: float) -> None:
        """Stop tracking (if tracking): the heading reference continues from the last
        guided one."""
        if not self._tracking:
            return
        assert self.tracker is not None
        self.inner.set_path_guidance(None, t_s)
        heading = self.inner.heading_reference()
        if heading is not None:
            self.heading = heading
        self.tracker.reset()
        self._tracking = False

    def _stop_errors(self, t_s: float) -> None:
        """No path's error measured from ``t_s`` [s] on."""
        self.errors.stop()
        self.timed_errors.stop(t_s)

    def check(self, own: AircraftState) -> None:
        """Keep a path on track (every sense-and-avoid tick): fly by a waypoint when the turn
        onto the next leg should start, and steer towards a carrot ``lookahead_s`` ahead on
        the leg when, the last turn nearly done, the heading target is more than
        ``aim_tolerance_rad`` off its bearing."""
        path = self._path
        if path is None:
            self.desired_en_m = None
            return
        pos = np.asarray(own.pos_enu_m[:2], dtype=float)
        self.desired_en_m = self.errors.sample(own.t_s, pos)
        self.timed_errors.sample(own.t_s, pos)
        wp = path.waypoints_enu_m[:, :2]
        advanced = False
        while path.leg < len(wp) and self._reached(own, pos, path):
            path.prev_en_m = wp[path.leg]
            path.leg += 1
            path.lead_m = None
            advanced = True
        if path.leg >= len(wp):
            self._path = None
            self._stop_errors(own.t_s)
            self._end_tracking(own.t_s)
            return
        if self._tracking:
            return  # the tracker corrects the track at every control tick
        if advanced and path.prev_en_m is not None:
            # The fly-by turn: onto the new leg's course, which it ends on.
            self._steer(own, _bearing(path.prev_en_m, wp[path.leg]))
            return
        carrot = carrot_en_m(own, pos, path, self.lookahead_s)
        target = self._heading_target(own.t_s)
        off = wrap_pi(heading_for(own, _bearing(pos, carrot)) - target)
        settled = abs(wrap_pi(self.heading.at(own.t_s)[0] - target)) < self.settle_tolerance_rad
        if settled and abs(off) > self.aim_tolerance_rad:
            self._steer(own, _bearing(pos, carrot))

    def _reached(self, own: AircraftState, pos: np.ndarray, path: ActivePath) -> bool:
        """Past the current waypoint, or where the turn onto the next leg starts
        (:func:`~harness.pilots.fly_by.passed_waypoint`)."""

        def lead(from_rad: float, to_rad: float, rate_radps: float | None) -> float:
            return self._corner_lead_m(own, from_rad, to_rad, rate_radps)

        return passed_waypoint(pos, path, self.reach_m, lead)

    def _corner_lead_m(
        self, own: AircraftState, from_rad: float, to_rad: float, rate_radps: float | None
    ) -> float:
        """How far before a waypoint the turn from one leg's course onto the next must start
        for the smoothed turn to end on the next leg [m] (:func:`corner_lead_m`)."""
        limits = heading_limits(self._limits_now(), own.airspeed_mps, rate_radps)
        return corner_lead_m(from_rad, to_rad, limits, max(own.ground_speed_mps, 1.0), self.reach_m)

    def predict_course(
        self, own: AircraftState, change_rad: float, rate_radps: float
    ) -> CourseProfile:
        """The course over ground [rad] the pilot would fly after a further heading change of
        ``change_rad`` from its present target (a planner's lookahead).

        In a banked turn the velocity leaves the nose by the angle of attack tilted with the
        bank: with body velocity V(cos α, 0, sin α) rolled by φ, its sideways part is
        −V sin α sin φ, so the course is ψ* − α sin φ, with φ = atan(V ψ̇*/g) (eq. 75), and
        sin φ = x / √(1 + x²) for x = tan φ = V ψ̇*/g (no arctangent and sine to evaluate:
        a planner asks thousands of samples of it every sense-and-avoid tick). The RCAM flies
        at α ≈ −5° at 150 m/s (its zero-lift angle is −11.5°): its course leads the heading
        into a 15° banked turn by about 1.4°.
        """
        ref = self._with_step(own, change_rad, rate_radps)
        return PredictedCourse(ref, max(own.airspeed_mps, 1.0), own.alpha_rad)

    # -- references -----------------------------------------------------------------------
    def _limits_now(self) -> AircraftLimits:
        """The limits turns are smoothed to now: the roll-rate limit less the margin the
        inner loop measures for the air's own roll rates (at most half of it;
        :class:`~harness.control.disturbance.RollRateMargin`). In calm air the margin is the
        tracking's numerics, micro-degrees per second."""
        margin = self.inner.roll_rate_margin_rps()
        if margin <= 0.0:
            return self.limits
        rate = self.limits.roll_rate_max_rps
        return replace(self.limits, roll_rate_max_rps=max(0.5 * rate, rate - margin))

    def _heading_target(self, t_s: float) -> float:
        return truncated(self.heading, t_s).target

    def _set_heading(self, ref: ScalarReference) -> None:
        self.heading = ref
        self.inner.set_heading(ref)

    def _set_altitude(self, ref: ScalarReference) -> None:
        self.altitude = ref
        self.inner.set_altitude(ref)

    def _with_step(
        self, own: AircraftState, change_rad: float, rate_radps: float | None
    ) -> ScalarReference:
        """The heading reference under way plus a step of ``change_rad`` starting now."""
        limits = heading_limits(self._limits_now(), own.airspeed_mps, rate_radps)
        base = truncated(self.heading, own.t_s)
        ts = max(limits.step_settling(change_rad), 1e-3)
        step = Component(Shape.STEP, own.t_s, change_rad, ts)
        return superpose(base, [step], limits.ratios, own.t_s, limits.keeps)

    def _with_profile(
        self, own: AircraftState, knots: tuple[tuple[float, float], ...]
    ) -> ScalarReference:
        """The altitude reference under way, turned onto the profile's knots from now."""
        limits = self.inner.altitude_limits(own)
        base = truncated(self.altitude, own.t_s)
        comps = profile_components(base, knots, own.t_s, max(self.min_settling_s, 1.0))
        return superpose(base, comps, limits.ratios, own.t_s)

    def _fly_path(self, own: AircraftState) -> None:
        """Aim at the path's first waypoint; for a 3-D path, the altitude profile through
        the waypoints' heights."""
        path = self._path
        assert path is not None
        self._steer(own)
        if path.altitudes_m is not None:
            self._set_altitude(self._with_profile(own, path_knots(own, path)))

    def _steer(self, own: AircraftState, course_rad: float | None = None) -> None:
        """A heading step onto ``course_rad``, by default the bearing of the current
        waypoint [rad]."""
        path = self._path
        assert path is not None
        pos = np.asarray(own.pos_enu_m[:2], dtype=float)
        bearing = _bearing(pos, path.waypoints_enu_m[path.leg, :2])
        if course_rad is not None:
            bearing = course_rad
        # The path is over ground: in a wind the nose points off the bearing by the crab angle.
        change = wrap_pi(heading_for(own, bearing) - self._heading_target(own.t_s))
        if abs(change) > 1e-6:
            self._set_heading(self._with_step(own, change, path.rate_radps))
