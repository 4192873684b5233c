"""The JSBSim edge: trim at the initial condition, SI/ENU state, clear errors."""

import math
import socket

import numpy as np
import pytest

from harness.errors import ModelError, TrimError
from harness.world.aircraft import Aircraft, ControlCommand, InitialCondition
from harness.world.frames import EnuFrame
from harness.world.models import available_models, resolve_model

FRAME = EnuFrame(45.5, -73.6, 0.0)


def make(
    model: str = "737", alt: float = 3000.0, v: float = 150.0, hdg_deg: float = 90.0
) -> Aircraft:
    # The ENU point's altitude differs from its "up" by the curvature of the Earth.
    lat, lon, alt_msl = FRAME.to_geodetic([1000.0, 2000.0, alt])
    ic = InitialCondition(lat, lon, alt_msl, math.radians(hdg_deg), v)
    return Aircraft("test", resolve_model(model), 1 / 120, FRAME, ic)


def test_trimmed_aircraft_starts_at_its_initial_condition_in_si() -> None:
    a = make()
    s = a.state()
    assert s.pos_enu_m == pytest.approx([1000.0, 2000.0, 3000.0], abs=0.05)
    assert s.alt_msl_m == pytest.approx(3000.0, abs=0.5)
    assert s.airspeed_mps == pytest.approx(150.0, abs=0.1)
    assert math.degrees(s.heading_rad) == pytest.approx(90.0, abs=0.1)
    # Flying east, straight and level: the ENU velocity points east at the airspeed.
    assert s.vel_enu_mps == pytest.approx([150.0, 0.0, 0.0], abs=0.5)
    assert abs(s.roll_rad) < math.radians(1.0)


def test_trimmed_aircraft_stays_level_for_ten_seconds_open_loop() -> None:
    a = make()
    for _ in range(1200):
        a.step()
    s = a.state()
    assert s.t_s == pytest.approx(10.0, abs=1e-6)
    assert s.alt_msl_m == pytest.approx(3000.0, abs=10.0)
    assert s.airspeed_mps == pytest.approx(150.0, abs=1.0)
    assert s.pos_enu_m[0] == pytest.approx(1000.0 + 1500.0, abs=10.0)


def test_controls_move_the_surfaces() -> None:
    a = make()
    trim = a.trim
    a.command(
        ControlCommand(
            aileron_norm=1.0, elevator_norm=0.0, rudder_norm=0.0, throttle_norm=trim.throttle_norm
        )
    )
    for _ in range(240):
        a.step()
    s = a.state()
    assert s.roll_rad > math.radians(5.0)  # positive aileron rolls right
    assert s.controls.aileron_rad != 0.0


def test_impossible_trim_names_the_aircraft_and_condition() -> None:
    with pytest.raises(TrimError) as info:
        make("c172p", alt=3000.0, v=150.0)
    msg = str(info.value)
    assert "'test'" in msg and "'c172p'" in msg and "3000 m" in msg and "150.0 m/s" in msg


def test_unknown_model_lists_known_ones() -> None:
    with pytest.raises(ModelError) as info:
        resolve_model("no-such-plane")
    assert "no-such-plane" in str(info.value) and "737" in str(info.value)
    assert "737" in available_models() and "c172p" in available_models()


def test_stock_model_input_sockets_stay_closed() -> None:
    make("737")
    # The stock 737 declares a telnet input on port 5137; the harness must not open it.
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as probe:
        probe.settimeout(0.2)
        assert probe.connect_ex(("127.0.0.1", 5137)) != 0


def test_positions_of_two_aircraft_share_one_frame() -> None:
    a = make()
    b = make(hdg_deg=270.0)
    assert np.allclose(a.state().pos_enu_m, b.state().pos_enu_m, atol=0.5)


def test_state_read_matches_the_pymap3d_reference_within_a_millimetre() -> None:
    """The plain-float state read against pymap3d on the same JSBSim properties."""
    import pymap3d

    from harness.units import FT_TO_M

    a = make(hdg_deg=30.0)
    a.command(ControlCommand(0.3, -0.05, 0.0, 0.9))  # a climbing right turn
    o = (FRAME.lat0_deg, FRAME.lon0_deg, FRAME.alt0_m)
    for _ in range(5):
        for _ in range(240):
            a.step()
        s = a.state()
        fdm = a.fdm
        lat, lon = fdm["position/lat-geod-deg"], fdm["position/long-gc-deg"]
        alt = fdm["position/h-sl-ft"] * FT_TO_M
        ref_pos = np.array(pymap3d.geodetic2enu(lat, lon, alt, *o))
        v_local = (
            np.array(
                [
                    fdm["velocities/v-east-fps"],
                    fdm["velocities/v-north-fps"],
                    -fdm["velocities/v-down-fps"],
                ]
            )
            * FT_TO_M
        )
        ref_vel = np.array(pymap3d.uvw2enu(*pymap3d.enu2uvw(*v_local, lat, lon), o[0], o[1]))
        assert np.linalg.norm(s.pos_enu_m - ref_pos) < 1e-3
        assert np.allclose(s.vel_enu_mps, ref_vel, rtol=0.0, atol=1e-9)
        assert (s.lat_deg, s.lon_deg, s.alt_msl_m) == (lat, lon, alt)
        assert s.rates_radps.shape == (3,) and s.controls.throttle_norm == (
            fdm["fcs/throttle-pos-norm[0]"],
            fdm["fcs/throttle-pos-norm[1]"],
        )
