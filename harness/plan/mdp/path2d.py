"""From the 2-D MDP's path of cell centres to the corners the plan follower flies."""

import numpy as np

__all__ = ["corners"]


def corners(points_m: np.ndarray, tolerance_m: float) -> np.ndarray:
    """The corners of a path of cell centres: its first point, the points where the move
    changes, its last point, thinned by Ramer–Douglas–Peucker within ``tolerance_m``.

    Parameters
    ----------
    points_m : numpy.ndarray
        The path, shape (K, 2) [m].
    tolerance_m : float
        Largest distance of a dropped point from the simplified path [m].

    Returns
    -------
    numpy.ndarray
        The kept points in order, shape (W, 2) [m], first and last included.
    """
    p = np.asarray(points_m, dtype=float).reshape(-1, 2)
    if len(p) <= 2:
        return p.copy()
    keep = np.zeros(len(p), dtype=bool)
    keep[0] = keep[-1] = True
    stack = [(0, len(p) - 1)]
    while stack:
        i, j = stack.pop()
        if j <= i + 1:
            continue
        a, b = p[i], p[j]
        ab = b - a
        length = float(np.hypot(*ab))
        inner = p[i + 1 : j]
        if length < 1e-9:
            d = np.hypot(*(inner - a).T)
        else:
            d = np.abs(ab[0] * (inner[:, 1] - a[1]) - ab[1] * (inner[:, 0] - a[0])) / length
        k = int(np.argmax(d))
        if d[k] > tolerance_m:
            m = i + 1 + k
            keep[m] = True
            stack.extend([(i, m), (m, j)])
    return p[keep]
