"""Chapter 5's path cost, eqs. (16), (20)–(22), as one compiled pass over paths and segments."""

import numpy as np
from numba import njit
from numpy.typing import NDArray

from harness.geometry import REL_SPEED_EPS_M2PS2

__all__ = ["path_cost_kernel"]

FloatArray = NDArray[np.float64]


@njit(cache=True, nogil=True)
def path_cost_kernel(
    stations_m: FloatArray,
    inner_alt_m: FloatArray,
    start_alt_m: float,
    goal_alt_m: float,
    centres_m: FloatArray,
    velocities_mps: FloatArray,
    zone_radius_m: float,
    threat_weight: float,
    ground_speed_mps: float,
    moving: bool,
    out: FloatArray,
) -> None:  # pragma: no cover - compiled; covered through harness.plan.bbo.path.path_cost
    """Path costs of P paths into ``out``: segment lengths, × J_t where a zone is crossed.

    The same computation as :mod:`harness.plan.bbo.path` describes, without temporaries: for
    each segment, the squared minimum distance to each zone centre over the segment (static:
    over its parameter; ``moving``: over the time the UAV flies it, the centres moving at
    ``velocities_mps`` from t = 0), with eq. (16)'s τ clipped to the segment.

    Parameters
    ----------
    stations_m : numpy.ndarray
        Along-track positions of the k waypoints [m], shape (k,).
    inner_alt_m : numpy.ndarray
        Inner altitudes [m], shape (P, k − 2).
    start_alt_m, goal_alt_m : float
        Fixed first and last altitudes [m].
    centres_m : numpy.ndarray
        Zone centres (x, z) at t = 0 [m], shape (C, 2).
    velocities_mps : numpy.ndarray
        Their velocities [m/s], shape (C, 2) (read only when ``moving``).
    zone_radius_m : float
        Radius of every zone [m].
    threat_weight : float
        J_t of eq. (21) [-].
    ground_speed_mps : float
        Constant ground speed along the path [m/s] (read only when ``moving``).
    moving : bool
        Zones move (time-parametrised segments) instead of resting at ``centres_m``.
    out : numpy.ndarray
        Costs [m, weighted], shape (P,), written.
    """
    n_path, n_inner = inner_alt_m.shape
    n_zone = centres_m.shape[0]
    r2 = zone_radius_m * zone_radius_m
    for p in range(n_path):
        total = 0.0
        t0 = 0.0  # [s] time at the segment's start (moving only)
        z0 = start_alt_m
        for j in range(n_inner + 1):
            z1 = goal_alt_m if j == n_inner else inner_alt_m[p, j]
            x0 = stations_m[j]
            dx = stations_m[j + 1] - x0
            dz = z1 - z0
            length = np.sqrt(dx * dx + dz * dz)  # eq. (22)
            if moving:
                dt = length / ground_speed_mps
                wx0, wz0, t_end = dx / dt, dz / dt, dt  # UAV velocity on the segment [m/s]
            else:
                dt = 0.0
                wx0, wz0, t_end = dx, dz, 1.0  # per unit of the segment's parameter
            crossed = False
            for c in range(n_zone):
                rx = x0 - centres_m[c, 0]
                rz = z0 - centres_m[c, 1]
                wx, wz = wx0, wz0
                if moving:
                    vx, vz = velocities_mps[c, 0], velocities_mps[c, 1]
                    rx -= vx * t0
                    rz -= vz * t0
                    wx -= vx
                    wz -= vz
                vv = wx * wx + wz * wz
                s = -(rx * wx + rz * wz) / vv if vv >= REL_SPEED_EPS_M2PS2 else 0.0  # eq. (16)
                s = min(max(s, 0.0), t_end)  # the closest point within the segment
                ex = rx + wx * s
                ez = rz + wz * s
                if ex * ex + ez * ez < r2:
                    crossed = True
                    break
            total += threat_weight * length if crossed else length  # eqs. (20), (21)
            t0 += dt
            z0 = z1
        out[p] = total
