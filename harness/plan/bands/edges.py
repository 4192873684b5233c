"""Bands of a one-dimensional predicate: a uniform scan, then the narrowing of every edge found.

A band is a maximal interval on which a vectorised predicate holds (a direction in conflict, a
vertical speed that recovers). :func:`predicate_bands` samples the predicate on a grid of
``step`` and narrows each change between neighbouring samples, all edges at once (a 16-way
bisection), until its bracket is narrower than ``tolerance``: an edge found is exact to
``tolerance``. A band, or a gap between two bands, narrower than the step may fall between two
samples and be missed; the callers' steps (0.25° of direction, 10 ft/min of vertical speed by
default) bound what can be.

Intervals are ``(lo, hi)`` tuples of floats, in increasing order and disjoint.
"""

import math
from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

Interval = tuple[float, float]
_SPLIT = 16  # sub-brackets per bisection round
Predicate = Callable[[NDArray[np.float64]], NDArray[np.bool_]]


def predicate_bands(
    predicate: Predicate,
    lo: float,
    hi: float,
    step: float,
    tolerance: float,
    circular: bool = False,
) -> list[Interval]:
    """The intervals of [lo, hi] on which ``predicate`` holds.

    Parameters
    ----------
    predicate : callable
        Values, shape (K,), to booleans, shape (K,).
    lo, hi : float
        The domain, lo < hi (in the predicate's unit).
    step : float
        Largest spacing of the scan (> 0).
    tolerance : float
        Width below which an edge's bracket is no longer halved (> 0).
    circular : bool
        The domain wraps (hi is lo): a band across the seam is returned in two parts,
        ``(lo, edge)`` and ``(edge, hi)``.

    Returns
    -------
    list of tuple of float
        The bands, sorted and disjoint; ``[(lo, hi)]`` when the predicate holds everywhere.
    """
    if not (hi > lo and step > 0.0 and tolerance > 0.0):
        raise ValueError(
            f"need lo < hi, step > 0 and tolerance > 0; got lo={lo!r}, hi={hi!r}, "
            f"step={step!r}, tolerance={tolerance!r}"
        )
    n = max(2, math.ceil((hi - lo) / step))
    grid = lo + (hi - lo) * np.arange(n + 1) / n
    if circular:
        grid = grid[:-1]
    held = np.asarray(predicate(grid), dtype=bool)
    if circular:
        left, right = grid, np.append(grid[1:], hi)
        held_right = np.roll(held, -1)
    else:
        left, right = grid[:-1], grid[1:]
        held_right = held[1:]
        held = held[:-1]
    change = held != held_right
    edges = _bisect(predicate, left[change], right[change], held[change], tolerance)
    rising = ~held[change]  # a band starts at this edge
    if circular:
        return _circular_bands(edges, rising, bool(held[0]), lo, hi)
    return _linear_bands(edges, rising, bool(held[0]), lo, hi)


def _bisect(
    predicate: Predicate,
    a: NDArray[np.float64],
    b: NDArray[np.float64],
    held_a: NDArray[np.bool_],
    tolerance: float,
) -> NDArray[np.float64]:
    """Edges in brackets [a, b] whose ends differ, ``held_a`` the predicate at a.

    Each round samples ``_SPLIT − 1`` points inside every bracket (one call of the predicate
    for all of them) and keeps the first sub-bracket whose ends differ, dividing the widths
    by ``_SPLIT``: a call costs little more for more points, so few wide rounds beat many
    halvings.
    """
    if a.size == 0:
        return a
    a, b = a.copy(), b.copy()
    width = float(np.max(b - a))
    rounds = max(0, math.ceil(math.log(width / tolerance, _SPLIT)))
    frac = np.arange(1, _SPLIT) / _SPLIT
    for _ in range(rounds):
        x = a[:, None] + (b - a)[:, None] * frac[None, :]
        same = np.asarray(predicate(x.ravel()), dtype=bool).reshape(x.shape) == held_a[:, None]
        # The first sample that differs from a ends the new bracket (b itself if none does).
        first = np.argmin(same, axis=1)
        differs = ~same[np.arange(a.size), first]
        new_b = np.where(differs, x[np.arange(a.size), first], b)
        last_same = np.where(differs, first - 1, _SPLIT - 2)
        new_a = np.where(last_same >= 0, x[np.arange(a.size), np.maximum(last_same, 0)], a)
        a, b = new_a, new_b
    return 0.5 * (a + b)


def _linear_bands(
    edges: NDArray[np.float64], rising: NDArray[np.bool_], first: bool, lo: float, hi: float
) -> list[Interval]:
    out: list[Interval] = []
    start = lo if first else None
    for edge, up in zip(edges.tolist(), rising.tolist(), strict=True):
        if up:
            start = edge
        elif start is not None:
            out.append((start, edge))
            start = None
    if start is not None:
        out.append((start, hi))
    return [(a, b) for a, b in out if b > a]


def _circular_bands(
    edges: NDArray[np.float64], rising: NDArray[np.bool_], first: bool, lo: float, hi: float
) -> list[Interval]:
    if edges.size == 0:
        return [(lo, hi)] if first else []
    out: list[Interval] = []
    # The band (if any) that holds at lo runs from the last rising edge, across the seam,
    # to the first falling one.
    if first:
        out.append((lo, float(edges[0])))
    start = None
    for edge, up in zip(edges.tolist(), rising.tolist(), strict=True):
        if up:
            start = edge
        elif start is not None:
            out.append((start, edge))
            start = None
    if start is not None:
        out.append((start, hi))
    return sorted((a, b) for a, b in out if b > a)


def merge(intervals: list[Interval]) -> list[Interval]:
    """The union of intervals, as sorted disjoint intervals (touching ones joined)."""
    out: list[Interval] = []
    for a, b in sorted(intervals):
        if out and a <= out[-1][1]:
            out[-1] = (out[-1][0], max(out[-1][1], b))
        else:
            out.append((a, b))
    return out


def contains(intervals: list[Interval] | tuple[Interval, ...], x: float) -> bool:
    """Whether x lies in one of the intervals (closed)."""
    return any(a <= x <= b for a, b in intervals)


__all__ = ["Interval", "Predicate", "contains", "merge", "predicate_bands"]
