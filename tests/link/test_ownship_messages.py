"""Ownship telemetry and COLLISION messages carry the right fields in the right units."""

import math

import numpy as np
import pytest
from pymavlink.dialects.v20 import common as mavlink

from harness.detect.conflicts import Detector, ThreatLevel
from harness.link.ownship import CollisionAction, OwnshipEncoder
from harness.tracks.track import Track
from harness.world.state import AircraftState, Controls


def parse(data):
    msgs = mavlink.MAVLink(None).parse_buffer(data)
    assert msgs is not None and len(msgs) == 1
    return msgs[0]


OWN = AircraftState(
    t_s=12.345,
    pos_enu_m=np.array([0.0, 0.0, 964.0]),
    vel_enu_mps=np.array([30.0, 40.0, -2.0]),
    lat_deg=45.4712345,
    lon_deg=-73.7412345,
    alt_msl_m=1000.0,
    roll_rad=0.2,
    pitch_rad=-0.05,
    heading_rad=math.radians(350.0),
    rates_radps=np.array([0.01, -0.02, 0.03]),
    airspeed_mps=50.0,
    alpha_rad=0.05,
    beta_rad=0.0,
    controls=Controls(0.0, 0.0, 0.0, (0.6,)),
)


def test_heartbeat():
    hb = parse(OwnshipEncoder(system_id=7).heartbeat())
    assert hb.get_type() == "HEARTBEAT" and hb.get_srcSystem() == 7
    assert hb.type == mavlink.MAV_TYPE_FIXED_WING and hb.autopilot == mavlink.MAV_AUTOPILOT_GENERIC
    assert hb.system_status == mavlink.MAV_STATE_ACTIVE


def test_global_position_int_is_ned_cm_and_cdeg():
    m = parse(OwnshipEncoder(home_alt_m=36.0).global_position_int(OWN))
    assert m.time_boot_ms == 12345
    assert m.lat == 454712345 and m.lon == -737412345
    assert m.alt == 1_000_000 and m.relative_alt == 964_000
    assert (m.vx, m.vy, m.vz) == (4000, 3000, 200)  # north, east, down
    assert m.hdg == 35000


def test_attitude_yaw_wrapped():
    m = parse(OwnshipEncoder().attitude(OWN))
    assert m.roll == pytest.approx(0.2) and m.pitch == pytest.approx(-0.05)
    assert m.yaw == pytest.approx(math.radians(-10.0), abs=1e-6)
    assert (m.rollspeed, m.pitchspeed, m.yawspeed) == pytest.approx((0.01, -0.02, 0.03))


def test_collision_from_a_conflict():
    tr = Track(
        icao=0xABCDEF,
        callsign="X",
        t_s=OWN.t_s,
        pos_enu_m=np.array([30.0 * 20 + 400, 40.0 * 20, 964.0 - 40 - 50.0]),
        vel_enu_mps=np.array([0.0, 0.0, 0.0]),
        cov=np.diag([25.0] * 3 + [1.0] * 3),
        last_update_s=OWN.t_s,
        n_updates=5,
    )
    conflict = Detector().detect(OWN, [tr]).most_serious()
    assert conflict is not None and conflict.threat_level is ThreatLevel.HIGH
    m = parse(OwnshipEncoder().collision(conflict, CollisionAction.MOVE_HORIZONTALLY))
    assert m.get_type() == "COLLISION"
    assert m.src == mavlink.MAV_COLLISION_SRC_ADSB and m.id == 0xABCDEF
    assert m.action == mavlink.MAV_COLLISION_ACTION_MOVE_HORIZONTALLY
    assert m.threat_level == mavlink.MAV_COLLISION_THREAT_LEVEL_HIGH
    assert m.time_to_minimum_delta == pytest.approx(conflict.tau_s, rel=1e-6)
    assert m.horizontal_minimum_delta == pytest.approx(conflict.horizontal_miss_m, rel=1e-6)
    assert m.altitude_minimum_delta == pytest.approx(conflict.vertical_miss_m, rel=1e-6)
    assert m.altitude_minimum_delta >= 0.0
