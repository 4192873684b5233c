"""From bands to a resolution: the conflict-free direction or vertical speed nearest a wanted
one, a buffer beyond the band edge, and the side to turn to.

DAIDALUS (Muñoz et al., DASC 2015, §IV.C) resolves to the nearest edge of the band containing
the present value, on either side, with the preferred side the nearer one (and hysteresis on
it). Here the wanted direction is the *route's*, the escape lies ``buffer`` beyond the edge
(or in the middle of the free gap beyond it when the gap is narrower than twice the buffer),
and the side rule is :func:`choose_side`. Directions are ground tracks, clockwise from north.
"""

import math

from harness.geometry import TWO_PI, wrap_2pi, wrap_pi
from harness.plan.bands.edges import Interval

RIGHT = 1
LEFT = -1
SIDE_TIE_DEG = 1.0  # candidates this close in deviation count as equal: the right one wins


def _circular(bands: list[Interval]) -> list[Interval]:
    """Direction bands with a band across north joined: the last then starts below 0."""
    out = sorted(bands)
    if len(out) >= 2 and out[0][0] <= 0.0 and out[-1][1] >= TWO_PI:
        out = [(out[-1][0] - TWO_PI, out[0][1]), *out[1:-1]]
    return out


def escape_directions(
    bands: list[Interval], wanted_rad: float, buffer_rad: float
) -> tuple[float, float] | None:
    """The conflict-free directions nearest ``wanted_rad`` clockwise and anticlockwise [rad].

    Parameters
    ----------
    bands : list of tuple of float
        Direction bands in [0, 2π] [rad] (as :class:`~harness.plan.bands.guidance.Bands`).
    wanted_rad : float
        The direction wanted [rad].
    buffer_rad : float
        How far beyond a band edge the escape lies [rad] (at most half the free gap).

    Returns
    -------
    tuple of float or None
        (right, left) in [0, 2π) [rad], both ``wanted_rad`` when it is free; None when every
        direction is in conflict.
    """
    joined = _circular(bands)
    if joined and joined[0][1] - joined[0][0] >= TWO_PI:
        return None
    wanted = wrap_2pi(wanted_rad)
    n = len(joined)
    for i, (lo, hi) in enumerate(joined):
        for w in (wanted, wanted - TWO_PI, wanted + TWO_PI):
            if lo <= w <= hi:
                next_lo = joined[(i + 1) % n][0] + (TWO_PI if i + 1 >= n else 0.0)
                prev_hi = joined[i - 1][1] - (TWO_PI if i == 0 else 0.0)
                right = hi + min(buffer_rad, 0.5 * (next_lo - hi))
                left = lo - min(buffer_rad, 0.5 * (lo - prev_hi))
                return wrap_2pi(right), wrap_2pi(left)
    return wanted, wanted


def choose_side(
    right_rad: float,
    left_rad: float,
    wanted_rad: float,
    course_rad: float,
    margin_rad: float,
) -> int:
    """The side of the escape to fly: the one the shorter turn from the present course
    reaches, unless the other lies nearer the wanted direction by more than ``margin_rad``;
    between equal ones (within ``SIDE_TIE_DEG``) the right, as the rules of the air turn a
    head-on encounter.

    Parameters
    ----------
    right_rad, left_rad : float
        The escapes (:func:`escape_directions`) [rad].
    wanted_rad : float
        The route's direction [rad].
    course_rad : float
        The present course [rad].
    margin_rad : float
        How much nearer the route the other side must be to be taken [rad].

    Returns
    -------
    int
        :data:`RIGHT` or :data:`LEFT`.
    """
    dev_r = wrap_2pi(right_rad - wanted_rad)
    dev_l = wrap_2pi(wanted_rad - left_rad)
    turn_r = abs(wrap_pi(right_rad - course_rad))
    turn_l = abs(wrap_pi(left_rad - course_rad))
    tie = math.radians(SIDE_TIE_DEG)
    if abs(turn_r - turn_l) <= tie:
        return LEFT if dev_l < dev_r - tie else RIGHT
    shorter, other = (RIGHT, LEFT) if turn_r < turn_l else (LEFT, RIGHT)
    dev_short, dev_other = (dev_r, dev_l) if shorter == RIGHT else (dev_l, dev_r)
    return other if dev_other < dev_short - margin_rad else shorter


def escape_vertical_speeds(
    bands: list[Interval], wanted_mps: float, buffer_mps: float, limit_mps: float
) -> tuple[float | None, float | None]:
    """The conflict-free vertical speeds nearest ``wanted_mps`` above and below [m/s].

    Parameters
    ----------
    bands : list of tuple of float
        Vertical-speed bands within ±``limit_mps`` [m/s].
    wanted_mps : float
        The vertical speed wanted [m/s].
    buffer_mps : float
        How far beyond a band edge the escape lies [m/s] (at most half the free gap).
    limit_mps : float
        The range's bound [m/s].

    Returns
    -------
    tuple of float or None
        (up, down) [m/s], both ``wanted_mps`` when it is free; None for a side with no free
        speed within the range.
    """
    wanted = min(max(wanted_mps, -limit_mps), limit_mps)
    ordered = sorted(bands)
    for i, (lo, hi) in enumerate(ordered):
        if lo <= wanted <= hi:
            next_lo = ordered[i + 1][0] if i + 1 < len(ordered) else limit_mps
            prev_hi = ordered[i - 1][1] if i > 0 else -limit_mps
            up = hi + min(buffer_mps, 0.5 * (next_lo - hi)) if hi < limit_mps else None
            down = lo - min(buffer_mps, 0.5 * (lo - prev_hi)) if lo > -limit_mps else None
            return up, down
    return wanted, wanted


def nearest_inside(
    intervals: list[Interval], value: float, buffer: float, circular: bool
) -> float | None:
    """The point of the intervals nearest ``value``, at least ``buffer`` inside an edge (the
    middle of an interval narrower than twice that); None without intervals.

    Parameters
    ----------
    intervals : list of tuple of float
        Sorted disjoint intervals (directions in [0, 2π] [rad] when ``circular``).
    value : float
        The value wanted (a direction [rad] or a vertical speed [m/s]).
    buffer : float
        The margin inside an edge, in the value's unit.
    circular : bool
        The values are directions (distances wrap).
    """
    joined = _circular(intervals) if circular else sorted(intervals)
    if circular and joined and joined[0][1] - joined[0][0] >= TWO_PI:
        return wrap_2pi(value)
    best: tuple[float, float] | None = None
    for lo, hi in joined:
        margin = min(buffer, 0.5 * (hi - lo))
        a, b = lo + margin, hi - margin
        if circular:
            offset = wrap_pi(value - 0.5 * (a + b))
            x = min(max(0.5 * (a + b) + offset, a), b)
            dist = abs(wrap_pi(value - x))
            x = wrap_2pi(x)
        else:
            x = min(max(value, a), b)
            dist = abs(value - x)
        if best is None or dist < best[0]:
            best = (dist, x)
    return None if best is None else best[1]


__all__ = [
    "LEFT",
    "RIGHT",
    "choose_side",
    "escape_directions",
    "escape_vertical_speeds",
    "nearest_inside",
]
