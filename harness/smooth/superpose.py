"""References changed while they are flown: new components added, from now on, to the part of
a reference already under way (eq. 29 is linear), stretched until the sum keeps its limits."""

from collections.abc import Callable, Sequence

import numpy as np

from harness.smooth.basis import Array, Component, Shape
from harness.smooth.reference import ReferenceSample, ScalarReference
from harness.smooth.schedule import piecewise_linear

_STRETCH = 1.02  # settling-time growth per try while a superposed reference breaks a limit
_TRIES = 400
_MAX_SAMPLES = 20_000  # a candidate's check grid, at most (hours-long stretches included)
_USE = 1.0 - 1e-3  # the most of each limit a superposed reference may use


def truncated(ref: ScalarReference, t_s: float) -> ScalarReference:
    """The reference without its components that start after ``t_s`` (the part already
    under way)."""
    return ScalarReference(ref.initial, tuple(c for c in ref.components if c.t0_s <= t_s), ref.name)


def superpose(
    base: ScalarReference,
    new: list[Component],
    ratios: Callable[[ReferenceSample], Array],
    t_s: float,
    within: Callable[[ScalarReference, Array, float], bool] | None = None,
) -> ScalarReference:
    """``base`` plus the ``new`` components, their (common) settling time stretched until the
    sum keeps its limits from ``t_s`` on (use ≤ 1 − 10⁻³ of each).

    The stretch is the least 1.02ᵏ (k < 400) that keeps the limits, found by doubling k and
    then bisecting (about 2 log₂ 400 ≈ 18 evaluations where a scan could take 400: a 1 ms
    step superposed on a turn under way needs k ≈ 350); past k = 399 the last candidate is
    returned as it is. Each candidate is checked on a grid fine where the new components act
    (1/50 of their settling time, at most 20 000 samples) and 0.1 s apart for the second
    after. ``within``, when given, says in one call whether a reference's ``ratios`` at a
    grid's times are all at most a use (:meth:`HeadingLimits.keeps`, compiled: it stops at
    the first sample over it)."""
    if not new:
        return base

    def candidate(k: int) -> ScalarReference:
        scale = _STRETCH**k
        comps = tuple(Component(c.shape, c.t0_s, c.size, c.settling_s * scale) for c in new)
        return ScalarReference(base.initial, (*base.components, *comps), base.name)

    def keeps(ref: ScalarReference) -> bool:
        comps = ref.components[len(base.components) :]
        settled = max(c.t0_s + 3.0 * c.settling_s for c in comps)
        fine = min(0.1, 0.02 * min(c.settling_s for c in comps))
        fine = max(fine, (settled - t_s) / _MAX_SAMPLES)
        t = np.concatenate(
            [np.arange(t_s, settled, fine), np.arange(max(t_s, settled), settled + 1.0, 0.1)]
        )
        if within is not None:
            return within(ref, t, _USE)
        return float(np.max(ratios(ref.eval(t)))) <= _USE

    first = candidate(0)
    if keeps(first):
        return first
    failed, k = 0, 1
    while True:  # doubling: the first k that keeps the limits, or the last one tried
        if k >= _TRIES - 1:
            k = _TRIES - 1
            last = candidate(k)
            if not keeps(last):
                return last
            break
        if keeps(candidate(k)):
            break
        failed, k = k, 2 * k
    kept = k
    while kept - failed > 1:  # bisection between the last that broke and the first that kept
        mid = (failed + kept) // 2
        if keeps(candidate(mid)):
            kept = mid
        else:
            failed = mid
    return candidate(kept)


def profile_components(
    base: ScalarReference, knots: Sequence[tuple[float, float]], t_s: float, settling_s: float
) -> list[Component]:
    """Components that turn ``base``'s schedule (as under way at ``t_s``) into the
    piecewise-linear ``knots`` from ``t_s`` on, ending level (zero slope): the schedule of
    the knots from the base's value now (:func:`piecewise_linear`), less the base's slope."""
    points = [(t_s, base.schedule(t_s))] + [(max(t, t_s), v) for t, v in knots]
    comps = list(piecewise_linear(points, settling_s).components)
    if base.final_slope != 0.0:
        comps.insert(0, Component(Shape.SLOPE, t_s, -base.final_slope, settling_s))
    return comps
