"""Margins of the altitude loop: a thrust reserve traded through the elevator, and a pitch-rate
room for the outer loop's pitch command.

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

**Pitch-rate room.** The altitude loop's answers to a vertical gust change its pitch command at
up to 3°/s while the reference itself pitches at 3–4°/s through a schedule's transitions; the
two add past the RCAM's 5°/s. While the aircraft pitches faster than the limit less twice a
margin m (``outer_pitch_rate_margin_radps``, 1.25°/s: above 2.5°/s on the RCAM), the outer
loop's command moves at most at the limit less the reference's own rate and m, and never slower
than a fifth of the limit. Below that the command is free: a room kept at all times lagged
chapter 4's altitude hold in turbulence (peak altitude error 9.5 → 11.6 m).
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


class PitchCommandRoom:
    """Rate limit on the outer loop's pitch command (eq. 61) near the pitch-rate limit [rad].

    Parameters
    ----------
    pitch_rate_max_radps : float
        The aircraft's pitch-rate limit [rad/s]; ``math.inf`` turns the room off.
    margin_radps : float
        m: the room acts while |θ̇| exceeds the limit less 2m, and keeps m free for what the
        air adds [rad/s].
    """

    def __init__(self, pitch_rate_max_radps: float, margin_radps: float) -> None:
        self.rate_max = pitch_rate_max_radps
        self.margin = margin_radps
        self._last: float | None = None

    def limit(
        self,
        command_rad: float,
        reference_rate_radps: float,
        pitch_rate_radps: float,
        dt_s: float,
    ) -> float:
        """This tick's command [rad]: ``command_rad`` moved from the last one at most by the room.

        Parameters
        ----------
        command_rad : float
            The outer loop's pitch command [rad].
        reference_rate_radps : float
            θ̇_d, the reference's own pitch rate [rad/s].
        pitch_rate_radps : float
            θ̇, the aircraft's pitch rate [rad/s].
        dt_s : float
            Time since the last tick [s].
        """
        last = self._last
        if (
            last is None
            or math.isinf(self.rate_max)
            or abs(pitch_rate_radps) < self.rate_max - 2.0 * self.margin
        ):
            self._last = command_rad
            return command_rad
        room = max(0.2 * self.rate_max, self.rate_max - abs(reference_rate_radps) - self.margin)
        step = room * dt_s
        command_rad = last - step if command_rad < last - step else command_rad
        command_rad = last + step if command_rad > last + step else command_rad
        self._last = command_rad
        return command_rad
