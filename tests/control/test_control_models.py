"""The controller's model descriptions against the published RCAM, JSBSim's loads and its trim."""

import importlib
import math
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import fsolve

from harness.control.model import FlightCondition, Surfaces, isa_density
from harness.control.models import model_for
from harness.control.rcam import RcamModel
from harness.errors import ModelError
from harness.units import FT_TO_M, LBF_TO_N, SLUG_TO_KG
from harness.world.aircraft import Aircraft, InitialCondition
from harness.world.frames import EnuFrame
from harness.world.models import new_fdm, resolve_model

# The independent GARTEUR implementation the JSBSim RCAM is checked against (tests/aircraft).
_AIRCRAFT_TESTS = str(Path(__file__).resolve().parents[1] / "aircraft")
if _AIRCRAFT_TESTS not in sys.path:
    sys.path.insert(0, _AIRCRAFT_TESTS)
ref = importlib.import_module("rcam_reference")

LBFFT_TO_NM = LBF_TO_N * FT_TO_M
RHO_SLUGFT3_TO_KGM3 = SLUG_TO_KG / FT_TO_M**3
OMEGA_EARTH_RPS = 7.292115e-5  # [rad/s] WGS-84 earth rotation rate
R_EQUATOR_M = 6378137.0  # [m] WGS-84 equatorial radius
R_GEOPOTENTIAL_M = 6356766.0  # [m] the standard atmosphere's earth radius


def _random_condition(rng: np.random.Generator) -> tuple[FlightCondition, Surfaces]:
    """A state and controls inside the RCAM's envelope and limits (rcam.md)."""
    p, q, r = np.radians(rng.uniform(-8.0, 8.0, 3))
    cond = FlightCondition(
        airspeed_mps=rng.uniform(60.0, 160.0),
        alpha_rad=math.radians(rng.uniform(-8.0, 18.0)),  # both sides of the 14.5° break
        beta_rad=math.radians(rng.uniform(-8.0, 8.0)),
        rates_radps=(float(p), float(q), float(r)),
        density_kgm3=rng.uniform(0.7, 1.225),
    )
    u = Surfaces(
        elevator_rad=math.radians(rng.uniform(-25.0, 10.0)),
        aileron_rad=math.radians(rng.uniform(-25.0, 25.0)),
        rudder_rad=math.radians(rng.uniform(-30.0, 30.0)),
        throttle=math.radians(rng.uniform(0.5, 10.0)),
    )
    return cond, u


def test_rcam_loads_are_the_published_models_at_random_states() -> None:
    """RcamModel's forces and moments equal an independent GARTEUR implementation's.

    ``tests/aircraft/rcam_reference.py`` is written from the report's equations
    (shared/reference/rcam.md) with its own geometry, vectors and cross products; the
    description must agree with it everywhere in the envelope, stall polynomial included,
    to rounding (both evaluate the same closed forms in double precision).
    """
    rng = np.random.default_rng(20240612)
    model = RcamModel()
    for _ in range(300):
        c, u = _random_condition(rng)
        a, b, v = c.alpha_rad, c.beta_rad, c.airspeed_mps
        vel = v * np.array([math.cos(a) * math.cos(b), math.sin(b), math.sin(a) * math.cos(b)])
        controls = ref.Controls(u.aileron_rad, u.elevator_rad, u.rudder_rad, u.throttle, u.throttle)
        loads = ref.loads(vel, np.array(c.rates_radps), controls, c.density_kgm3)
        force, moment = model.forces_moments(c, u)
        f_ref = loads.force_aero_n + loads.force_prop_n
        m_ref = loads.moment_aero_nm + loads.moment_prop_nm
        np.testing.assert_allclose(force, f_ref, rtol=1e-9, atol=1e-9 * np.linalg.norm(f_ref))
        np.testing.assert_allclose(moment, m_ref, rtol=1e-9, atol=1e-9 * np.linalg.norm(m_ref))


def test_rcam_terms_reproduce_the_thesis_constants_where_they_are_right() -> None:
    """At the report's ρ = 1.225 kg/m³, α = β = 0 and zero rates, the terms the controller
    derives are the numbers the thesis prints in eqs. (3)-(10) and (57); the thrust arm is the
    published engine position's, 2.56 m, not the thesis's 1.9 m (eq. 5's 37.278 = 2·g·1.9)."""
    v = 80.0
    c = FlightCondition(v, 0.0, 0.0, (0.0, 0.0, 0.0), 1.225)
    m = RcamModel()
    pitch, lateral = m.moment_terms(c)
    assert pitch.elevator_nm_per_rad / v**2 == pytest.approx(-2925.47, rel=1e-5)  # M_θ,δe
    assert pitch.damping_nms_per_rad / v == pytest.approx(94317.23, rel=1e-5)  # eq. (9)
    assert m.drag_n(c, 0.0) / v**2 == pytest.approx(25.47, rel=1e-3)  # D_r of eq. (57)
    b = np.array(lateral.control_nm_per_rad) / v**2
    assert b[0, 0] == pytest.approx(-630.63, rel=1e-5)  # M_φ,δa at θ = ψ = 0
    assert b[1, 1] == pytest.approx(-634.41378, rel=1e-5)  # M_ψ,δr's yaw part
    # The engines' pitching moment per newton, from the reference implementation's engines.
    dth = 0.05  # [rad] each engine
    loads = ref.loads(np.array([v, 0.0, 0.0]), np.zeros(3), ref.Controls(0, 0, 0, dth, dth), 1.225)
    assert pitch.thrust_arm_m == pytest.approx(
        loads.moment_prop_nm[1] / loads.force_prop_n[0], rel=1e-9
    )
    assert pitch.thrust_arm_m == pytest.approx(2.56, abs=1e-9)
    assert m.throttle_for_thrust(float(loads.force_prop_n[0]), c) == pytest.approx(dth)


@pytest.mark.parametrize(
    ("name", "v", "h", "commands"),
    [
        ("rcam", 80.0, 1000.0, (0.1, 0.1, -0.1)),
        ("rcam", 140.0, 4000.0, (-0.3, -0.4, 0.2)),
        ("aerosonde", 20.0, 500.0, (0.1, 0.1, -0.1)),
        ("aerosonde", 27.0, 1200.0, (-0.2, -0.3, 0.3)),
    ],
)
def test_model_forces_and_moments_match_jsbsim(
    name: str, v: float, h: float, commands: tuple[float, float, float]
) -> None:
    """After surfaces are kicked and the rates, sideslip and surfaces have moved away from
    zero, the description's loads at JSBSim's state are JSBSim's own (to 0.1 %)."""
    frame = EnuFrame(45.5, -73.6, 0.0)
    ac = Aircraft(
        "a", resolve_model(name), 1 / 120, frame, InitialCondition(45.5, -73.6, h, 0.0, v)
    )
    f = ac.fdm
    f["fcs/elevator-cmd-norm"], f["fcs/aileron-cmd-norm"], f["fcs/rudder-cmd-norm"] = commands
    for _ in range(30):
        f.run()
    s = ac.state()
    assert abs(s.beta_rad) > 1e-4 and min(abs(float(x)) for x in s.rates_radps) > 1e-4
    model = model_for(name)
    rho = float(f["atmosphere/rho-slugs_ft3"]) * RHO_SLUGFT3_TO_KGM3
    p, q, r = (float(x) for x in s.rates_radps)
    cond = FlightCondition(s.airspeed_mps, s.alpha_rad, s.beta_rad, (p, q, r), rho)
    if name == "rcam":
        u = Surfaces(s.controls.elevator_rad, s.controls.aileron_rad, s.controls.rudder_rad,
                     f["fcs/throttle-pos-rad[0]"])  # fmt: skip
    else:
        u = Surfaces(s.controls.elevator_rad, -s.controls.aileron_rad, s.controls.rudder_rad,
                     f["fcs/throttle-setting-norm[0]"])  # fmt: skip
    force, moment = model.forces_moments(cond, u)
    f_jsb = np.array([f[f"forces/fb{a}-aero-lbs"] + f[f"forces/fb{a}-prop-lbs"] for a in "xyz"])
    f_jsb *= LBF_TO_N
    m_jsb = np.array([f[f"moments/{a}-total-lbsft"] for a in "lmn"]) * LBFFT_TO_NM
    assert np.max(np.abs(np.array(force) - f_jsb)) < 1e-3 * np.max(np.abs(f_jsb))
    assert np.max(np.abs(np.array(moment) - m_jsb)) < 1e-3 * np.max(np.abs(m_jsb))


@pytest.mark.parametrize(
    ("name", "v", "h", "guess"),
    [
        ("rcam", 80.0, 1000.0, (0.05, -0.1, 0.08)),
        ("rcam", 120.0, 3000.0, (0.05, -0.1, 0.08)),
        ("aerosonde", 20.0, 500.0, (0.05, -0.1, 0.8)),
        ("aerosonde", 28.0, 1500.0, (0.05, -0.1, 0.8)),
    ],
)
def test_the_models_level_trim_is_jsbsims_trim(
    name: str, v: float, h: float, guess: tuple[float, float, float]
) -> None:
    """Solving the description for straight and level flight gives JSBSim's trim.

    Level, wings level, zero rates: θ = α and the body-axis balance
    F_x − W sin α = 0, F_z + W cos α = 0, M_y = 0 in (α, δe, throttle). JSBSim trims on a
    rotating WGS-84 earth; on the equator heading north the Coriolis force of the velocity is
    zero and the centrifugal acceleration is vertical, so W = m (g − Ω²r) exactly (g: JSBSim's
    gravitation at the aircraft). Measured agreement: 1e-4° in α and δe, 1e-6 in throttle;
    the bounds (0.01°, 0.02°, 0.1 %) leave room for JSBSim's trim tolerances only.
    """
    ac = Aircraft(
        "a", resolve_model(name), 1 / 120, EnuFrame(0.0, 0.0, 0.0),
        InitialCondition(0.0, 0.0, h, 0.0, v),
    )  # fmt: skip
    f = ac.fdm
    model = model_for(name)
    rho = float(f["atmosphere/rho-slugs_ft3"]) * RHO_SLUGFT3_TO_KGM3
    r_m = R_EQUATOR_M + float(f["position/h-sl-ft"]) * FT_TO_M
    g = float(f["accelerations/gravity-ft_sec2"]) * FT_TO_M - OMEGA_EARTH_RPS**2 * r_m
    vt = float(f["velocities/vt-fps"]) * FT_TO_M
    weight_n = model.mass_kg * g

    def residual(z: np.ndarray) -> list[float]:
        alpha, elevator, throttle = (float(x) for x in z)
        cond = FlightCondition(vt, alpha, 0.0, (0.0, 0.0, 0.0), rho)
        force, moment = model.forces_moments(cond, Surfaces(elevator, 0.0, 0.0, throttle))
        return [
            (force[0] - weight_n * math.sin(alpha)) / weight_n,
            (force[2] + weight_n * math.cos(alpha)) / weight_n,
            moment[1] / (weight_n * 5.0),
        ]

    sol, _, ier, msg = fsolve(residual, np.array(guess), full_output=True, xtol=1e-12)
    assert ier == 1, msg
    alpha, elevator, throttle = (float(x) for x in sol)
    s = ac.state()
    jsb_throttle = (
        f["fcs/throttle-pos-rad[0]"] if name == "rcam" else f["fcs/throttle-setting-norm[0]"]
    )
    assert math.degrees(alpha - s.alpha_rad) == pytest.approx(0.0, abs=0.01)
    assert math.degrees(s.pitch_rad - s.alpha_rad) == pytest.approx(0.0, abs=1e-6)  # level
    assert math.degrees(elevator - s.controls.elevator_rad) == pytest.approx(0.0, abs=0.02)
    assert throttle == pytest.approx(float(jsb_throttle), rel=1e-3)
    assert abs(s.controls.aileron_rad) < 1e-9 and abs(s.controls.rudder_rad) < 1e-9


def test_aerosonde_throttle_inverts_its_thrust_model() -> None:
    m = model_for("aerosonde")
    c = FlightCondition(20.0, 0.1, 0.0, (0.0, 0.0, 0.0), 1.16)
    for throttle in (0.6, 0.75, 0.9):  # below ≈ 0.53 the thrust is floored at 0 N at 20 m/s
        thrust = m.thrust_n(throttle, c)
        assert thrust > 0.0
        assert m.throttle_for_thrust(thrust, c) == pytest.approx(throttle, rel=1e-6)
    assert m.thrust_n(m.throttle_for_thrust(0.0, c), c) == pytest.approx(0.0, abs=1e-6)


def test_a_model_without_a_description_is_an_error_naming_the_described_ones() -> None:
    with pytest.raises(ModelError, match="aerosonde, rcam"):
        model_for("c172x")


@pytest.mark.parametrize("alt_m", [0.0, 500.0, 1000.0, 3000.0, 6000.0, 10000.0])
def test_isa_density_is_jsbsims_standard_atmosphere(alt_m: float) -> None:
    """JSBSim's density at a geometric altitude is the ISA's at the geopotential altitude
    R h / (R + h). The controller passes the altitude itself: ≈ 2e-5 (h / 1 km)² off, 0.06 % at
    6 km and 0.2 % at 10 km."""
    fdm = new_fdm(resolve_model("rcam"), 1 / 120)
    fdm["ic/h-sl-ft"] = alt_m / FT_TO_M
    fdm["ic/vt-kts"] = 150.0
    fdm.run_ic()
    rho_jsb = float(fdm["atmosphere/rho-slugs_ft3"]) * RHO_SLUGFT3_TO_KGM3
    h_gp = R_GEOPOTENTIAL_M * alt_m / (R_GEOPOTENTIAL_M + alt_m)
    assert isa_density(h_gp) == pytest.approx(rho_jsb, rel=1e-5)
    assert isa_density(alt_m) == pytest.approx(rho_jsb, rel=1e-5 + 2.5e-5 * (alt_m / 1000.0) ** 2)
