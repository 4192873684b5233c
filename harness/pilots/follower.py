"""The plan follower: any planner's plan → flatness references within the aircraft's limits.

A :class:`~harness.plan.base.Plan` names one of three targets; the follower turns each into
components added, from now on, to the references the inner loop already flies:

- a heading (:class:`HeadingTarget`): one heading step (eqs. 29–37), whose settling time is
  the smallest that keeps the plan's heading rate and the roll and roll-rate limits
  (eqs. 75–78);
- an altitude profile (:class:`AltitudeProfile`): slope changes at its knots, one settling
  time for all (eq. 29's filter of a piecewise-linear schedule), the smallest that keeps the
  flight-path, pitch-rate and elevator limits (eqs. 44–51 through γ = asin(ḣ/V));
- a path (:class:`PathTarget`): heading steps that fly its waypoints (each turn solved so the
  line after it passes through the next waypoint), and for a 3-D path the altitude profile
  through the waypoints' heights, paced by their times or by the ground speed. The follower
  checks the path at every sense-and-avoid tick and flies the rest of it again from where the
  aircraft is when it has drifted more than ``path_tolerance_m`` off its leg.

Components superpose (eq. 29 is linear): a new plan leaves the reference continuous in value
and rate however far the previous one had got.
"""

import itertools
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from harness.pilots.inner import InnerLoop
from harness.plan.base import (
    AltitudeProfile,
    CourseProfile,
    HeadingTarget,
    PathTarget,
    Plan,
)
from harness.smooth.basis import Array, Component, Shape
from harness.smooth.limits import HeadingLimits
from harness.smooth.reference import ReferenceSample, ScalarReference
from harness.smooth.schedule import waypoint_heading
from harness.units import G_MPS2, wrap_pi
from harness.world.limits import AircraftLimits
from harness.world.state import AircraftState

_STRETCH = 1.02  # settling-time growth per try while a superposed reference breaks a limit
_TRIES = 400


def heading_limits(
    limits: AircraftLimits, airspeed_mps: float, heading_rate_radps: float | None
) -> HeadingLimits:
    """The smoother's heading limits: a heading-rate bound (eq. 37) and the aircraft's roll
    and roll-rate limits (eqs. 75–78), at an airspeed [m/s]."""
    return HeadingLimits(
        airspeed_mps=max(airspeed_mps, 1.0),
        heading_rate_max_rps=heading_rate_radps,
        roll_max_rad=limits.roll_max_rad,
        roll_rate_max_rps=limits.roll_rate_max_rps,
    )


def truncated(ref: ScalarReference, t_s: float) -> ScalarReference:
    """The reference without its components that start after ``t_s`` (the part already
    under way)."""
    return ScalarReference(
        ref.initial, tuple(c for c in ref.components if c.t0_s <= t_s), ref.name
    )


def superpose(
    base: ScalarReference,
    new: list[Component],
    ratios: Callable[[ReferenceSample], Array],
    t_s: float,
) -> ScalarReference:
    """``base`` plus the ``new`` components, their (common) settling time stretched until the
    sum keeps its limits from ``t_s`` on (use ≤ 1 − 10⁻³ of each)."""
    if not new:
        return base
    scale = 1.0
    candidate = base
    for _ in range(_TRIES):
        comps = tuple(Component(c.shape, c.t0_s, c.size, c.settling_s * scale) for c in new)
        candidate = ScalarReference(base.initial, (*base.components, *comps), base.name)
        end = max(c.t0_s + 3.0 * c.settling_s for c in comps) + 1.0
        t = np.arange(t_s, end, min(0.1, 0.02 * min(c.settling_s for c in comps)))
        if float(np.max(ratios(candidate.eval(t)))) <= 1.0 - 1e-3:
            return candidate
        scale *= _STRETCH
    return candidate


def profile_components(
    base: ScalarReference, knots: tuple[tuple[float, float], ...], t_s: float, settling_s: float
) -> list[Component]:
    """Components that turn ``base``'s schedule (as under way at ``t_s``) into the
    piecewise-linear ``knots`` from ``t_s`` on, ending level (zero slope)."""
    value0 = base.schedule(t_s)
    slope0 = base.final_slope
    points = [(t_s, value0)] + [(max(t, t_s), v) for t, v in knots]
    comps: list[Component] = []
    slope = slope0
    for (ta, va), (tb, vb) in itertools.pairwise(points):
        if tb - ta < 1e-6:
            if abs(vb - va) > 1e-9:
                comps.append(Component(Shape.STEP, ta, vb - va, settling_s))
            continue
        wanted = (vb - va) / (tb - ta)
        if wanted != slope:
            comps.append(Component(Shape.SLOPE, ta, wanted - slope, settling_s))
        slope = wanted
    if slope != 0.0:
        comps.append(Component(Shape.SLOPE, points[-1][0], -slope, settling_s))
    return comps


@dataclass
class _ActivePath:
    """The path being flown: its waypoints and the leg the aircraft is on."""

    waypoints_enu_m: np.ndarray  # (K, 2 or 3)
    times_s: np.ndarray | None
    rate_radps: float | None  # heading-rate bound; None: the roll limits alone
    leg: int = 0
    prev_en_m: np.ndarray | None = None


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
    path_tolerance_m : float
        Cross-track distance off a path's leg that makes the follower fly the rest of the
        path again from where the aircraft is [m].
    """

    def __init__(
        self,
        inner: InnerLoop,
        limits: AircraftLimits,
        initial: AircraftState,
        path_tolerance_m: float = 30.0,
    ) -> None:
        self.inner = inner
        self.limits = limits
        self.path_tolerance_m = path_tolerance_m
        self.heading = ScalarReference(initial.heading_rad, (), "heading_rad")
        self.altitude = inner.altitude_reference()
        self._msl_minus_up_m = initial.alt_msl_m - float(initial.pos_enu_m[2])
        self._path: _ActivePath | None = None

    # -- plans ----------------------------------------------------------------------------
    def follow(self, plan: Plan, own: AircraftState) -> None:
        """Fly a new plan from now on."""
        target = plan.target
        if isinstance(target, HeadingTarget):
            self._path = None
            change = wrap_pi(target.heading_rad - self._heading_target(own.t_s))
            self._set_heading(self._with_step(own, change, target.heading_rate_radps))
        elif isinstance(target, AltitudeProfile):
            self._set_altitude(self._with_profile(own, target.knots))
        elif isinstance(target, PathTarget):
            wp = np.asarray(target.waypoints_enu_m, dtype=float)
            times = None if target.times_s is None else np.asarray(target.times_s, dtype=float)
            self._path = _ActivePath(wp, times, None, 0, np.array(own.pos_enu_m[:2], float))
            self._fly_path(own)
        if plan.airspeed_mps is not None:
            self.inner.set_airspeed(plan.airspeed_mps, own.t_s)

    def check(self, own: AircraftState) -> None:
        """Keep a path on track: advance its leg, and fly the rest again when the aircraft is
        more than ``path_tolerance_m`` off the leg once the last turn has settled."""
        path = self._path
        if path is None:
            return
        pos = np.asarray(own.pos_enu_m[:2], dtype=float)
        wp = path.waypoints_enu_m
        while path.leg < len(wp):
            a = path.prev_en_m if path.prev_en_m is not None else pos
            b = wp[path.leg, :2]
            leg = b - a
            length = float(np.hypot(*leg))
            if length < 1e-6 or float((pos - a) @ leg) / length >= length:
                path.prev_en_m = b
                path.leg += 1
                continue
            break
        if path.leg >= len(wp):
            self._path = None
            return
        a = path.prev_en_m if path.prev_en_m is not None else pos
        leg = wp[path.leg, :2] - a
        length = max(float(np.hypot(*leg)), 1e-6)
        cross = float(np.cross(leg / length, pos - a))
        if abs(cross) > self.path_tolerance_m and own.t_s >= self.heading.end_s:
            self._fly_path(own)

    def predict_course(
        self, own: AircraftState, change_rad: float, rate_radps: float
    ) -> CourseProfile:
        """The course over ground [rad] the pilot would fly after a further heading change of
        ``change_rad`` from its present target (a planner's lookahead).

        In a banked turn the velocity leaves the nose by the angle of attack tilted with the
        bank: with body velocity V(cos α, 0, sin α) rolled by φ, its sideways part is
        −V sin α sin φ, so the course is ψ* − α sin φ, with φ = atan(V ψ̇*/g) (eq. 75). The
        RCAM flies at α ≈ −5° at 150 m/s (its zero-lift angle is −11.5°): its course leads
        the heading into a 15° banked turn by about 1.4°.
        """
        ref = self._with_step(own, change_rad, rate_radps)
        v, alpha = max(own.airspeed_mps, 1.0), own.alpha_rad

        def course(t: np.ndarray) -> np.ndarray:
            s = ref.eval(t)
            bank = np.arctan(v * s.rate / G_MPS2)
            out: np.ndarray = s.value - alpha * np.sin(bank)
            return out

        return course

    # -- references -----------------------------------------------------------------------
    def _heading_target(self, t_s: float) -> float:
        return truncated(self.heading, t_s).target

    def _set_heading(self, ref: ScalarReference) -> None:
        self.heading = ref
        self.inner.set_heading(ref)

    def _set_altitude(self, ref: ScalarReference) -> None:
        self.altitude = ref
        self.inner.set_altitude(ref)

    def _with_step(
        self, own: AircraftState, change_rad: float, rate_radps: float
    ) -> ScalarReference:
        """The heading reference under way plus a step of ``change_rad`` starting now."""
        limits = heading_limits(self.limits, own.airspeed_mps, rate_radps)
        base = truncated(self.heading, own.t_s)
        ts = max(limits.step_settling(change_rad), 1e-3)
        step = Component(Shape.STEP, own.t_s, change_rad, ts)
        return superpose(base, [step], limits.ratios, own.t_s)

    def _with_profile(
        self, own: AircraftState, knots: tuple[tuple[float, float], ...]
    ) -> ScalarReference:
        """The altitude reference under way, turned onto the profile's knots from now."""
        limits = self.inner.altitude_limits(own)
        base = truncated(self.altitude, own.t_s)
        comps = profile_components(base, knots, own.t_s, 1.0)
        return superpose(base, comps, limits.ratios, own.t_s)

    def _fly_path(self, own: AircraftState) -> None:
        """Heading steps (and for a 3-D path the altitude profile) for the rest of the path."""
        path = self._path
        assert path is not None
        rest = path.waypoints_enu_m[path.leg :]
        base = truncated(self.heading, own.t_s)
        limits = heading_limits(self.limits, own.airspeed_mps, path.rate_radps)
        pos = (float(own.pos_enu_m[0]), float(own.pos_enu_m[1]))
        steps = waypoint_heading(
            pos, base.target, [(float(p[0]), float(p[1])) for p in rest], limits, own.t_s
        )
        self._set_heading(superpose(base, list(steps.components), limits.ratios, own.t_s))
        path.prev_en_m = np.array(pos)
        if rest.shape[1] == 3:
            self._set_altitude(self._with_profile(own, self._path_knots(own, path, rest)))

    def _path_knots(
        self, own: AircraftState, path: _ActivePath, rest: np.ndarray
    ) -> tuple[tuple[float, float], ...]:
        """(time [s], altitude MSL [m]) of the remaining waypoints of a 3-D path."""
        if path.times_s is not None:
            times = path.times_s[path.leg :]
        else:
            pts = np.vstack([np.asarray(own.pos_enu_m[:2]), rest[:, :2]])
            dist = np.cumsum(np.hypot(*np.diff(pts, axis=0).T))
            times = own.t_s + dist / max(own.ground_speed_mps, 1.0)
        alts = rest[:, 2] + self._msl_minus_up_m
        return tuple((float(t), float(h)) for t, h in zip(times, alts, strict=True))
