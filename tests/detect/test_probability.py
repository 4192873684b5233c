"""Eq. (17) against closed forms and against Monte-Carlo sampling of the track noise."""

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.stats import norm

from harness.detect.cpa import closest_approach
from harness.detect.probability import (
    conflict_probability,
    miss_sigma_m,
    separation_covariance,
)

D_SAFE_M = 1852.0


def test_closed_forms():
    """Eq. (17) is ∫_{−D}^{D} N(x; μ, σ²) dx. With z = (x − μ)/σ it is Φ((D − μ)/σ) −
    Φ((−D − μ)/σ), so: μ = 0, σ = D gives Φ(1) − Φ(−1) = 2Φ(1) − 1; μ = D gives
    Φ(0) − Φ(−2D/σ) → ½ as σ/D → 0; σ → 0 gives the indicator μ ≤ D."""
    assert conflict_probability(0.0, D_SAFE_M, D_SAFE_M) == pytest.approx(2 * norm.cdf(1) - 1)
    assert conflict_probability(D_SAFE_M, 1.0, D_SAFE_M) == pytest.approx(0.5)
    np.testing.assert_array_equal(
        conflict_probability([100.0, 1852.0, 2000.0], 0.0, D_SAFE_M), [1.0, 1.0, 0.0]
    )
    # Far outside: tiny but not negative, and monotone in the mean.
    p = conflict_probability(np.linspace(0, 10 * D_SAFE_M, 50), 300.0, D_SAFE_M)
    assert np.all(np.diff(p) <= 0) and np.all(p >= 0) and p[-1] < 1e-12


@pytest.mark.parametrize("sigma_m", [5.0, 150.0, 900.0, 4000.0])
def test_probability_is_the_gaussian_mass_inside_dsafe_by_quadrature(sigma_m: float) -> None:
    """Eq. (17) against numerical integration of the normal density over [−D_safe, D_safe]."""
    means = np.array([0.0, 300.0, 1500.0, 1852.0, 2200.0, 4000.0])
    p = conflict_probability(means, sigma_m, D_SAFE_M)
    for mean, p_eq17 in zip(means, p, strict=True):
        peak = [mean] if mean < D_SAFE_M else None  # a narrow peak inside the interval
        mass, _ = quad(norm.pdf, -D_SAFE_M, D_SAFE_M, args=(mean, sigma_m), points=peak)
        assert p_eq17 == pytest.approx(mass, abs=1e-9)


def test_rejects_bad_parameters():
    with pytest.raises(ValueError, match="sigma_m"):
        conflict_probability(1.0, -1.0, D_SAFE_M)
    with pytest.raises(ValueError, match="d_safe_m"):
        conflict_probability(1.0, 1.0, 0.0)


def _crossing_case():
    """Ownship north at 60 m/s; intruder from the right, nominal miss ≈ 1.8 km at τ ≈ 100 s."""
    own_p, own_v = np.zeros(3), np.array([0.0, 60.0, 0.0])
    intr_p, intr_v = np.array([6000.0, 6000.0 + 1800 * np.sqrt(2), 0.0]), np.array([-60, 0, 0.0])
    sig_p, sig_v = 60.0, 1.5
    cov = np.diag([sig_p**2] * 3 + [sig_v**2] * 3)
    cov[0, 3] = cov[3, 0] = cov[1, 4] = cov[4, 1] = 0.3 * sig_p * sig_v  # some p–v correlation
    return own_p, own_v, intr_p, intr_v, cov


def test_sigma_and_probability_match_monte_carlo_of_linear_model():
    own_p, own_v, intr_p, intr_v, cov = _crossing_case()
    cpa = closest_approach(own_p, own_v, intr_p[None], intr_v[None])
    tau, miss = float(cpa.tau_s[0]), cpa.miss_vector_m[0]
    sigma = float(miss_sigma_m(cov, cpa.tau_s, cpa.miss_vector_m, cpa.rel_vel_mps)[0])
    p_eq17 = float(conflict_probability(cpa.miss_distance_m, sigma, D_SAFE_M)[0])

    rng = np.random.default_rng(20240611)
    n = 200_000
    noise = rng.multivariate_normal(np.zeros(6), cov, n)
    d_tau = (intr_p - own_p + noise[:, :3]) + (intr_v - own_v + noise[:, 3:]) * tau
    u = miss / np.linalg.norm(miss)
    x = d_tau @ u  # the signed miss along the nominal miss direction, as eq. (17) models it
    assert np.std(x) == pytest.approx(sigma, rel=0.01)
    p_mc = float(np.mean(np.abs(x) <= D_SAFE_M))
    stderr = np.sqrt(p_mc * (1 - p_mc) / n)
    assert 0.3 < p_eq17 < 0.9  # a case where the probability is informative
    assert abs(p_mc - p_eq17) < 4 * stderr + 1e-3


def test_probability_close_to_full_nonlinear_monte_carlo():
    # Recompute τ and |D_m| for every noisy sample. Eq. (17) keeps only the spread along the
    # miss direction; the spread perpendicular to it (here vertical, σ ≈ 160 m) can only
    # lengthen |D_m| (by ≈ σ²/(2 D̄) ≈ 7 m), so the full probability is slightly lower.
    own_p, own_v, intr_p, intr_v, cov = _crossing_case()
    cpa = closest_approach(own_p, own_v, intr_p[None], intr_v[None])
    sigma = miss_sigma_m(cov, cpa.tau_s, cpa.miss_vector_m, cpa.rel_vel_mps)
    p_eq17 = float(conflict_probability(cpa.miss_distance_m, sigma, D_SAFE_M)[0])
    rng = np.random.default_rng(99)
    noise = rng.multivariate_normal(np.zeros(6), cov, 100_000)
    full = closest_approach(own_p, own_v, intr_p + noise[:, :3], intr_v + noise[:, 3:])
    p_mc = float(np.mean(full.miss_distance_m <= D_SAFE_M))
    assert 0.0 < p_eq17 - p_mc < 0.03


def test_separation_covariance_is_the_sampled_covariance_of_the_prediction():
    """Σ_D(τ) against the covariance of D + V_r τ over sampled relative states."""
    rng = np.random.default_rng(7)
    root = rng.normal(size=(6, 6)) * np.array([30.0, 50.0, 10.0, 1.0, 2.0, 0.5])[:, None]
    cov = root @ root.T  # a full covariance, position-velocity correlations included
    x = rng.multivariate_normal(np.zeros(6), cov, 400_000)
    for tau_s in (0.0, 10.0, 60.0):
        sampled = np.cov((x[:, :3] + tau_s * x[:, 3:]).T)
        out = separation_covariance(cov, tau_s)
        # sampling error of a covariance entry: ≈ √(2/n) of the diagonal scale
        scale = np.sqrt(np.outer(np.diag(out), np.diag(out)))
        assert np.max(np.abs(out - sampled) / scale) < 0.01
    batch = separation_covariance(np.stack([cov, 2 * cov]), np.array([10.0, 60.0]))
    np.testing.assert_allclose(batch[1], 2 * separation_covariance(cov, 60.0))


def test_direct_hit_uses_plane_perpendicular_to_relative_velocity():
    """Isotropic noise, uncorrelated: Σ_D(τ) = (σ_p² + τ² σ_v²) I, so the variance along any
    direction of the perpendicular plane is σ_p² + τ² σ_v² = 100 + 400 m²."""
    cov = np.diag([100.0] * 3 + [1.0] * 3)
    s = miss_sigma_m(cov[None], np.array([20.0]), np.zeros((1, 3)), np.array([[0, -100.0, 0]]))
    assert s[0] == pytest.approx(np.sqrt(100.0 + 400.0))
    s0 = miss_sigma_m(cov[None], np.array([0.0]), np.zeros((1, 3)), np.zeros((1, 3)))
    assert s0[0] == pytest.approx(10.0)
