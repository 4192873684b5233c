"""Settling times that respect an aircraft's limits: eqs. (37), (46), (47)–(51), (75)–(78).

A reference is first given the closed-form lower bound of each component's settling time, then
checked on a dense grid against every limit it was built for; a component whose window holds a
violation (overlapping components add up) is slowed down until none is left. The grid check
is what guarantees the result; the closed forms only make it start close.

Derivations (ω = 5.83/t_s, step of size Δ; see docs/flight-control.md):

- heading rate, eq. (37): max ψ̇* = ωΔ/e at t = t_s/5.83, so t_s ≥ 5.83|Δψ|/(e·ψ̇_max);
- pitch rate, eq. (46): the same for θ;
- roll angle, eqs. (75)–(78): a coordinated turn needs φ* = atan(V_a ψ̇*/g), largest where
  ψ̇* is, so |φ*| ≤ φ_max ⇔ ψ̇_max = g·tan φ_max / V_a and t_s ≥ 5.83|Δψ|V_a/(e·g·tan φ_max).
  The thesis prints eq. (78) as an equality; it is the smallest admissible t_s;
- roll rate: φ̇* = V_a g ψ̈*/(g² + V_a² ψ̇*²) (eq. 76 corrected: its factor (1 − 5.83/t_s) lacks
  the t, and its denominator's g is g²); |φ̇*| is largest at t = 0, where ψ̇* = 0 and
  ψ̈* = ω²Δψ: t_s ≥ 5.83·√(V_a|Δψ| / (g·φ̇_max));
- elevator, eqs. (47)–(51): see :class:`PitchAuthority`.
"""

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from harness.errors import HarnessError
from harness.smooth.basis import (
    SETTLING_FACTOR,
    Array,
    Component,
    Shape,
    slope_settling_for_accel,
    step_settling_for_rate,
)
from harness.smooth.reference import COMPILED, ReferenceSample, ScalarReference
from harness.units import G_MPS2

_TOLERANCE = 1e-3  # relative margin kept below every limit, covers the grid's resolution
_MAX_STRETCHES = 2000


class InfeasibleReferenceError(HarnessError, ValueError):
    """No settling time makes the schedule respect a limit (e.g. a ramp steeper than allowed)."""


@dataclass(frozen=True)
class PitchAuthority:
    """The elevator a pitch reference needs, from eq. (47) with α held at trim.

    Eq. (5) with the RCAM's moments (``harness.control``) gives, about the trim where the
    static moment balances, δe* = δe_trim + (I_y θ̈* + c_q θ̇*) / M_θ,δe: ``c_q`` is the pitch
    damping of ∂F/∂θ̇ (eq. 9's θ̇ term) and M_θ,δe < 0 for a surface whose positive deflection
    pitches the nose down. For a step Δθ this is δe_trim + ω²Δθ e^{−ωt}[I_y + (c_q − I_yω)t]/M,
    whose extremes are at t = 0 (I_y ω² Δθ / M, the thesis's eq. 50 "14θ/t_s²" at ρ = 1.225,
    V = 80 m/s) and at t* = (c_q − 2I_yω)/(ω(c_q − I_yω)) when t* > 0. The thesis's eq. (50)
    adds a constant 0.1 rad where the model's own trim δe_trim (negative for the RCAM) belongs,
    and bounds |δe| symmetrically where the RCAM's tailplane range is −25°…+10°.

    Attributes
    ----------
    inertia_kgm2 : float
        I_y [kg·m²].
    elevator_power_nm_per_rad : float
        M_θ,δe [N·m/rad].
    damping_nms_per_rad : float
        c_q, the pitch damping [N·m·s/rad], ≥ 0.
    elevator_trim_rad : float
        Elevator at trim [rad].
    elevator_min_rad, elevator_max_rad : float
        Elevator range [rad].
    """

    inertia_kgm2: float
    elevator_power_nm_per_rad: float
    damping_nms_per_rad: float
    elevator_trim_rad: float
    elevator_min_rad: float
    elevator_max_rad: float

    def elevator(self, rate: Array, accel: Array) -> Array:
        """Elevator demand [rad] for pitch rates [rad/s] and accelerations [rad/s²], shape (N,)."""
        moment = self.inertia_kgm2 * accel + self.damping_nms_per_rad * rate
        return self.elevator_trim_rad + moment / self.elevator_power_nm_per_rad

    def ratio(self, rate: Array, accel: Array) -> Array:
        """Elevator use as a fraction of the room on its side of trim (≤ 1 inside) [-]."""
        de = self.elevator(rate, accel) - self.elevator_trim_rad
        up = self.elevator_max_rad - self.elevator_trim_rad
        down = self.elevator_trim_rad - self.elevator_min_rad
        if up <= 0.0 or down <= 0.0:
            raise InfeasibleReferenceError(
                f"elevator trim {math.degrees(self.elevator_trim_rad):.2f}° is outside the range "
                f"{math.degrees(self.elevator_min_rad):.1f}°…{math.degrees(self.elevator_max_rad):.1f}°"
            )
        return np.where(de >= 0.0, de / up, -de / down)

    def step_settling(self, size_rad: float) -> float:
        """Smallest t_s for a pitch step [rad] that keeps the elevator in range (bisection) [s]."""
        if size_rad == 0.0:
            return 0.0

        def fits(ts: float) -> bool:
            comp = Component(Shape.STEP, 0.0, size_rad, ts)
            w = comp.omega_rps
            c, i = self.damping_nms_per_rad, self.inertia_kgm2
            times = [0.0]
            if c - i * w != 0.0:
                t_star = (c - 2.0 * i * w) / (w * (c - i * w))
                if t_star > 0.0:
                    times.append(t_star)
            d = comp.derivatives(np.array(times) + 1e-12)
            return bool(np.max(self.ratio(d[1], d[2])) <= 1.0 - _TOLERANCE)

        hi = 1.0
        while not fits(hi):
            hi *= 2.0
            if hi > 1e6:
                raise InfeasibleReferenceError(
                    f"no settling time keeps a {size_rad} rad pitch step's elevator in range"
                )
        lo = 0.0
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            if mid > 0.0 and fits(mid):
                hi = mid
            else:
                lo = mid
        return hi


@dataclass(frozen=True)
class HeadingLimits:
    """Limits a heading reference (and the coordinated-turn roll it implies) must keep.

    Attributes
    ----------
    airspeed_mps : float
        V_a of the turn [m/s].
    heading_rate_max_rps : float or None
        ψ̇ bound [rad/s] (eq. 37).
    roll_max_rad : float or None
        φ bound [rad] (eqs. 75–78).
    roll_rate_max_rps : float or None
        φ̇ bound [rad/s] (eq. 76 corrected).
    g_mps2 : float
        Gravity [m/s²].
    """

    airspeed_mps: float
    heading_rate_max_rps: float | None = None
    roll_max_rad: float | None = None
    roll_rate_max_rps: float | None = None
    g_mps2: float = G_MPS2

    def rate_bound(self) -> float:
        """The tighter of the heading-rate bound and g·tan φ_max/V_a [rad/s] (inf if none)."""
        bounds = [math.inf]
        if self.heading_rate_max_rps is not None:
            bounds.append(self.heading_rate_max_rps)
        if self.roll_max_rad is not None:
            bounds.append(self.g_mps2 * math.tan(self.roll_max_rad) / self.airspeed_mps)
        return min(bounds)

    def step_settling(self, size_rad: float) -> float:
        """Closed-form smallest t_s of one heading step Δψ [rad] (eqs. 37, 78, roll rate) [s]."""
        ts = 0.0
        rate = self.rate_bound()
        if math.isfinite(rate):
            ts = max(ts, step_settling_for_rate(size_rad, rate))
        if self.roll_rate_max_rps is not None:
            v, g = self.airspeed_mps, self.g_mps2
            ts = max(
                ts, SETTLING_FACTOR * math.sqrt(v * abs(size_rad) / (g * self.roll_rate_max_rps))
            )
        return ts

    def ratios(self, s: ReferenceSample) -> Array:
        """Worst use of any limit at each sample (≤ 1 inside) [-], shape (N,)."""
        out = np.zeros_like(s.t_s)
        v, g = self.airspeed_mps, self.g_mps2
        rate = self.rate_bound()
        if math.isfinite(rate):
            out = np.maximum(out, np.abs(s.rate) / rate)
        if self.roll_rate_max_rps is not None:
            roll_rate = v * g * s.accel / (g * g + (v * s.rate) ** 2)  # eq. (76), corrected
            out = np.maximum(out, np.abs(roll_rate) / self.roll_rate_max_rps)
        return out

    def max_ratio(self, ref: ScalarReference, t_s: Array) -> float:
        """The largest :meth:`ratios` of ``ref`` at the times ``t_s`` [s], shape (N,), N ≥ 1
        (compiled where it is built: the evaluation and the ratios in one pass, with no
        arrays in between; ``float(np.max(self.ratios(ref.eval(t_s))))`` otherwise, the
        reference ``tests/smooth/test_reference_step.py`` holds it to bit for bit)."""
        t = np.ascontiguousarray(t_s, dtype=float)
        if COMPILED is None or t.ndim != 1:
            return float(np.max(self.ratios(ref.eval(t))))
        worst: float = COMPILED.heading_max_ratio(
            ref.flat, ref.initial, t, self.airspeed_mps, self.g_mps2, self.rate_bound(),
            self.roll_rate_max_rps,
        )  # fmt: skip
        return worst

    def keeps(self, ref: ScalarReference, t_s: Array, use: float) -> bool:
        """Whether ``ref`` uses at most ``use`` of its limits at every time ``t_s`` [s], shape
        (N,), N ≥ 1 (a NaN use: no): ``max_ratio(ref, t_s) <= use``, compiled where it is
        built with the samples taken in order and the first one over ``use`` ending the
        pass (a stretch that breaks a limit is refused without evaluating the rest); past a
        sample at which every component is a step beyond the peaks of its rate and
        acceleration (ω τ ≥ 2.5), the sums of their magnitudes there bound every later
        sample, and a bound within half of ``use`` ends the pass kept (times in order)."""
        t = np.ascontiguousarray(t_s, dtype=float)
        if COMPILED is None or t.ndim != 1:
            return self.max_ratio(ref, t) <= use
        kept: bool = COMPILED.heading_keeps(
            ref.flat, ref.initial, t, self.airspeed_mps, self.g_mps2, self.rate_bound(),
            self.roll_rate_max_rps, use,
        )  # fmt: skip
        return kept


@dataclass(frozen=True)
class PitchLimits:
    """Limits a pitch reference must keep.

    Attributes
    ----------
    pitch_rate_max_rps : float or None
        θ̇ bound [rad/s] (eq. 46).
    pitch_min_rad, pitch_max_rad : float
        θ range [rad]; the schedule's values must lie inside (no settling time changes them).
    authority : PitchAuthority or None
        Elevator model for eqs. (47)–(51).
    """

    pitch_rate_max_rps: float | None = None
    pitch_min_rad: float = -math.pi / 2
    pitch_max_rad: float = math.pi / 2
    authority: PitchAuthority | None = None

    def step_settling(self, size_rad: float) -> float:
        """Closed-form smallest t_s of one pitch step [s]."""
        ts = 0.0
        if self.pitch_rate_max_rps is not None:
            ts = step_settling_for_rate(size_rad, self.pitch_rate_max_rps)
        if self.authority is not None:
            ts = max(ts, self.authority.step_settling(size_rad))
        return ts

    def slope_settling(self, slope_change: float) -> float:
        """A closed-form start for the t_s of a slope change [s] (refined by the grid check)."""
        if self.authority is None or slope_change == 0.0:
            return 0.0
        a = self.authority
        room = min(
            a.elevator_max_rad - a.elevator_trim_rad, a.elevator_trim_rad - a.elevator_min_rad
        )
        accel_max = room * abs(a.elevator_power_nm_per_rad) / a.inertia_kgm2
        return slope_settling_for_accel(slope_change, accel_max)

    def ratios(self, s: ReferenceSample, rate: Array, accel: Array) -> Array:
        """Worst use of the rate and elevator limits at each sample (≤ 1 inside) [-]."""
        out = np.zeros_like(s.t_s)
        if self.pitch_rate_max_rps is not None:
            out = np.maximum(out, np.abs(rate) / self.pitch_rate_max_rps)
        if self.authority is not None:
            out = np.maximum(out, self.authority.ratio(rate, accel))
        return out


def fit_settling(
    ref: ScalarReference,
    ratios: Callable[[ReferenceSample], Array],
    what: str,
    uniform: bool = False,
) -> ScalarReference:
    """Slow the reference's components down until no sample uses more than 1 − 10⁻³ of a limit.

    Parameters
    ----------
    ref : ScalarReference
        The reference with each component at its closed-form lower bound.
    ratios : callable
        Limit use per sample (≤ 1 inside), from a :class:`ReferenceSample`.
    what : str
        Name used in the error.
    uniform : bool
        Keep one settling time for all components (a piecewise-linear schedule through the one
        filter of eq. 29: slope changes with different ω would leave the response off its
        schedule by 2Σ s_k/ω_k and could overshoot it).

    Raises
    ------
    InfeasibleReferenceError
        When slowing down does not help (a ramp steeper than a rate limit, say).
    """
    if not ref.components:
        return ref
    settling = np.array([max(c.settling_s, 1e-3) for c in ref.components])
    if uniform:
        settling[:] = settling.max()
    for _ in range(_MAX_STRETCHES):
        ref = ref.with_settling([float(x) for x in settling])
        t = _grid(ref)
        use = ratios(ref.eval(t))
        worst = int(np.argmax(use))
        if use[worst] <= 1.0 - _TOLERANCE:
            return ref
        t_bad = t[worst]
        starts = np.array([c.t0_s for c in ref.components])
        active = (starts <= t_bad) & (t_bad <= starts + 3.0 * settling)
        if uniform or not active.any():
            active[:] = True
        settling = np.where(active, settling * 1.01, settling)
    raise InfeasibleReferenceError(
        f"{what}: no settling time keeps the reference inside its limits "
        f"(worst use {use[worst]:.3f} of a limit at t = {t_bad:.2f} s)"
    )


def _grid(ref: ScalarReference) -> Array:
    """Times dense enough to resolve every component's peaks: steps of 1/(50 ω_max)."""
    comps = ref.components
    w_max = max(c.omega_rps for c in comps)
    t0 = comps[0].t0_s
    t1 = max(c.t0_s + 4.0 * c.settling_s for c in comps)
    n = min(400_000, int((t1 - t0) * w_max * 50.0) + 2)
    base = np.linspace(t0, t1, n)
    starts = np.array([c.t0_s for c in comps]) + 1e-9
    peaks = np.array([c.t0_s + k / c.omega_rps for c in comps for k in (1.0, 2.0)])
    return np.unique(np.concatenate([base, starts, peaks]))
