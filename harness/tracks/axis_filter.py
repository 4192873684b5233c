"""The tracker's constant-velocity filter axis by axis, in plain floats.

Per ENU axis, the filter's covariance is the 2 × 2 block [[a, b], [b, c]] of (p, v): F, Q, R
and H never couple two axes, so the 6 × 6 matrix of ``ReferenceTracker`` is zero outside the
three blocks, exactly, and the filter is three independent 2 × 2 filters
(``harness.tracks.tracker`` has the model; tests/tracks/test_tracker.py compares the two).
"""

import numpy as np

# Where the three blocks' (a, b, b, c) sit in the 6 × 6 covariance of (p east, north, up,
# v east, north, up), for the values (a0, a1, a2, b0, b1, b2, b0, b1, b2, c0, c1, c2).
AXIS_ROWS = np.array([0, 1, 2, 0, 1, 2, 3, 4, 5, 3, 4, 5])
AXIS_COLS = np.array([0, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5])

Block = tuple[float, float, float]


class AxisFilter:
    """Filter state of one track as floats: x = (p east, north, up, v east, north, up) and
    each axis's (a, b, c) = (var p, cov p v, var v)."""

    __slots__ = ("blocks", "callsign", "icao", "last_update_s", "n_updates", "t_s", "x")

    def __init__(
        self,
        icao: int,
        callsign: str,
        t_s: float,
        x: list[float],
        blocks: list[Block],
    ) -> None:
        self.icao = icao
        self.callsign = callsign
        self.t_s = t_s
        self.x = x
        self.blocks = blocks
        self.last_update_s = t_s
        self.n_updates = 1


def predict_axes(
    f: AxisFilter, t_s: float, psd: tuple[float, float, float]
) -> tuple[list[float], list[Block]]:
    """A filter's state and covariance blocks predicted to ``t_s`` [s] (the filter itself
    is not changed); ``psd`` is each axis's q [m²/s³]."""
    dt = t_s - f.t_s
    if dt == 0.0:
        return f.x, f.blocks
    x = f.x
    h = abs(dt)
    h2, h3 = h * h, h * h * h
    blocks = []
    for (a, b, c), q in zip(f.blocks, psd, strict=True):
        # F P Fᵀ + Q with F = [[1, Δt], [0, 1]] and Q = q [[Δt³/3, Δt²/2], [Δt²/2, Δt]].
        blocks.append(
            (
                a + dt * b + dt * (b + dt * c) + q * h3 / 3.0,
                b + dt * c + q * h2 / 2.0,
                c + q * h,
            )
        )
    moved = [x[0] + dt * x[3], x[1] + dt * x[4], x[2] + dt * x[5], x[3], x[4], x[5]]
    return moved, blocks


def axis_update(
    p: float,
    v: float,
    block: Block,
    zp: float | None,
    zv: float | None,
    r_p: float,
    r_v: float,
) -> tuple[float, float, Block]:
    """One axis's measurement update, Joseph form, with whichever of p and v was measured.

    Returns the updated (p, v) and covariance block (a, b, c).
    """
    a, b, c = block
    if zp is not None and zv is not None:
        sa, sc = a + r_p, c + r_v  # S = P + R
        det = sa * sc - b * b
        # K = P S⁻¹
        k00, k01 = (a * sc - b * b) / det, (b * sa - a * b) / det
        k10, k11 = (b * sc - c * b) / det, (c * sa - b * b) / det
        ip, iv = zp - p, zv - v
        p, v = p + k00 * ip + k01 * iv, v + k10 * ip + k11 * iv
    elif zp is not None:
        s = a + r_p
        k00, k01, k10, k11 = a / s, 0.0, b / s, 0.0
        ip = zp - p
        p, v = p + k00 * ip, v + k10 * ip
    elif zv is not None:
        s = c + r_v
        k00, k01, k10, k11 = 0.0, b / s, 0.0, c / s
        iv = zv - v
        p, v = p + k01 * iv, v + k11 * iv
    else:
        return p, v, block
    # (I − K) P (I − K)ᵀ + K R Kᵀ, R = diag(r_p, r_v) on the measured rows (K's columns of
    # the unmeasured ones are zero, so the full R is the same).
    m00, m01, m10, m11 = 1.0 - k00, -k01, -k10, 1.0 - k11
    t00, t01 = m00 * a + m01 * b, m00 * b + m01 * c
    t10, t11 = m10 * a + m11 * b, m10 * b + m11 * c
    na = t00 * m00 + t01 * m01 + k00 * k00 * r_p + k01 * k01 * r_v
    nb01 = t00 * m10 + t01 * m11 + k00 * k10 * r_p + k01 * k11 * r_v
    nb10 = t10 * m00 + t11 * m01 + k10 * k00 * r_p + k11 * k01 * r_v
    nc = t10 * m10 + t11 * m11 + k10 * k10 * r_p + k11 * k11 * r_v
    return p, v, (na, 0.5 * (nb01 + nb10), nc)
