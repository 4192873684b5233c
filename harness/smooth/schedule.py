"""Schedules to references: step chains, piecewise-linear tables, waypoints, and their limits.

A schedule (Tables 5.1 and 5.2's piecewise-linear pitch and altitude, a list of heading
changes, a list of waypoints) becomes a :class:`~harness.smooth.reference.ScalarReference`
whose settling times are the smallest that keep the limits it is built for
(:mod:`harness.smooth.limits`).
"""

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from harness.geometry import wrap_pi
from harness.smooth.basis import Array, Component, Shape
from harness.smooth.limits import (
    HeadingLimits,
    InfeasibleReferenceError,
    PitchAuthority,
    PitchLimits,
    fit_settling,
)
from harness.smooth.reference import ReferenceSample, ScalarReference


def step_chain(
    initial: float,
    steps: Sequence[tuple[float, float]],
    settling_s: Sequence[float],
    name: str = "",
) -> ScalarReference:
    """A chain of steps, each starting no earlier than the previous one has settled.

    Parameters
    ----------
    initial : float
        Value before the first step [unit].
    steps : sequence of (float, float)
        Requested start time [s] and size [unit] of each step.
    settling_s : sequence of float
        Settling time of each step [s].
    name : str
        The reference's name.
    """
    comps = []
    t_free = -math.inf
    for (t0, size), ts in zip(steps, settling_s, strict=True):
        start = max(float(t0), t_free)
        comps.append(Component(Shape.STEP, start, float(size), max(float(ts), 1e-3)))
        t_free = start + ts
    return ScalarReference(float(initial), tuple(comps), name)


def piecewise_linear(
    knots: Sequence[tuple[float, float]], settling_s: float, name: str = ""
) -> ScalarReference:
    """The critically damped response to a piecewise-linear schedule (a table of levels).

    Every corner shares one settling time: the schedule goes through the one filter of
    eq. (29), so the response stays within the schedule's range and ends on its last value.

    Parameters
    ----------
    knots : sequence of (float, float)
        (time [s], value [unit]) in time order; the schedule is linear between knots and
        constant before the first and after the last. Two knots at one time make a jump.
    settling_s : float
        Settling time of every corner [s].
    name : str
        The reference's name.

    Raises
    ------
    ValueError
        For fewer than one knot or times out of order.
    """
    if not knots:
        raise ValueError("a piecewise-linear schedule needs at least one knot")
    times = [float(t) for t, _ in knots]
    if any(b < a for a, b in itertools.pairwise(times)):
        raise ValueError(f"knot times must not decrease, got {times}")
    comps: list[Component] = []
    slope = 0.0
    for k in range(len(knots) - 1):
        (ta, va), (tb, vb) = knots[k], knots[k + 1]
        if tb == ta:
            if vb != va:
                comps.append(Component(Shape.STEP, ta, vb - va, settling_s))
            continue
        new = (vb - va) / (tb - ta)
        if new != slope:
            comps.append(Component(Shape.SLOPE, ta, new - slope, settling_s))
        slope = new
    if slope != 0.0:
        comps.append(Component(Shape.SLOPE, float(knots[-1][0]), -slope, settling_s))
    comps.sort(key=lambda c: c.t0_s)
    return ScalarReference(float(knots[0][1]), tuple(comps), name)


def heading_reference(
    heading0_rad: float,
    changes: Sequence[tuple[float, float]],
    limits: HeadingLimits,
    min_settling_s: float = 0.0,
) -> ScalarReference:
    """A chain of heading changes, each as fast as the heading and roll limits allow.

    Parameters
    ----------
    heading0_rad : float
        Initial heading ψ₀ [rad].
    changes : sequence of (float, float)
        Start time [s] and signed change Δψ [rad] (negative turns left).
    limits : HeadingLimits
        Heading-rate, roll and roll-rate limits.
    min_settling_s : float
        Floor on every step's settling time [s].

    Returns
    -------
    ScalarReference
        Heading ψ* [rad], unwrapped (wrap with :func:`~harness.geometry.wrap_pi`).
    """
    ts = [max(min_settling_s, limits.step_settling(d)) for _, d in changes]
    ref = step_chain(heading0_rad, changes, ts, "heading_rad")
    return fit_settling(ref, limits.ratios, "heading reference")


def pitch_reference(
    pitch0_rad: float,
    knots: Sequence[tuple[float, float]],
    limits: PitchLimits,
    min_settling_s: float = 0.0,
) -> ScalarReference:
    """A smoothed piecewise-linear pitch schedule θ* (Table 5.1) that keeps the pitch limits.

    Parameters
    ----------
    pitch0_rad : float
        Pitch before the schedule [rad] (the first knot's value is relative to nothing: the
        knots are absolute pitch angles; pass ``pitch0_rad`` equal to the first knot).
    knots : sequence of (float, float)
        (time [s], pitch [rad]) of the schedule.
    limits : PitchLimits
        Pitch range, pitch-rate and elevator limits.
    min_settling_s : float
        Floor on the corners' settling time [s].

    Raises
    ------
    InfeasibleReferenceError
        When a knot lies outside the pitch range or a ramp is steeper than the rate limit.
    """
    values = [v for _, v in knots] + [pitch0_rad]
    if min(values) < limits.pitch_min_rad or max(values) > limits.pitch_max_rad:
        raise InfeasibleReferenceError(
            f"pitch schedule spans {math.degrees(min(values)):.2f}°…"
            f"{math.degrees(max(values)):.2f}°, outside the limits "
            f"{math.degrees(limits.pitch_min_rad):.1f}°…{math.degrees(limits.pitch_max_rad):.1f}°"
        )
    ref = piecewise_linear([(knots[0][0], pitch0_rad), *knots], 1.0, "pitch_rad")
    ts = [
        max(
            min_settling_s,
            limits.slope_settling(c.size)
            if c.shape is Shape.SLOPE
            else limits.step_settling(c.size),
        )
        for c in ref.components
    ]
    ref = ref.with_settling(ts)
    return fit_settling(
        ref, lambda s: limits.ratios(s, s.rate, s.accel), "pitch reference", uniform=True
    )


@dataclass(frozen=True)
class AltitudeLimits:
    """Limits an altitude reference must keep, through the flight path it implies.

    The altitude h* is flat: γ* = asin(ḣ*/V), γ̇* = ḧ*/(V cos γ*) and
    γ̈* = (h⃛* + V γ̇*² sin γ*)/(V cos γ*); at constant α the pitch follows γ, so θ̇* = γ̇* and
    the elevator is :class:`PitchAuthority`'s with θ̈* = γ̈*.

    Attributes
    ----------
    airspeed_mps : float
        V [m/s].
    gamma_min_rad, gamma_max_rad : float
        Flight-path range [rad] (the pitch range less the trim α).
    pitch : PitchLimits
        Pitch-rate and elevator limits.
    """

    airspeed_mps: float
    gamma_min_rad: float
    gamma_max_rad: float
    pitch: PitchLimits

    def ratios(self, s: ReferenceSample) -> Array:
        """Worst use of the flight-path, pitch-rate and elevator limits (≤ 1 inside) [-]."""
        gamma, gamma_rate, gamma_accel = flight_path(s, self.airspeed_mps)
        out = np.where(gamma >= 0.0, gamma / self.gamma_max_rad, gamma / self.gamma_min_rad)
        return np.maximum(out, self.pitch.ratios(s, gamma_rate, gamma_accel))


def flight_path(s: ReferenceSample, airspeed_mps: float) -> tuple[Array, Array, Array]:
    """Flight-path angle γ [rad] and its first two derivatives from an altitude reference."""
    sin_g = np.clip(s.rate / airspeed_mps, -0.999, 0.999)
    gamma = np.arcsin(sin_g)
    vc = airspeed_mps * np.cos(gamma)
    gamma_rate = s.accel / vc
    gamma_accel = (s.jerk + airspeed_mps * gamma_rate**2 * sin_g) / vc
    return gamma, gamma_rate, gamma_accel


def altitude_reference(
    knots: Sequence[tuple[float, float]],
    limits: AltitudeLimits,
    min_settling_s: float = 0.0,
) -> ScalarReference:
    """A smoothed piecewise-linear altitude schedule h* (Table 5.2) that keeps its limits.

    Parameters
    ----------
    knots : sequence of (float, float)
        (time [s], altitude [m]) of the schedule.
    limits : AltitudeLimits
        Flight-path, pitch-rate and elevator limits.
    min_settling_s : float
        Floor on the corners' settling time [s].
    """
    ref = piecewise_linear(knots, 1.0, "altitude_m")
    ts = [max(min_settling_s, 1.0) for _ in ref.components]
    return fit_settling(ref.with_settling(ts), limits.ratios, "altitude reference", uniform=True)


def waypoint_heading(
    start_en_m: tuple[float, float],
    heading0_rad: float,
    waypoints_en_m: Sequence[tuple[float, float]],
    limits: HeadingLimits,
    t0_s: float = 0.0,
    reach_m: float = 50.0,
) -> ScalarReference:
    """Heading steps that fly a list of waypoints at constant airspeed.

    Each leg starts with a heading step toward its waypoint; the step's size is solved so that
    the straight line after the turn (as the reference itself flies it) passes through the
    waypoint; the next leg starts at the closest approach to the waypoint.

    Parameters
    ----------
    start_en_m : (float, float)
        Start position, east and north [m].
    heading0_rad : float
        Initial heading [rad].
    waypoints_en_m : sequence of (float, float)
        Waypoints, east and north [m].
    limits : HeadingLimits
        Heading and roll limits (and the airspeed).
    t0_s : float
        When the first turn may start [s].
    reach_m : float
        Waypoints closer than this to the previous one's closest approach are skipped [m].
    """
    v = limits.airspeed_mps
    changes: list[tuple[float, float]] = []
    t, pos, psi = t0_s, np.array(start_en_m, dtype=float), heading0_rad
    for wp in waypoints_en_m:
        target = np.array(wp, dtype=float)
        if float(np.hypot(*(target - pos))) < reach_m:
            continue
        delta = wrap_pi(math.atan2(target[0] - pos[0], target[1] - pos[1]) - psi)
        for _ in range(30):
            p_end, _end = _after_turn(psi, t, delta, pos, limits)
            bearing = math.atan2(target[0] - p_end[0], target[1] - p_end[1])
            new = psi + wrap_pi(bearing - psi - delta) + delta
            step = new - psi
            if abs(step - delta) < 1e-6:
                break
            delta = 0.5 * (delta + step)
        if abs(delta) > 1e-6:
            changes.append((t, delta))
        pos, end = _after_turn(psi, t, delta, pos, limits)
        psi = psi + delta
        direction = np.array([math.sin(psi), math.cos(psi)])
        along = max(0.0, float(np.dot(target - pos, direction)))
        t = end + along / v
        pos = pos + along * direction
    if not changes:
        return ScalarReference(heading0_rad, (), "heading_rad")
    return heading_reference(heading0_rad, changes, limits)


def _after_turn(
    psi: float, t: float, delta: float, pos: Array, limits: HeadingLimits
) -> tuple[Array, float]:
    """Position and time at the end of one heading step from ``pos`` at ``t``."""
    if abs(delta) <= 1e-6:
        return pos, t
    ref = heading_reference(psi, [(t, delta)], limits)
    end = ref.end_s
    return pos + _travel(ref, t, end, limits.airspeed_mps), end


def _travel(ref: ScalarReference, t0: float, t1: float, v: float) -> Array:
    """East/north displacement flying ``ref``'s heading at speed v from t0 to t1 [m]."""
    n = max(2, int((t1 - t0) / 0.05) + 1)
    t = np.linspace(t0, t1, n)
    psi = ref.eval(t).value
    dt = np.diff(t)
    e = np.sum(0.5 * (np.sin(psi[1:]) + np.sin(psi[:-1])) * dt) * v
    nn = np.sum(0.5 * (np.cos(psi[1:]) + np.cos(psi[:-1])) * dt) * v
    return np.array([e, nn])


__all__ = [
    "AltitudeLimits",
    "HeadingLimits",
    "PitchAuthority",
    "PitchLimits",
    "altitude_reference",
    "flight_path",
    "heading_reference",
    "piecewise_linear",
    "pitch_reference",
    "step_chain",
    "waypoint_heading",
]
