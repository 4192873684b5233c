"""Margins of the longitudinal loops: a thrust reserve traded through the elevator, and a
protection of the pitch rate.

**Thrust reserve.** Eq. (57) holds the airspeed with thrust and eq. (61) the altitude with the
elevator. Where the thrust the two ask for leaves the throttle's range, the energy they want
gone (or added) has nowhere to go: in chapter 5's −4.5° and −5.4° descents the RCAM needs 1.6°
of throttle against its 0.5° idle, and in turbulence the aircraft, thrown high and fast by the
gusts, asks for less than idle. This is the case total-energy control (Lambregts 1983) answers
with the elevator: what the engines cannot shed is taken out of the speed by flying a shallower
path, and the aircraft stays high for as long as its own drag needs to dissipate the excess.
Here, while the throttle the loops ask for is within ``idle_reserve_fraction`` of the range
above idle (or ``full_reserve_fraction`` below full throttle), the specific force s [m/s²]
between the reserve's edge and the demand is the energy rate the engines will not deliver,
and the outer loop raises (s > 0) or lowers the path by k s / g [rad] (``reserve_pitch_gain``
k): flying Δγ = s/g shallower or steeper changes the specific force gravity puts along the
path by exactly s. It acts on the demand before the stop, so the throttle stays inside its
range; nothing is clipped to hide a saturation. The reserve below full throttle is off by
default: chapter 4's RCAM at 150 m/s and 3000 m flies its turns within 10 % of the stop in
calm air, and trading there would take height in every turn. The speed integral holds still
inside the reserve (anti-windup at its edge instead of at the stop).

**The altitude term at the reserve.** Eq. (62)'s K4(z − z_d) asks for less thrust when the
aircraft is high. At the reserve's edge that wish cannot be met, and traded through the
elevator it would raise the path further when high: a loop whose gain, k K4 / g, exceeds the
outer loop's own K1 (0.007 against 0.004 rad/m) and which took the altitude error of chapter 5
in moderate turbulence past 50 m and back to the idle stop. So the altitude term lowers the
thrust only down to the reserve's edge, and only what the speed and load terms ask for below it
is traded.

**Pitch-rate protection.** Eq. (53) steers the pitch rate to θ̇_d − ζ(θ − θ_d) (the outer
loop's command counted as pitch error). Through a schedule's transitions the reference itself
pitches at 3–4°/s; a pitch error of a degree or two that the gusts or the reserve's trade left
adds to it past the RCAM's 5°/s. That rate is held within the limit less a margin
(``pitch_rate_margin_radps``, 0.75°/s): beyond it the inner loop tracks the bound instead.
"""

import math
from collections.abc import Callable


def reserve_surplus_mps2(
    throttle: float,
    accel_mps2: float,
    throttle_range: tuple[float, float],
    reserve_fraction: tuple[float, float],
    accel_at_mps2: Callable[[float], float],
) -> float:
    """The specific force the throttle's reserve will not deliver [m/s²].

    Parameters
    ----------
    throttle : float
        The throttle the loops ask for, unclipped (model unit).
    accel_mps2 : float
        The specific force along the path they ask for [m/s²].
    throttle_range : tuple[float, float]
        The throttle's stops (model unit).
    reserve_fraction : tuple[float, float]
        The reserve above idle and below full throttle, as fractions of the range; 0 turns
        the trade off at that end.
    accel_at_mps2 : Callable[[float], float]
        The specific force along the path a throttle setting gives, T(δth) cos α / m [m/s²].

    Returns
    -------
    float
        > 0 below the idle reserve's edge (the engines cannot shed it: climb more), < 0 above
        the full-throttle reserve's edge, 0 between [m/s²].
    """
    lo, hi = throttle_range
    idle_band, full_band = (f * (hi - lo) for f in reserve_fraction)
    if idle_band > 0.0 and throttle < lo + idle_band:
        return accel_at_mps2(lo + idle_band) - accel_mps2
    if full_band > 0.0 and throttle > hi - full_band:
        return accel_at_mps2(hi - full_band) - accel_mps2
    return 0.0


def protected_rate_radps(target_radps: float, rate_max_radps: float, margin_radps: float) -> float:
    """The pitch rate the inner loop steers to, held within the limit less the margin [rad/s].

    Parameters
    ----------
    target_radps : float
        θ̇_d − ζ(θ − θ_d + c), eq. (53)'s pitch-rate target with the outer loop's command c
        [rad/s].
    rate_max_radps : float
        The aircraft's pitch-rate limit [rad/s].
    margin_radps : float
        Kept free for what the air adds; negative turns the protection off [rad/s].
    """
    if margin_radps < 0.0 or math.isinf(rate_max_radps):
        return target_radps
    bound = max(rate_max_radps - margin_radps, 0.0)
    return max(-bound, min(bound, target_radps))
