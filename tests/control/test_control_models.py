"""The controller's model descriptions: the thesis's printed constants and JSBSim's moments."""

import math

import numpy as np
import pytest

from harness.control.model import FlightCondition, Surfaces, isa_density
from harness.control.models import model_for
from harness.control.rcam import MASS_KG, RcamModel
from harness.errors import ModelError
from harness.world.aircraft import Aircraft, InitialCondition
from harness.world.frames import EnuFrame
from harness.world.models import resolve_model

LBF_N = 4.4482216152605
LBFFT_NM = 1.3558179483314


def test_rcam_terms_reproduce_the_thesis_constants_where_they_are_right() -> None:
    # At the report's ρ = 1.225 kg/m³ and α = β = 0, rates zero: eqs. (3)-(10)'s numbers.
    v = 80.0
    c = FlightCondition(v, 0.0, 0.0, (0.0, 0.0, 0.0), 1.225)
    m = RcamModel()
    pitch, lateral = m.moment_terms(c)
    assert pitch.elevator_nm_per_rad / v**2 == pytest.approx(-2925.47, rel=1e-5)  # M_θ,δe
    assert pitch.damping_nms_per_rad / v == pytest.approx(94317.23, rel=1e-5)  # eq. (9)
    assert m.drag_n(c, 0.0) / v**2 == pytest.approx(25.47, rel=1e-3)  # D_r of eq. (57)
    b = lateral.control_nm_per_rad / v**2
    assert b[0, 0] == pytest.approx(-630.63, rel=1e-5)  # M_φ,δa at θ = ψ = 0
    assert b[1, 1] == pytest.approx(-634.41378, rel=1e-5)  # M_ψ,δr's yaw part
    # corrections: the engines' arm about the CG is 2.56 m, not eq. (5)'s 1.9 m (37.278 m)
    assert pitch.thrust_arm_m * 2 * 9.81 == pytest.approx(50.2272, rel=1e-4)
    assert pytest.approx(2 * 9.81 * 1.9, rel=1e-4) == 37.278
    assert m.throttle_for_thrust(19.62 * MASS_KG, c) == pytest.approx(1.0)  # eq. (57)'s 19.62


@pytest.mark.parametrize(("name", "v", "h"), [("rcam", 80.0, 1000.0), ("aerosonde", 20.0, 500.0)])
def test_model_forces_and_moments_match_jsbsim(name: str, v: float, h: float) -> None:
    frame = EnuFrame(45.5, -73.6, 0.0)
    ac = Aircraft(
        "a", resolve_model(name), 1 / 120, frame, InitialCondition(45.5, -73.6, h, 0.0, v)
    )
    f = ac.fdm
    f["fcs/elevator-cmd-norm"] = 0.1
    f["fcs/aileron-cmd-norm"] = 0.1
    f["fcs/rudder-cmd-norm"] = -0.1
    for _ in range(30):  # rates, sideslip and surfaces away from zero
        f.run()
    s = ac.state()
    model = model_for(name)
    rho = isa_density(s.alt_msl_m)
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
    m_jsb = np.array([f[f"moments/{a}-total-lbsft"] for a in "lmn"]) * LBFFT_NM
    scale_f, scale_m = np.max(np.abs(f_jsb * LBF_N)), np.max(np.abs(m_jsb))
    assert np.max(np.abs(np.array(force) - f_jsb * LBF_N)) < 1e-3 * scale_f
    assert np.max(np.abs(np.array(moment) - m_jsb)) < 1e-3 * scale_m


def test_aerosonde_throttle_inverts_its_thrust_model() -> None:
    m = model_for("aerosonde")
    c = FlightCondition(20.0, 0.1, 0.0, (0.0, 0.0, 0.0), 1.16)
    for throttle in (0.6, 0.75, 0.9):  # below ≈ 0.53 the thrust is floored at 0 N at 20 m/s
        thrust = m.thrust_n(throttle, c)
        assert m.throttle_for_thrust(thrust, c) == pytest.approx(throttle, rel=1e-6)
    assert m.thrust_n(m.throttle_for_thrust(0.0, c), c) == pytest.approx(0.0, abs=1e-6)


def test_a_model_without_a_description_is_an_error_naming_the_described_ones() -> None:
    with pytest.raises(ModelError, match="aerosonde, rcam"):
        model_for("c172x")


def test_isa_density_is_jsbsims_standard_atmosphere() -> None:
    assert isa_density(0.0) == pytest.approx(1.225)
    assert isa_density(1000.0) == pytest.approx(1.11164, rel=1e-4)
    assert math.isfinite(isa_density(20000.0))
