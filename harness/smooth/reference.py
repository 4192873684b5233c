"""Time-parameterised references: sums of critically damped components, evaluable at any t."""

from array import array
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from numpy.typing import ArrayLike

from harness.compiled import extension
from harness.smooth.basis import Array, Component, Shape

REFERENCE_STEP = "harness.smooth._reference_step"
# The compiled evaluation at one time (harness.compiled), or None: the Python below.
COMPILED = extension(REFERENCE_STEP)


@dataclass(frozen=True)
class ReferenceSample:
    """A reference and its first three derivatives at some times.

    Attributes
    ----------
    t_s : numpy.ndarray
        Times [s], shape (N,).
    value, rate, accel, jerk : numpy.ndarray
        The reference [unit] and its derivatives [unit/s, unit/s², unit/s³], shape (N,).
    """

    t_s: Array
    value: Array
    rate: Array
    accel: Array
    jerk: Array


@dataclass(frozen=True)
class ScalarReference:
    """One flat output's reference: its initial value plus filtered steps and slope changes.

    It is the response of eq. (29) (critically damped, zero initial rate) to the schedule
    r(t) = ``initial`` + Σ steps + Σ slope changes, each component with its own settling time.

    Attributes
    ----------
    initial : float
        Value before the first component [unit].
    components : tuple[Component, ...]
        Steps and slope changes, ordered by start time.
    name : str
        What the reference is, with its unit (e.g. ``heading_rad``).
    """

    initial: float
    components: tuple[Component, ...] = ()
    name: str = ""

    def eval(self, t_s: ArrayLike) -> ReferenceSample:
        """The reference at times ``t_s`` [s] (scalar or shape (N,)) (compiled where it is
        built: :meth:`eval_reference`'s arithmetic, element by element)."""
        t = np.atleast_1d(np.asarray(t_s, dtype=float))
        if COMPILED is None or t.ndim != 1:
            return self.eval_reference(t)
        t = np.ascontiguousarray(t)
        total = np.empty((4, t.size))
        COMPILED.scalar_eval(self.flat, self.initial, t, total)
        return ReferenceSample(t, total[0], total[1], total[2], total[3])

    def eval_reference(self, t_s: ArrayLike) -> ReferenceSample:
        """:meth:`eval` in numpy: each component's :meth:`Component.derivatives`, summed."""
        t = np.atleast_1d(np.asarray(t_s, dtype=float))
        total = np.zeros((4, t.size))
        total[0] = self.initial
        for c in self.components:
            total += c.derivatives(t)
        return ReferenceSample(t, total[0], total[1], total[2], total[3])

    @cached_property
    def flat(self) -> array:
        """The components for the compiled evaluation: shape (0 a step, 1 a slope change),
        t₀ [s], size and ω_n [rad/s] of each, in order (built once per reference)."""
        return array(
            "d",
            [
                x
                for c in self.components
                for x in (0.0 if c.shape is Shape.STEP else 1.0, c.t0_s, c.size, c.omega_rps)
            ],
        )

    def at(self, t_s: float) -> tuple[float, float, float, float]:
        """Value, rate, acceleration and jerk at one time [unit, unit/s, unit/s², unit/s³]
        (compiled where it is built: :meth:`at_reference`'s arithmetic)."""
        if COMPILED is None:
            return self.at_reference(t_s)
        out: tuple[float, float, float, float] = COMPILED.scalar_at(self.flat, self.initial, t_s)
        return out

    def at_reference(self, t_s: float) -> tuple[float, float, float, float]:
        """:meth:`at` in Python: each started component's :meth:`Component.at`, summed."""
        v, r, a, j = self.initial, 0.0, 0.0, 0.0
        for c in self.components:
            if t_s <= c.t0_s:
                break
            dv, dr, da, dj = c.at(t_s)
            v += dv
            r += dr
            a += da
            j += dj
        return v, r, a, j

    @property
    def end_s(self) -> float:
        """When the last component has settled [s] (0 without components)."""
        return max((c.end_s for c in self.components), default=0.0)

    @property
    def final_slope(self) -> float:
        """The schedule's slope after the last slope change [unit/s]."""
        return sum(c.size for c in self.components if c.shape is Shape.SLOPE)

    @cached_property
    def target(self) -> float:
        """Where the schedule r(t) ends when its final slope is zero [unit]: the last target
        (computed once per reference: the energy pilot reads it every tick)."""
        value = self.initial
        slope = 0.0
        t_prev = self.components[0].t0_s if self.components else 0.0
        for c in self.components:
            value += slope * (c.t0_s - t_prev)
            t_prev = c.t0_s
            if c.shape is Shape.STEP:
                value += c.size
            else:
                slope += c.size
        return value

    def schedule(self, t_s: float) -> float:
        """The unfiltered schedule r(t) at one time [unit] (what the reference smooths)."""
        value = self.initial
        for c in self.components:
            if t_s <= c.t0_s:
                break
            value += c.size if c.shape is Shape.STEP else c.size * (t_s - c.t0_s)
        return value

    def with_settling(self, settling_s: Sequence[float]) -> "ScalarReference":
        """The same schedule with new settling times, one per component [s]."""
        comps = tuple(
            Component(c.shape, c.t0_s, c.size, float(ts))
            for c, ts in zip(self.components, settling_s, strict=True)
        )
        return ScalarReference(self.initial, comps, self.name)
