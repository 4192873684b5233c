"""References changed while they are flown: new components added, from now on, to the part of
a reference already under way (eq. 29 is linear), stretched until the sum keeps its limits."""

from collections.abc import Callable, Sequence

import numpy as np

from harness.smooth.basis import Array, Component, Shape
from harness.smooth.reference import ReferenceSample, ScalarReference
from harness.smooth.schedule import piecewise_linear

_STRETCH = 1.02  # settling-time growth per try while a superposed reference breaks a limit
_TRIES = 400


def truncated(ref: ScalarReference, t_s: float) -> ScalarReference:
    """The reference without its components that start after ``t_s`` (the part already
    under way)."""
    return ScalarReference(ref.initial, tuple(c for c in ref.components if c.t0_s <= t_s), ref.name)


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
