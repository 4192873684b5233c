"""From the 3-D MDP's path of cells to the corners the plan follower flies.

- :func:`widened`: the lateral offsets dilated to a flyable angle off the course, the widest
  held beyond where the MDP needs it by the follower's turn lead.
- :func:`corners_3d`: the corners, found separately in the horizontal plane and in the
  vertical one. The follower turns at every horizontal corner (a fly-by, its turn begun a
  lead distance before it) and flies the heights as an altitude profile; a corner kept only
  because the height changes there lies on the straight horizontal leg through it, so it
  asks for no turn. (Found in 3-D at once, a one-cell step in height kept corners whose
  horizontal legs zig-zagged by a few tens of metres over 100 m: turns of ±15° each, whose
  fly-by leads skipped the apex of a lateral detour and cut it by 400 m.)
"""

import numpy as np

__all__ = ["corners_3d", "widened"]


def widened(
    along_m: np.ndarray, cross_m: np.ndarray, slope: float, hold_m: float = 0.0
) -> np.ndarray:
    """The lateral offsets of a path, widened so that they change by at most ``slope``
    metres per metre along, each side's widest offset held ``hold_m`` farther along before
    and after: each side's offset is the largest of the path's offsets on that side less
    ``slope`` times the distance along to them beyond ``hold_m`` (a dilation). Every point
    keeps at least the offset the MDP chose, so the detour still clears the safety zones,
    but it begins earlier and ends later, within the heading change the aircraft can fly in
    time, and the turns onto and off its widest part (fly-by turns, begun about a kilometre
    before a 15° corner at the RCAM's 80 m/s and 3°/s roll rate) happen ``hold_m`` away
    from where the MDP needed that offset, not across it.

    Parameters
    ----------
    along_m, cross_m : numpy.ndarray
        Along and across coordinates of the path's points, shape (K,) [m].
    slope : float
        Largest change of offset per metre along [-].
    hold_m : float
        How far along each offset is held before it may shrink [m].

    Returns
    -------
    numpy.ndarray
        The widened offsets, shape (K,) [m]; the first and last points keep theirs.
    """
    y = np.asarray(along_m, dtype=float)
    x = np.asarray(cross_m, dtype=float)
    if len(x) <= 2:
        return x.copy()
    gap = np.maximum(np.abs(y[:, None] - y[None, :]) - hold_m, 0.0) * slope
    right = np.max(np.maximum(x, 0.0)[None, :] - gap, axis=1)
    left = np.max(np.maximum(-x, 0.0)[None, :] - gap, axis=1)
    out = np.maximum(right, 0.0) - np.maximum(left, 0.0)
    out[0], out[-1] = x[0], x[-1]
    return out


def _rdp(u: np.ndarray, tolerance: float) -> np.ndarray:
    """Ramer–Douglas–Peucker on points (K, d): which to keep, shape (K,), bool; first and last
    kept, every dropped point within ``tolerance`` of the simplified polyline."""
    keep = np.zeros(len(u), dtype=bool)
    keep[0] = keep[-1] = True
    stack = [(0, len(u) - 1)]
    while stack:
        i, j = stack.pop()
        if j <= i + 1:
            continue
        a, b = u[i], u[j]
        ab = b - a
        inner = u[i + 1 : j] - a
        length = float(np.linalg.norm(ab))
        if length < 1e-9:
            d = np.linalg.norm(inner, axis=1)
        else:
            e = ab / length
            d = np.linalg.norm(inner - np.outer(inner @ e, e), axis=1)
        k = int(np.argmax(d))
        if d[k] > tolerance:
            m = i + 1 + k
            keep[m] = True
            stack.extend([(i, m), (m, j)])
    return keep


def corners_3d(points_m: np.ndarray, cell_m: np.ndarray) -> np.ndarray:
    """The corners of a path of points (K, 3) in grid axes (across, along, up) [m], along
    strictly increasing (the fan's moves all go forward).

    Horizontal corners: Ramer–Douglas–Peucker on (across, along) in cells, tolerance half a
    cell; vertical corners: the same on (along, up). The corners are the union of both; at
    one that is only vertical the across coordinate is that of the horizontal polyline, at
    one that is only horizontal the height that of the vertical polyline, so the follower's
    horizontal legs and heights are those of the two simplified polylines.

    Parameters
    ----------
    points_m : numpy.ndarray
        The path, shape (K, 3) [m].
    cell_m : numpy.ndarray
        Cell size per axis, shape (3,) [m].

    Returns
    -------
    numpy.ndarray
        Corners, shape (W, 3) [m], the first and last points kept.
    """
    p = np.asarray(points_m, dtype=float)
    if len(p) <= 2:
        return p.copy()
    u = p / np.asarray(cell_m, dtype=float)
    horizontal = _rdp(u[:, :2], 0.5)
    vertical = _rdp(u[:, 1:], 0.5)
    out = p[horizontal | vertical].copy()
    out[:, 0] = np.interp(out[:, 1], p[horizontal, 1], p[horizontal, 0])
    out[:, 2] = np.interp(out[:, 1], p[vertical, 1], p[vertical, 2])
    return out
