"""Probability of conflict from the predicted miss distance and its uncertainty, eq. (17).

Eq. (17) treats the miss distance along the miss direction as a Gaussian variable
``x ~ N(D̄_m, σ_r²)`` and integrates its density over ``[−D_safe, D_safe]``::

    P(conflict) = 1/(σ_r √(2π)) ∫_{−D_safe}^{D_safe} exp(−(x − D̄_m)² / (2 σ_r²)) dx
                = Φ((D_safe − D̄_m)/σ_r) − Φ((−D_safe − D̄_m)/σ_r)

The thesis prints the exponent as ``−(x − D̄_m)²/(2 σ_r)``; that is not dimensionless and not
a normalised density. The square on σ_r is restored here.

σ_r comes from the relative-state covariance. A constant-velocity prediction of the
separation ``D(τ) = D + V_r τ`` is linear in the state ``[D, V_r]``, so its covariance is::

    Σ_D(τ) = Σ_p + τ (Σ_pv + Σ_pvᵀ) + τ² Σ_v

with Σ_p, Σ_v, Σ_pv the position, velocity and cross blocks of the 6×6 covariance (ownship
plus intruder when both are uncertain). τ is held at its nominal value: to first order a
change of τ moves the CPA along V_r, which does not change the miss distance (eq. (15)).
σ_r is Σ_D(τ) projected on the miss unit vector ``û = D̄_m / |D̄_m|``:
``σ_r² = ûᵀ Σ_D(τ) û``. When the nominal miss is zero (a direct hit) the direction is
undefined; σ_r² is then the mean variance over the plane perpendicular to V_r,
``tr(P⊥ Σ_D P⊥)/2`` with ``P⊥ = I − v̂ v̂ᵀ``, or ``tr(Σ_D)/3`` when V_r is zero too.
"""

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]

MISS_DIRECTION_EPS_M = 1e-6  # [m] below this the miss vector has no usable direction
_REL_SPEED_EPS_MPS = 1e-6  # [m/s] below this V_r has no usable direction


def conflict_probability(
    miss_distance_m: ArrayLike, sigma_m: ArrayLike, d_safe_m: float | ArrayLike
) -> FloatArray:
    """Probability that the miss distance is within the safe distance, eq. (17), elementwise.

    Parameters
    ----------
    miss_distance_m : array_like
        Mean miss distance D̄_m ≥ 0 [m], any shape.
    sigma_m : array_like
        Standard deviation σ_r of the miss distance [m], broadcastable; σ_r = 0 gives the
        indicator ``D̄_m ≤ D_safe``.
    d_safe_m : float or array_like
        Minimum safe separation D_safe > 0 [m], broadcastable.

    Returns
    -------
    numpy.ndarray
        P(conflict) in [0, 1], the broadcast shape.
    """
    from scipy.special import ndtr  # imported here: the run loop uses the scalar form below

    mean = np.abs(np.asarray(miss_distance_m, dtype=np.float64))
    sigma = np.asarray(sigma_m, dtype=np.float64)
    d_safe = np.asarray(d_safe_m, dtype=np.float64)
    if np.any(sigma < 0.0) or np.any(d_safe <= 0.0):
        raise ValueError(f"need sigma_m >= 0 and d_safe_m > 0; got {sigma_m!r}, {d_safe_m!r}")
    mean, sigma, d_safe = np.broadcast_arrays(mean, sigma, d_safe)
    degenerate = sigma <= 0.0
    safe_sigma = np.where(degenerate, 1.0, sigma)
    # Φ(a) − Φ(b) written as Φ(a) − Φ(−|b|) keeps precision for mean ≫ d_safe.
    p = ndtr((d_safe - mean) / safe_sigma) - ndtr(-(d_safe + mean) / safe_sigma)
    p = np.where(degenerate, (mean <= d_safe).astype(np.float64), p)
    return np.clip(p, 0.0, 1.0)


def separation_covariance(cov_pv: ArrayLike, tau_s: ArrayLike) -> FloatArray:
    """Covariance of the predicted separation D + V_r τ [m²].

    Parameters
    ----------
    cov_pv : array_like
        Covariance of the relative state ``[D (m), V_r (m/s)]``, shape S + (6, 6).
    tau_s : array_like
        Prediction time τ [s], shape S (broadcastable).

    Returns
    -------
    numpy.ndarray
        ``Σ_p + τ (Σ_pv + Σ_pvᵀ) + τ² Σ_v`` [m²], shape S + (3, 3).
    """
    c = np.asarray(cov_pv, dtype=np.float64)
    if c.shape[-2:] != (6, 6):
        raise ValueError(f"cov_pv must have shape (..., 6, 6); got {c.shape}")
    t = np.asarray(tau_s, dtype=np.float64)[..., None, None]
    s_p = c[..., :3, :3]
    s_pv = c[..., :3, 3:]
    s_v = c[..., 3:, 3:]
    out: FloatArray = s_p + t * (s_pv + np.swapaxes(s_pv, -1, -2)) + t * t * s_v
    return out


def miss_sigma_m(
    cov_pv: ArrayLike, tau_s: ArrayLike, miss_vector_m: ArrayLike, rel_vel_mps: ArrayLike
) -> FloatArray:
    """Standard deviation σ_r of the miss distance along the miss direction [m].

    Parameters
    ----------
    cov_pv : array_like
        Covariance of the relative state ``[D, V_r]`` [m², m²/s, m²/s²], shape S + (6, 6).
    tau_s : array_like
        Time to CPA τ [s], shape S.
    miss_vector_m : array_like
        Nominal miss vector D̄_m [m], shape S + (3,).
    rel_vel_mps : array_like
        Nominal relative velocity V_r [m/s], shape S + (3,), used only when D̄_m = 0.

    Returns
    -------
    numpy.ndarray
        σ_r [m], shape S.
    """
    sigma_d = separation_covariance(cov_pv, tau_s)
    miss = np.asarray(miss_vector_m, dtype=np.float64)
    vel = np.asarray(rel_vel_mps, dtype=np.float64)
    miss_norm = np.linalg.norm(miss, axis=-1, keepdims=True)
    has_dir = miss_norm[..., 0] > MISS_DIRECTION_EPS_M
    u = miss / np.where(has_dir[..., None], miss_norm, 1.0)
    var_along = np.einsum("...i,...ij,...j->...", u, sigma_d, u)

    vel_norm = np.linalg.norm(vel, axis=-1, keepdims=True)
    has_vel = vel_norm[..., 0] > _REL_SPEED_EPS_MPS
    vhat = vel / np.where(has_vel[..., None], vel_norm, 1.0)
    trace = np.trace(sigma_d, axis1=-2, axis2=-1)
    var_v = np.einsum("...i,...ij,...j->...", vhat, sigma_d, vhat)
    # tr(P⊥ Σ P⊥) = tr(Σ) − v̂ᵀ Σ v̂ for a unit v̂.
    var_fallback = np.where(has_vel, (trace - var_v) / 2.0, trace / 3.0)

    var = np.where(has_dir, var_along, var_fallback)
    out: FloatArray = np.sqrt(np.clip(var, 0.0, None))
    return out


_SQRT_HALF = math.sqrt(0.5)


def conflict_probability_one(miss_distance_m: float, sigma_m: float, d_safe_m: float) -> float:
    """:func:`conflict_probability` for one intruder, in plain floats (Φ from ``math.erfc``).

    Parameters
    ----------
    miss_distance_m : float
        Mean miss distance D̄_m [m].
    sigma_m : float
        σ_r ≥ 0 [m]; 0 gives the indicator ``D̄_m ≤ D_safe``.
    d_safe_m : float
        D_safe > 0 [m].

    Returns
    -------
    float
        P(conflict) in [0, 1], eq. (17).
    """
    if sigma_m < 0.0 or d_safe_m <= 0.0:
        raise ValueError(f"need sigma_m >= 0 and d_safe_m > 0; got {sigma_m!r}, {d_safe_m!r}")
    mean = abs(miss_distance_m)
    if sigma_m <= 0.0:
        return 1.0 if mean <= d_safe_m else 0.0
    # Φ(x) = erfc(−x/√2)/2; Φ(a) − Φ(−|b|) as in conflict_probability.
    hi = 0.5 * math.erfc(-(d_safe_m - mean) / sigma_m * _SQRT_HALF)
    lo = 0.5 * math.erfc((d_safe_m + mean) / sigma_m * _SQRT_HALF)
    return min(1.0, max(0.0, hi - lo))


def miss_sigma_one(
    cov_pv: list[list[float]],
    tau_s: float,
    miss_vector_m: tuple[float, float, float],
    rel_vel_mps: tuple[float, float, float],
) -> float:
    """:func:`miss_sigma_m` for one intruder, in plain floats.

    Parameters
    ----------
    cov_pv : list of list of float
        Covariance of the relative state ``[D, V_r]``, 6 rows of 6 [m², m²/s, m²/s²].
    tau_s : float
        Time to CPA τ [s].
    miss_vector_m : tuple of float
        Nominal miss vector D̄_m [m].
    rel_vel_mps : tuple of float
        Nominal relative velocity V_r [m/s], used only when D̄_m = 0.

    Returns
    -------
    float
        σ_r [m].
    """
    t, t2 = tau_s, tau_s * tau_s
    c = cov_pv
    # Σ_D(τ) = Σ_p + τ (Σ_pv + Σ_pvᵀ) + τ² Σ_v, the 3 × 3 of separation_covariance.
    s = [
        [c[i][j] + t * (c[i][j + 3] + c[j][i + 3]) + t2 * c[i + 3][j + 3] for j in range(3)]
        for i in range(3)
    ]

    def quad(u: tuple[float, float, float]) -> float:
        return sum(u[i] * sum(s[i][j] * u[j] for j in range(3)) for i in range(3))

    mx, my, mz = miss_vector_m
    norm = math.sqrt(mx * mx + my * my + mz * mz)
    if norm > MISS_DIRECTION_EPS_M:
        var = quad((mx / norm, my / norm, mz / norm))
    else:
        vx, vy, vz = rel_vel_mps
        trace = s[0][0] + s[1][1] + s[2][2]
        speed = math.sqrt(vx * vx + vy * vy + vz * vz)
        if speed > _REL_SPEED_EPS_MPS:
            var = (trace - quad((vx / speed, vy / speed, vz / speed))) / 2.0
        else:
            var = trace / 3.0
    return math.sqrt(max(var, 0.0))
