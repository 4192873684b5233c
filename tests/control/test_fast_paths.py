"""The controller's per-tick fast paths agree with the plain reference code they replace.

The model terms in closed form against :meth:`AircraftModel.moment_terms_reference` (exact
differences of the published force and moment model), the scalar 2 × 2 lateral solve against
the same law written with numpy arrays and ``np.linalg.solve``, and the control statistics'
running accumulators against numpy over the whole sample. Tolerance: 10⁻⁹ relative (a term
near zero: 10⁻⁹ of the largest term of its kind), far above rounding and far below anything
the loops could notice.
"""

import math
from dataclasses import astuple

import numpy as np
import pytest

from harness.control.aerosonde import AerosondeModel
from harness.control.gains import EnergyGains
from harness.control.lateral import lateral_law
from harness.control.measure import Measurement
from harness.control.model import AircraftModel, FlightCondition, LateralTerms
from harness.control.rcam import RcamModel
from harness.geometry import wrap_pi
from harness.metrics.control import ControlMonitor, ControlSample
from harness.smooth.flight import FlightSample

RTOL = 1e-9

_SPEEDS_MPS = {"rcam": (55.0, 170.0), "aerosonde": (12.0, 35.0)}


def _model(name: str) -> AircraftModel:
    return RcamModel() if name == "rcam" else AerosondeModel()


def _conditions(name: str, n: int, seed: int) -> list[FlightCondition]:
    """Random conditions over the flight envelope, stall polynomial included (RCAM α > 14.5°)."""
    rng = np.random.default_rng(seed)
    lo, hi = _SPEEDS_MPS[name]
    return [
        FlightCondition(
            float(rng.uniform(lo, hi)),
            float(rng.uniform(-0.2, 0.35)),
            float(rng.uniform(-0.2, 0.2)),
            tuple(float(x) for x in rng.uniform(-0.6, 0.6, 3)),  # type: ignore[arg-type]
            float(rng.uniform(0.6, 1.3)),
        )
        for _ in range(n)
    ]


def _flat(terms: tuple[object, LateralTerms]) -> np.ndarray:
    pitch, lateral = terms
    (la, lr), (na, nr) = lateral.control_nm_per_rad
    return np.array([*astuple(pitch), *lateral.moment0_nm, la, lr, na, nr])  # type: ignore[call-overload]


@pytest.mark.parametrize("name", ["rcam", "aerosonde"])
def test_closed_form_model_terms_equal_the_exact_differences(name: str) -> None:
    """M₀, M_θ,δe, the thrust arm, c_q, [L₀, N₀] and B in closed form are the differences of
    the full force and moment model, at 500 random conditions."""
    model = _model(name)
    fast = np.array([_flat(model.moment_terms(c)) for c in _conditions(name, 500, 7)])
    ref = np.array([_flat(model.moment_terms_reference(c)) for c in _conditions(name, 500, 7)])
    # moments [N·m] and powers [N·m/rad] share a scale per column; the thrust arm is in metres
    scale = np.max(np.abs(ref), axis=0)
    err = np.abs(fast - ref)
    bound = RTOL * np.maximum(np.abs(ref), 1e-3 * scale) + 1e-12
    assert np.all(err <= bound), f"worst {np.max(err / bound):.3g} of the bound"
    # the terms are not trivially zero: the test compares something
    assert np.all(scale[[0, 1, 3, 4, 5, 6]] > 0.0)


def _lateral_law_numpy(
    model: AircraftModel,
    m: Measurement,
    ref: FlightSample,
    pitch_accel_ref_radps2: float,
    gains: EnergyGains,
    terms: LateralTerms,
) -> tuple[float, float, float, float]:
    """Eq. (80) as first written: arrays, matrix products and ``np.linalg.solve``."""
    phi, theta = m.roll_rad, m.pitch_rad
    phi_d, theta_d, psi_d = m.euler_rates()
    p, q, r = (float(x) for x in m.rates_radps)
    e = np.array([phi - ref.roll_rad, wrap_pi(m.heading_rad - ref.heading_rad)])
    e_rate = np.array([phi_d - ref.roll_rate_radps, psi_d - ref.heading_rate_radps])
    accel = np.array(
        [
            ref.roll_accel_radps2 - gains.roll_kp_ps2 * e[0] - gains.roll_kd_ps * e_rate[0],
            ref.heading_accel_radps2
            - gains.heading_kp_ps2 * e[1]
            - gains.heading_kd_ps * e_rate[1],
        ]
    )
    sp, cp = math.sin(phi), math.cos(phi)
    st, ct = math.sin(theta), math.cos(theta)
    jac = np.array([[1.0, -st], [0.0, cp * ct]])
    b = np.array(
        [
            -psi_d * theta_d * ct,
            -pitch_accel_ref_radps2 * sp
            - theta_d * phi_d * cp
            - psi_d * phi_d * sp * ct
            - psi_d * theta_d * cp * st,
        ]
    )
    body_accel = jac @ accel + b
    inertia = model.inertia_kgm2
    ix, iy, iz, ixz = inertia[0, 0], inertia[1, 1], inertia[2, 2], -inertia[0, 2]
    i2 = np.array([[ix, -ixz], [-ixz, iz]])
    gyro = np.array([(iz - iy) * q * r - ixz * p * q, (iy - ix) * p * q + ixz * q * r])
    control = np.array(terms.control_nm_per_rad)
    u = np.linalg.solve(control, i2 @ body_accel + gyro - np.array(terms.moment0_nm))
    return float(u[0]), float(u[1]), float(body_accel[0]), float(body_accel[1])


def _sample(rng: np.random.Generator, v: float) -> FlightSample:
    """A reference with every lateral derivative non-zero."""
    x = [float(y) for y in rng.uniform(-0.5, 0.5, 6)]
    return FlightSample(
        t_s=0.0,
        airspeed_mps=v,
        airspeed_rate_mps2=0.0,
        heading_rad=float(rng.uniform(0.0, 2.0 * math.pi)),
        heading_rate_radps=x[0] * 0.1,
        heading_accel_radps2=x[1] * 0.05,
        roll_rad=x[2],
        roll_rate_radps=x[3] * 0.2,
        roll_accel_radps2=x[4] * 0.2,
        pitch_rad=math.nan,
        pitch_rate_radps=math.nan,
        pitch_accel_radps2=math.nan,
        altitude_m=1000.0,
        altitude_rate_mps=0.0,
        gamma_rad=0.0,
        gamma_rate_radps=0.0,
        gamma_accel_radps2=0.0,
    )


@pytest.mark.parametrize("name", ["rcam", "aerosonde"])
def test_scalar_lateral_solve_equals_the_matrix_form(name: str) -> None:
    """Aileron, rudder and the body accelerations of eq. (80) by Cramer's rule agree with
    ``np.linalg.solve`` of the matrix form at 300 random states and references."""
    model, gains = _model(name), EnergyGains()
    rng = np.random.default_rng(11)
    worst = 0.0
    for c in _conditions(name, 300, 3):
        m = Measurement(
            t_s=0.0,
            airspeed_mps=c.airspeed_mps,
            alpha_rad=c.alpha_rad,
            beta_rad=c.beta_rad,
            roll_rad=float(rng.uniform(-0.8, 0.8)),
            pitch_rad=float(rng.uniform(-0.4, 0.4)),
            heading_rad=float(rng.uniform(0.0, 2.0 * math.pi)),
            rates_radps=np.array(c.rates_radps),
            altitude_m=1000.0,
            climb_rate_mps=0.0,
            density_kgm3=c.density_kgm3,
        )
        ref = _sample(rng, c.airspeed_mps)
        terms = model.moment_terms(c)[1]
        theta_acc = float(rng.uniform(-0.3, 0.3))
        out = lateral_law(model, m, ref, theta_acc, gains, terms)
        fast = np.array(
            [out.aileron_rad, out.rudder_rad, out.roll_accel_radps2, out.yaw_accel_radps2]
        )
        slow = np.array(_lateral_law_numpy(model, m, ref, theta_acc, gains, terms))
        err = np.abs(fast - slow) / np.maximum(np.abs(slow), 1e-6)
        worst = max(worst, float(np.max(err)))
    assert worst <= RTOL


def test_control_statistics_are_numpys_over_the_whole_run() -> None:
    """The monitor's running min, max, max |x| and RMS (NaN samples skipped, wrapped heading
    errors) equal numpy's over the stored samples."""
    rng = np.random.default_rng(5)
    n = 400
    x = rng.normal(0.0, 0.3, (n, 8))
    alt_ref = np.where(rng.uniform(size=n) < 0.2, math.nan, 1000.0)
    heading = rng.uniform(0.0, 2.0 * math.pi, n)
    heading_ref = heading + rng.normal(0.0, 0.2, n) + 2.0 * math.pi * rng.integers(-1, 2, n)
    monitor = ControlMonitor("a", "rcam", 60.0)
    for k in range(n):
        monitor.update(
            ControlSample(
                pitch_rad=x[k, 0],
                pitch_rate_radps=x[k, 1],
                roll_rad=x[k, 2],
                roll_rate_radps=x[k, 3],
                heading_rad=float(heading[k]),
                airspeed_mps=80.0 + x[k, 4],
                altitude_m=1000.0 + 10.0 * x[k, 5],
                pitch_ref_rad=0.0,
                roll_ref_rad=0.0,
                heading_ref_rad=float(heading_ref[k]),
                altitude_ref_m=float(alt_ref[k]),
                heading_target_rad=float(heading_ref[k]),
                heading_settled=k >= n // 2,
                elevator_rad=x[k, 6],
                aileron_rad=x[k, 7],
                rudder_rad=-x[k, 7],
                throttle_rad=math.nan,
                throttle_norm=0.5 + x[k, 6],
                saturated=k % 10 == 0,
            )
        )
    s = monitor.summary()
    deg = 180.0 / math.pi
    e_alt = 10.0 * x[:, 5] + 1000.0 - alt_ref
    e_alt = e_alt[~np.isnan(e_alt)]
    e_head = (np.mod(heading - heading_ref + math.pi, 2.0 * math.pi) - math.pi) * deg
    assert s.samples == n
    assert s.saturated_fraction == pytest.approx(0.1)
    assert s.elevator_min_deg == pytest.approx(np.min(x[:, 6]) * deg, rel=1e-12)
    assert s.elevator_max_deg == pytest.approx(np.max(x[:, 6]) * deg, rel=1e-12)
    assert s.aileron_max_deg == pytest.approx(np.max(np.abs(x[:, 7])) * deg, rel=1e-12)
    assert s.pitch_error_rms_deg == pytest.approx(np.sqrt(np.mean(x[:, 0] ** 2)) * deg, rel=1e-9)
    assert s.altitude_error_rms_m == pytest.approx(np.sqrt(np.mean(e_alt**2)), rel=1e-9)
    assert s.altitude_error_max_m == pytest.approx(np.max(np.abs(e_alt)), rel=1e-12)
    assert s.heading_error_max_deg == pytest.approx(np.max(np.abs(e_head)), rel=1e-9)
    assert s.settled_heading_error_deg == pytest.approx(np.max(np.abs(e_head[n // 2 :])), rel=1e-9)
    assert math.isnan(s.throttle_min_deg) and math.isnan(s.throttle_max_deg)
    assert all(isinstance(v, float) for v in (s.elevator_min_deg, s.pitch_error_rms_deg))


def test_the_clamps_are_the_builtins_min_max_even_at_nan_inf_and_signed_zero() -> None:
    """The controller's and the autopilot's clamps written as comparisons return exactly what
    ``min(hi, max(lo, x))`` and ``max(-limit, min(limit, x))`` return."""
    from harness.control.controller import _clip as clip_range
    from harness.pilots.autopilot import _clip as clip_limit

    values = [math.nan, math.inf, -math.inf, 0.0, -0.0, 0.3, -0.3, 0.5, -0.5, 2.0, -2.0]
    for x in values:
        for lo, hi in ((-0.5, 0.5), (-0.4363, 0.1745), (0.0, 1.0)):
            got, want = clip_range(x, lo, hi), min(hi, max(lo, x))
            assert got == want and math.copysign(1.0, got) == math.copysign(1.0, want)
        for limit in (0.3, 0.5, 1.0):
            got, want = clip_limit(x, limit), max(-limit, min(limit, x))
            assert got == want and math.copysign(1.0, got) == math.copysign(1.0, want)
