"""Plane and space geometry used across the harness: angle wrapping, eq. (16)'s CPA time and
polylines."""

import itertools
import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]

TWO_PI = 2.0 * math.pi
REL_SPEED_EPS_M2PS2 = 1e-12  # [m²/s²] below this |V_r|² the aircraft are treated as co-moving


def wrap_pi(angle_rad: float) -> float:
    """An angle wrapped to [−π, π) [rad].

    Parameters
    ----------
    angle_rad : float
        Any angle [rad].

    Returns
    -------
    float
        The same direction in [−π, π) [rad].
    """
    return (angle_rad + math.pi) % TWO_PI - math.pi


def wrap_2pi(angle_rad: float) -> float:
    """An angle wrapped to [0, 2π) [rad], e.g. a heading from a bearing.

    Parameters
    ----------
    angle_rad : float
        Any angle [rad].

    Returns
    -------
    float
        The same direction in [0, 2π) [rad].
    """
    return angle_rad % TWO_PI


def wrap_pi_array(angle_rad: ArrayLike) -> FloatArray:
    """Angles wrapped to [−π, π) [rad], elementwise (any shape)."""
    return np.asarray((np.asarray(angle_rad, dtype=np.float64) + np.pi) % TWO_PI - np.pi)


def crab_angle_rad(course_rad: float, wind_en_mps: ArrayLike, air_speed_mps: float) -> float:
    """Heading minus course [rad] that holds a course over ground in a wind (the wind
    correction angle, positive with the nose right of the track).

    The air velocity must cancel the wind's part across the track: V sin(ψ − χ) = −w_r,
    with w_r the wind's component to the right of the course χ.

    Parameters
    ----------
    course_rad : float
        The course to hold, clockwise from north [rad].
    wind_en_mps : array_like
        The wind's horizontal velocity (east, north) [m/s], shape (2,) or longer.
    air_speed_mps : float
        Horizontal speed through the air [m/s] (floored at 1 m/s).
    """
    w = np.asarray(wind_en_mps, dtype=float)
    w_right = float(w[0] * math.cos(course_rad) - w[1] * math.sin(course_rad))
    return -math.asin(max(-1.0, min(1.0, w_right / max(air_speed_mps, 1.0))))


def tau_from_products_s(r_dot_v_m2ps: ArrayLike, v_dot_v_m2ps2: ArrayLike) -> FloatArray:
    """Eq. (16) τ = −(r·v)/(v·v) from its two dot products, elementwise [s].

    The zero-relative-velocity rule: where ``v·v < REL_SPEED_EPS_M2PS2`` the separation never
    changes and τ is 0. τ is negative when the aircraft are diverging.

    Parameters
    ----------
    r_dot_v_m2ps : array_like
        r·v, relative position dotted with relative velocity [m²/s], shape S.
    v_dot_v_m2ps2 : array_like
        v·v [m²/s²], shape S.

    Returns
    -------
    numpy.ndarray
        τ [s], shape S.
    """
    dv = np.asarray(r_dot_v_m2ps, dtype=np.float64)
    vv = np.asarray(v_dot_v_m2ps2, dtype=np.float64)
    tau = np.zeros_like(vv)
    np.divide(-dv, vv, out=tau, where=vv >= REL_SPEED_EPS_M2PS2)  # eq. (16)
    return tau


def tau_from_products_one_s(r_dot_v_m2ps: float, v_dot_v_m2ps2: float) -> float:
    """:func:`tau_from_products_s` for one pair, in plain floats (for per-tick callers,
    where numpy's per-call cost would dominate): eq. (16) with the same co-moving rule.

    Parameters
    ----------
    r_dot_v_m2ps : float
        r·v [m²/s].
    v_dot_v_m2ps2 : float
        v·v [m²/s²].

    Returns
    -------
    float
        τ [s].
    """
    if not v_dot_v_m2ps2 >= REL_SPEED_EPS_M2PS2:  # co-moving (or NaN): 0, as the array form
        return 0.0
    return -r_dot_v_m2ps / v_dot_v_m2ps2  # eq. (16)


def time_of_closest_approach_s(rel_pos_m: ArrayLike, rel_vel_mps: ArrayLike) -> float | FloatArray:
    """Time from now to the closest approach of two bodies at constant velocity, eq. (16) [s].

    τ = −(r·v)/(v·v) minimises |r + v t|; 0 when the relative velocity is below the
    co-moving threshold (see :func:`tau_from_products_s`).

    Parameters
    ----------
    rel_pos_m : array_like
        r, the other body's position minus this one's [m], shape (k,) or (N, k): k = 3 for
        ENU, 2 for the horizontal plane.
    rel_vel_mps : array_like
        v = dr/dt, velocity difference in the same order [m/s], the shape of ``rel_pos_m``.

    Returns
    -------
    float or numpy.ndarray
        τ [s]: a float for one pair, shape (N,) for rows of pairs.
    """
    r = np.asarray(rel_pos_m, dtype=np.float64)
    v = np.asarray(rel_vel_mps, dtype=np.float64)
    if r.shape != v.shape or r.ndim not in (1, 2) or r.shape[-1] == 0:
        raise ValueError(
            f"relative position and velocity must both have shape (k,) or (N, k); "
            f"got {r.shape} and {v.shape}"
        )
    # Summed component by component, in order: the detector's arithmetic, bit for bit.
    rv = r[..., 0] * v[..., 0]
    vv = v[..., 0] * v[..., 0]
    for k in range(1, r.shape[-1]):
        rv = rv + r[..., k] * v[..., k]
        vv = vv + v[..., k] * v[..., k]
    tau = tau_from_products_s(rv, vv)
    return float(tau) if r.ndim == 1 else tau


def densified(points_m: ArrayLike, step_m: float) -> FloatArray:
    """A polyline with points at most ``step_m`` apart along each segment.

    Parameters
    ----------
    points_m : array_like
        Vertices, shape (K, d) [m], d = 2 or 3.
    step_m : float
        Largest spacing [m].

    Returns
    -------
    numpy.ndarray
        The vertices and points evenly between them, shape (M, d) [m], the first vertex first.
    """
    p = np.asarray(points_m, dtype=float)
    parts = [p[:1]]
    for a, b in itertools.pairwise(p):
        n = max(1, int(np.ceil(float(np.linalg.norm(b - a)) / step_m)))
        parts.append(a + (b - a) * (np.arange(1, n + 1) / n)[:, None])
    return np.vstack(parts)
