"""The JSBSim Aerosonde: it trims straight and level over 15–30 m/s and holds its trim open loop."""

import itertools
import math

import jsbsim
import numpy as np
import pytest

from harness.units import FT_TO_M, LBF_TO_N, M_TO_FT, SLUG_TO_KG
from harness.world.models import new_fdm, resolve_model

DT_S = 1.0 / 120.0  # [s]
RHO_SLUGFT3_TO_KGM3 = SLUG_TO_KG / FT_TO_M**3


def _trimmed(airspeed_mps: float, altitude_m: float) -> jsbsim.FGFDMExec:
    fdm = new_fdm(resolve_model("aerosonde"), DT_S)
    fdm["ic/h-sl-ft"] = altitude_m * M_TO_FT
    fdm["ic/vt-fps"] = airspeed_mps * M_TO_FT
    fdm["ic/psi-true-deg"] = 0.0
    fdm.run_ic()
    fdm["simulation/do_simple_trim"] = 1
    return fdm


def _beard_mclain_thrust_n(airspeed_mps: float, throttle: float, rho: float) -> float:
    """Motor/propeller thrust of Beard & McLain's 2nd-edition model, written from the book."""
    d_m = 20.0 * 0.0254  # [m] propeller diameter
    kq = 60.0 / (2.0 * math.pi * 145.0)  # [V s/rad] from K_V = 145 rpm/V
    r_ohm, i0_a, v_max = 0.042, 1.5, 12 * 3.7
    c_q = (0.005230, 0.004970, -0.01664)
    c_t = (0.09357, -0.06044, -0.1079)
    a = rho * d_m**5 * c_q[0] / (2.0 * math.pi) ** 2
    b = rho * d_m**4 * c_q[1] * airspeed_mps / (2.0 * math.pi) + kq**2 / r_ohm
    c = rho * d_m**3 * c_q[2] * airspeed_mps**2 - kq * v_max * throttle / r_ohm + kq * i0_a
    omega = (-b + math.sqrt(b * b - 4.0 * a * c)) / (2.0 * a)
    j = 2.0 * math.pi * airspeed_mps / (omega * d_m)
    return rho * (omega / (2.0 * math.pi)) ** 2 * d_m**4 * (c_t[2] * j**2 + c_t[1] * j + c_t[0])


@pytest.mark.parametrize("airspeed_mps", [15.0, 20.0, 25.0, 30.0])
@pytest.mark.parametrize("altitude_m", [100.0, 1000.0])
def test_trims_level_and_holds_trim_for_60_s(airspeed_mps: float, altitude_m: float) -> None:
    """Full trim succeeds inside the surface and throttle limits; 60 s open loop stays near it.

    "Near" is: airspeed within 0.5 m/s, altitude within 5 m, pitch within 0.5°, bank within
    2° and heading within 2°. The longitudinal modes are stable and the trim is exact, so the
    run hardly moves; the bounds leave room for the slow spiral mode seen at 15 m/s (0.1° of
    bank after 60 s).
    """
    fdm = _trimmed(airspeed_mps, altitude_m)
    throttle = float(fdm["fcs/throttle-setting-norm[0]"])
    elevator = float(fdm["fcs/elevator-pos-rad"])
    assert 0.0 < throttle < 1.0
    assert abs(elevator) < math.radians(45.0)
    assert float(fdm["velocities/vt-fps"]) * FT_TO_M == pytest.approx(airspeed_mps, abs=1e-6)
    thrust_n = float(fdm["propulsion/engine[0]/thrust-lbs"]) * LBF_TO_N
    rho = float(fdm["atmosphere/rho-slugs_ft3"]) * RHO_SLUGFT3_TO_KGM3
    assert thrust_n == pytest.approx(_beard_mclain_thrust_n(airspeed_mps, throttle, rho), rel=1e-6)

    start = np.array(
        [
            float(fdm["velocities/vt-fps"]) * FT_TO_M,
            float(fdm["position/h-sl-ft"]) * FT_TO_M,
            float(fdm["attitude/theta-deg"]),
            float(fdm["attitude/phi-deg"]),
            float(fdm["attitude/psi-deg"]),
        ]
    )
    for _ in range(round(60.0 / DT_S)):
        fdm.run()
    end = np.array(
        [
            float(fdm["velocities/vt-fps"]) * FT_TO_M,
            float(fdm["position/h-sl-ft"]) * FT_TO_M,
            float(fdm["attitude/theta-deg"]),
            float(fdm["attitude/phi-deg"]),
            float(fdm["attitude/psi-deg"]),
        ]
    )
    change = end - start
    change[4] = (change[4] + 180.0) % 360.0 - 180.0
    assert np.all(np.abs(change) < np.array([0.5, 5.0, 0.5, 2.0, 2.0])), change


def test_trim_alpha_falls_with_airspeed() -> None:
    """Faster flight needs less lift coefficient: trim α decreases from 15 to 30 m/s."""
    alphas = [float(_trimmed(v, 500.0)["aero/alpha-rad"]) for v in (15.0, 20.0, 25.0, 30.0)]
    assert all(a > b for a, b in itertools.pairwise(alphas))
    assert math.degrees(alphas[0]) < 20.0  # below the stall blend's 27°
