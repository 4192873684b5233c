"""The JSBSim RCAM against an independent implementation of the GARTEUR equations.

The reference (``rcam_reference.py``) is written from the report's equations, the same ones the
thesis multiplies out in chapter 3, eqs. (1)-(10). Two deliberate differences between the
report's world and JSBSim's are handled, not hidden:

* Air density. The report holds rho = 1.225 kg/m³; the JSBSim model uses JSBSim's standard
  atmosphere so that altitude matters. Every comparison evaluates the reference at the density
  JSBSim reports (``atmosphere/rho-slugs_ft3``) at the aircraft's altitude.
* Gravity. The report flies a flat, non-rotating earth with g = 9.81 m/s²; JSBSim's gravity is
  WGS-84 gravitation on a rotating earth. The tests fly on the equator heading north, where the
  Coriolis acceleration of the velocity vanishes and gravitation and the centrifugal
  acceleration are both vertical, and give the reference g_eff = gravitation − Ω²r (r: distance
  from the earth's centre). The engines' F = δ_th·m·g keeps the report's g = 9.81 in both.
  Solving the reference with 9.81 instead would move the trim by about 0.04° in α.

Force and moment comparisons need no gravity at all: they compare JSBSim's aerodynamic and
propulsive loads (body axes, about the CG) with the reference's at the same state.
"""

import math

import jsbsim
import numpy as np
import pytest
import rcam_reference as ref
from scipy.integrate import solve_ivp

from harness.units import FT_TO_M, LBF_TO_N, M_TO_FT, SLUG_TO_KG
from harness.world.models import new_fdm, resolve_model

DT_S = 1.0 / 120.0  # [s] the harness's FDM step
OMEGA_EARTH_RPS = 7.292115e-5  # [rad/s] WGS-84 earth rotation rate
R_EQUATOR_M = 6378137.0  # [m] WGS-84 equatorial radius
RHO_SLUGFT3_TO_KGM3 = SLUG_TO_KG / FT_TO_M**3
LBFFT_TO_NM = LBF_TO_N * FT_TO_M


def _fdm(dt_s: float = DT_S) -> jsbsim.FGFDMExec:
    return new_fdm(resolve_model("rcam"), dt_s)


def _tail_rad(norm: float) -> float:
    """Documented tailplane map: −1 → −25°, 0 → 0°, +1 → +10°, zero-centred."""
    norm = min(max(norm, -1.0), 1.0)
    return math.radians(25.0) * norm if norm < 0 else math.radians(10.0) * norm


def _throttle_rad(norm: float) -> float:
    """Documented throttle map: 0 → 0.5°, 1 → 10°."""
    return math.radians(0.5) + math.radians(9.5) * min(max(norm, 0.0), 1.0)


def _rho_kgm3(fdm: jsbsim.FGFDMExec) -> float:
    return float(fdm["atmosphere/rho-slugs_ft3"]) * RHO_SLUGFT3_TO_KGM3


def _g_eff_mps2(fdm: jsbsim.FGFDMExec) -> float:
    """Gravitation minus the centrifugal acceleration, on the equator [m/s²]."""
    r_m = R_EQUATOR_M + float(fdm["position/h-sl-ft"]) * FT_TO_M
    return float(fdm["accelerations/gravity-ft_sec2"]) * FT_TO_M - OMEGA_EARTH_RPS**2 * r_m


def _vector(fdm: jsbsim.FGFDMExec, names: tuple[str, str, str], scale: float) -> np.ndarray:
    return np.array([float(fdm[n]) for n in names]) * scale


def _relative_errors(jsb: np.ndarray, rf: np.ndarray) -> np.ndarray:
    """Per-component error relative to the component, or to 1 % of the vector when smaller."""
    floor = 0.01 * np.linalg.norm(rf)
    return np.abs(jsb - rf) / np.maximum(np.abs(rf), floor)


def test_loads_and_angular_accelerations_match_reference_at_random_states() -> None:
    """At 300 random states and controls, JSBSim's loads agree with the reference to 0.5 %.

    Each state is set through ``ic/`` properties and ``run_ic()``; the reference gets the
    control positions from the documented command maps, so the flight control system is
    checked too. Compared: aerodynamic and engine forces (body axes), their moments about the
    CG, and the angular accelerations, which check the inertia tensor and its cross product.
    JSBSim's ṗ, q̇, ṙ are relative to the rotating earth: the reference applies Euler's equation
    to the inertial rates ω_i = ω + Ω (Ω, the earth's rotation in body axes, from JSBSim's
    ``velocities/pi-rad_sec`` … minus the body rates) and adds ω × Ω; without that the
    ≈ 1e-5 rad/s² earth-rate terms alone reach 0.5 % of small components. Errors are per
    component, relative to the component or to 1 % of the vector's magnitude when the
    component is smaller than that. Measured: forces 2e-8, moments 8e-8, angular
    accelerations 1.3e-7 (the limit is 0.5 %).
    """
    rng = np.random.default_rng(20240601)
    fdm = _fdm()
    worst = {"force": 0.0, "moment": 0.0, "angacc": 0.0}
    for i in range(300):
        va = rng.uniform(70.0, 160.0)
        alpha = math.radians(rng.uniform(-10.0, 18.0))
        beta = math.radians(rng.uniform(-8.0, 8.0))
        rates = np.radians(rng.uniform(-10.0, 10.0, 3))
        cmd = {
            "fcs/aileron-cmd-norm": rng.uniform(-1, 1),
            "fcs/elevator-cmd-norm": rng.uniform(-1, 1),
            "fcs/rudder-cmd-norm": rng.uniform(-1, 1),
            "fcs/throttle-cmd-norm[0]": rng.uniform(0, 1),
            "fcs/throttle-cmd-norm[1]": rng.uniform(0, 1),
        }
        direct = i % 2 == 1  # every other state commands delta_th in radians
        dth_direct = rng.uniform(math.radians(0.5), math.radians(10.0), 2)
        vel = va * np.array(
            [math.cos(alpha) * math.cos(beta), math.sin(beta), math.sin(alpha) * math.cos(beta)]
        )
        fdm["ic/h-sl-ft"] = rng.uniform(100.0, 8000.0) * M_TO_FT
        fdm["ic/lat-geod-deg"] = rng.uniform(-60.0, 60.0)
        fdm["ic/long-gc-deg"] = rng.uniform(-180.0, 180.0)
        fdm["ic/phi-deg"] = rng.uniform(-25.0, 25.0)
        fdm["ic/theta-deg"] = rng.uniform(-15.0, 20.0)
        fdm["ic/psi-true-deg"] = rng.uniform(0.0, 360.0)
        for name, value in zip(("ic/u-fps", "ic/v-fps", "ic/w-fps"), vel * M_TO_FT, strict=True):
            fdm[name] = value
        for name, value in zip(
            ("ic/p-rad_sec", "ic/q-rad_sec", "ic/r-rad_sec"), rates, strict=True
        ):
            fdm[name] = value
        for name, value in cmd.items():
            fdm[name] = value
        fdm["fcs/throttle-cmd-rad-enable"] = 1.0 if direct else 0.0
        fdm["fcs/throttle-cmd-rad[0]"] = dth_direct[0]
        fdm["fcs/throttle-cmd-rad[1]"] = dth_direct[1]
        fdm.run_ic()

        assert float(fdm["aero/alpha-rad"]) == pytest.approx(alpha, abs=1e-9)
        assert float(fdm["aero/beta-rad"]) == pytest.approx(beta, abs=1e-9)
        throttles = (
            dth_direct
            if direct
            else [_throttle_rad(cmd[f"fcs/throttle-cmd-norm[{k}]"]) for k in (0, 1)]
        )
        controls = ref.Controls(
            aileron_rad=-math.radians(25.0) * cmd["fcs/aileron-cmd-norm"],
            tail_rad=_tail_rad(cmd["fcs/elevator-cmd-norm"]),
            rudder_rad=math.radians(30.0) * cmd["fcs/rudder-cmd-norm"],
            throttle1_rad=float(throttles[0]),
            throttle2_rad=float(throttles[1]),
        )
        rf = ref.loads(vel, rates, controls, _rho_kgm3(fdm))

        f_aero = _vector(
            fdm, ("forces/fbx-aero-lbs", "forces/fby-aero-lbs", "forces/fbz-aero-lbs"), LBF_TO_N
        )
        f_prop = _vector(
            fdm, ("forces/fbx-prop-lbs", "forces/fby-prop-lbs", "forces/fbz-prop-lbs"), LBF_TO_N
        )
        m_aero = _vector(
            fdm,
            ("moments/l-aero-lbsft", "moments/m-aero-lbsft", "moments/n-aero-lbsft"),
            LBFFT_TO_NM,
        )
        m_prop = _vector(
            fdm,
            ("moments/l-prop-lbsft", "moments/m-prop-lbsft", "moments/n-prop-lbsft"),
            LBFFT_TO_NM,
        )
        angacc = _vector(
            fdm,
            (
                "accelerations/pdot-rad_sec2",
                "accelerations/qdot-rad_sec2",
                "accelerations/rdot-rad_sec2",
            ),
            1.0,
        )
        earth_rate = (
            _vector(
                fdm,
                ("velocities/pi-rad_sec", "velocities/qi-rad_sec", "velocities/ri-rad_sec"),
                1.0,
            )
            - rates
        )
        assert np.linalg.norm(earth_rate) == pytest.approx(OMEGA_EARTH_RPS, rel=1e-6)
        rf_angacc = ref.angular_acceleration(
            rates, rf.moment_aero_nm + rf.moment_prop_nm, earth_rate
        )
        thrust = [float(fdm[f"propulsion/engine[{k}]/thrust-lbs"]) * LBF_TO_N for k in (0, 1)]
        assert thrust == pytest.approx(
            [t * ref.MASS_KG * ref.G_THRUST for t in throttles], rel=1e-9
        )

        worst["force"] = max(
            worst["force"],
            _relative_errors(f_aero, rf.force_aero_n).max(),
            _relative_errors(f_prop, rf.force_prop_n).max(),
        )
        worst["moment"] = max(
            worst["moment"],
            _relative_errors(m_aero, rf.moment_aero_nm).max(),
            _relative_errors(m_prop, rf.moment_prop_nm).max(),
        )
        worst["angacc"] = max(worst["angacc"], _relative_errors(angacc, rf_angacc).max())
    print(f"worst relative errors: {worst}")
    assert worst["force"] < 0.005
    assert worst["moment"] < 0.005
    assert worst["angacc"] < 0.005


def _trim_jsbsim(fdm: jsbsim.FGFDMExec, airspeed_mps: float, altitude_m: float) -> None:
    fdm["ic/h-sl-ft"] = altitude_m * M_TO_FT
    fdm["ic/vt-fps"] = airspeed_mps * M_TO_FT
    fdm["ic/lat-geod-deg"] = 0.0
    fdm["ic/long-gc-deg"] = 0.0
    fdm["ic/psi-true-deg"] = 0.0
    fdm["ic/gamma-deg"] = 0.0
    fdm.run_ic()
    fdm["simulation/do_simple_trim"] = 1


TRIM_POINTS = [
    (80.0, 300.0),
    (80.0, 1000.0),
    (100.0, 1000.0),
    (120.0, 3000.0),
    (150.0, 3000.0),
    (150.0, 8000.0),
]


@pytest.mark.parametrize(("airspeed_mps", "altitude_m"), TRIM_POINTS)
def test_level_trim_matches_reference(airspeed_mps: float, altitude_m: float) -> None:
    """JSBSim's straight-and-level trim agrees with the reference's in α, δ_T and δ_th.

    JSBSim's own trim (``simulation/do_simple_trim = 1``) against ``scipy.optimize.fsolve`` on
    the reference's u̇ = ẇ = q̇ = 0 with θ = α, at JSBSim's density and g_eff (module
    docstring). Measured differences: α ≤ 1.3e-4°, δ_T ≤ 6e-5°, δ_th ≤ 3e-5° (JSBSim's trim
    tolerances and the round earth's V²/r). Tolerances 0.002° in α and δ_th, 0.005° in δ_T:
    loose against that agreement, tight against a modelling slip (a 1 % error in a lift, drag
    or pitching-moment term moves the trim by ≥ 0.01°).
    """
    fdm = _fdm()
    _trim_jsbsim(fdm, airspeed_mps, altitude_m)
    jsb_alpha = float(fdm["aero/alpha-rad"])
    jsb_tail = float(fdm["fcs/elevator-pos-rad"])
    jsb_dth = float(fdm["fcs/throttle-pos-rad[0]"])
    assert float(fdm["fcs/throttle-pos-rad[1]"]) == pytest.approx(jsb_dth, abs=1e-9)
    assert float(fdm["attitude/theta-rad"]) == pytest.approx(jsb_alpha, abs=1e-6)
    rf = ref.trim_level(airspeed_mps, _rho_kgm3(fdm), _g_eff_mps2(fdm))
    d_alpha, d_tail, d_dth = (
        math.degrees(a - b)
        for a, b in ((jsb_alpha, rf.alpha_rad), (jsb_tail, rf.tail_rad), (jsb_dth, rf.throttle_rad))
    )
    print(
        f"{airspeed_mps} m/s {altitude_m} m: alpha {math.degrees(jsb_alpha):.4f} deg, "
        f"delta_T {math.degrees(jsb_tail):.4f} deg, delta_th {math.degrees(jsb_dth):.4f} deg; "
        f"differences {d_alpha:.2e} {d_tail:.2e} {d_dth:.2e} deg"
    )
    assert abs(d_alpha) < 0.002
    assert abs(d_tail) < 0.005
    assert abs(d_dth) < 0.002


def _isa_density_ratio(h_m: float) -> float:
    """ISA troposphere density relative to sea level (for the reference's altitude change)."""
    return (1.0 - 2.25577e-5 * h_m) ** 4.25588


@pytest.mark.parametrize(
    ("dt_s", "q_tol_of_peak", "theta_tol_deg"),
    [(1.0 / 120.0, 0.04, 0.05), (1.0 / 1200.0, 0.005, 0.01)],
)
def test_elevator_doublet_matches_reference_integration(
    dt_s: float, q_tol_of_peak: float, theta_tol_deg: float
) -> None:
    """A 10 s open-loop elevator doublet from trim at 80 m/s, 1000 m agrees with the reference.

    Doublet: δ_T −2° from 1 s to 2 s, +2° from 2 s to 3 s about the trim, then back to trim.
    The reference (flat earth, g_eff, density following the ISA profile scaled to JSBSim's
    density at the start) is integrated with ``solve_ivp`` (RK45, rtol 1e-10) segment by
    segment between the control switches, from JSBSim's trimmed state and controls, and
    compared every 0.1 s in pitch rate q and pitch angle θ.

    The residual is JSBSim's fixed-step integration: its Adams-Bashforth rate integrator meets
    three steps in the pitching moment and errs by about half a step's worth of q̇ at each, so
    the error is first order in the step. Measured: at 120 Hz (the harness's rate) 2.8 % of the
    2.55°/s peak q and 0.037° in θ; at 1200 Hz 0.28 % and 0.006° (of which ≈ 0.005° is the
    round earth: the local vertical turns 0.007° over the 800 m flown). Tolerances: 4 % and
    0.05° at 120 Hz, 0.5 % and 0.01° at 1200 Hz; the tenfold drop is part of the claim.
    """
    fdm = _fdm(dt_s)
    _trim_jsbsim(fdm, 80.0, 1000.0)
    trim_norm = float(fdm["fcs/pitch-trim-cmd-norm"])
    tail0 = _tail_rad(trim_norm)
    assert float(fdm["fcs/elevator-pos-rad"]) == pytest.approx(tail0, abs=1e-12)
    dth = float(fdm["fcs/throttle-pos-rad[0]"])
    step_norm = 2.0 / 25.0  # elevator-cmd-norm of 2 deg while the sum stays below zero
    assert tail0 + math.radians(2.0) < 0.0
    segments = ((0.0, 1.0, 0.0), (1.0, 2.0, -step_norm), (2.0, 3.0, step_norm), (3.0, 10.0, 0.0))

    x0 = np.array(
        [
            *(float(fdm[f"velocities/{c}-fps"]) * FT_TO_M for c in "uvw"),
            *(float(fdm[f"velocities/{c}-rad_sec"]) for c in "pqr"),
            float(fdm["attitude/phi-rad"]),
            float(fdm["attitude/theta-rad"]),
            0.0,
            float(fdm["position/h-sl-ft"]) * FT_TO_M,
        ]
    )
    rho0 = _rho_kgm3(fdm)
    g_eff = _g_eff_mps2(fdm)
    h0 = float(x0[9])

    steps_per_sample = round(0.1 / dt_s)
    jsb_q = [float(fdm["velocities/q-rad_sec"])]
    jsb_theta = [float(fdm["attitude/theta-rad"])]
    for k in range(round(10.0 / dt_s)):
        t_s = k * dt_s
        fdm["fcs/elevator-cmd-norm"] = next(n for a, b, n in segments if a - 1e-9 <= t_s < b - 1e-9)
        fdm.run()
        if (k + 1) % steps_per_sample == 0:
            jsb_q.append(float(fdm["velocities/q-rad_sec"]))
            jsb_theta.append(float(fdm["attitude/theta-rad"]))

    def rhs(controls: ref.Controls):
        def f(_t: float, x: np.ndarray) -> np.ndarray:
            rho = rho0 * _isa_density_ratio(x[9]) / _isa_density_ratio(h0)
            u, v, w = x[0:3]
            phi, theta = x[6], x[7]
            h_dot = (
                u * math.sin(theta)
                - v * math.sin(phi) * math.cos(theta)
                - w * math.cos(phi) * math.cos(theta)
            )
            return np.append(ref.derivatives(x[:9], controls, rho, g_eff), h_dot)

        return f

    ref_q = [float(x0[4])]
    ref_theta = [float(x0[7])]
    x = x0
    for t_a, t_b, norm in segments:
        controls = ref.Controls(0.0, _tail_rad(trim_norm + norm), 0.0, dth, dth)
        t_eval = np.linspace(t_a, t_b, round((t_b - t_a) / 0.1) + 1)
        sol = solve_ivp(rhs(controls), (t_a, t_b), x, t_eval=t_eval, rtol=1e-10, atol=1e-10)
        assert sol.success
        ref_q.extend(sol.y[4, 1:])
        ref_theta.extend(sol.y[7, 1:])
        x = sol.y[:, -1]

    q_err = np.abs(np.array(jsb_q) - np.array(ref_q))
    theta_err_deg = np.degrees(np.abs(np.array(jsb_theta) - np.array(ref_theta)))
    q_peak = float(np.abs(ref_q).max())
    print(
        f"doublet at {1 / dt_s:.0f} Hz: peak q {math.degrees(q_peak):.3f} deg/s, max q error "
        f"{math.degrees(q_err.max()):.4f} deg/s ({q_err.max() / q_peak:.2%}), "
        f"max theta error {theta_err_deg.max():.4f} deg"
    )
    assert math.degrees(q_peak) > 1.0  # the doublet does excite the short period
    assert q_err.max() < q_tol_of_peak * q_peak
    assert theta_err_deg.max() < theta_tol_deg
