"""Runways and the gear against real JSBSim: a trim on a glide path, the runway frame, contacts."""

import math

import numpy as np
import pytest

from harness.scenario.runway import RunwaySpec
from harness.world.aircraft import Aircraft, InitialCondition
from harness.world.frames import EnuFrame
from harness.world.models import resolve_model
from harness.world.runway import Runway

FRAME = EnuFrame(45.5, -73.6, 100.0)


def test_rcam_trims_on_a_three_degree_glide_path_and_descends_at_its_rate() -> None:
    v = 75.0
    ic = InitialCondition(45.5, -73.6, 600.0, 0.0, v, math.radians(-3.0), 100.0)
    a = Aircraft("rcam", resolve_model("rcam"), 1 / 120, FRAME, ic)
    start = a.state()
    for _ in range(1200):  # 10 s open loop on the trim
        a.step()
    end = a.state()
    descent_mps = (start.alt_msl_m - end.alt_msl_m) / (end.t_s - start.t_s)
    assert descent_mps == pytest.approx(v * math.sin(math.radians(3.0)), abs=0.1)  # 3.93 m/s
    assert end.airspeed_mps == pytest.approx(v, abs=0.3)
    # Gliding needs less thrust than level flight at the same speed.
    level = Aircraft(
        "rcam", resolve_model("rcam"), 1 / 120, FRAME, InitialCondition(45.5, -73.6, 600.0, 0.0, v)
    )
    assert a.trim.throttle_norm < level.trim.throttle_norm


def test_an_impossible_climb_names_the_flight_path_in_the_trim_error() -> None:
    ic = InitialCondition(45.5, -73.6, 600.0, 0.0, 75.0, math.radians(15.0))
    with pytest.raises(Exception, match=r"rcam.*600 m MSL.*75\.0 m/s.*\+15\.0°"):
        Aircraft("rcam", resolve_model("rcam"), 1 / 120, FRAME, ic)


def test_gear_touches_the_terrain_at_the_runway_elevation_and_nothing_touches_in_the_air() -> None:
    air = Aircraft(
        "rcam",
        resolve_model("rcam"),
        1 / 120,
        FRAME,
        InitialCondition(45.5, -73.6, 600.0, 0.0, 80.0, 0.0, 100.0),
    )
    assert not air.contact().gear and not air.contact().structure
    assert air.gear_height_m == pytest.approx(4.0, abs=1e-6)
    # Wheels 16 m above a runway at 100 m MSL on a 3° glide path: the gear touches first.
    low = Aircraft(
        "rcam",
        resolve_model("rcam"),
        1 / 120,
        FRAME,
        InitialCondition(45.5, -73.6, 120.0, 0.0, 75.0, math.radians(-3.0), 100.0),
    )
    for _ in range(960):
        low.step()
        if low.contact().gear:
            break
    assert low.contact().gear and not low.contact().structure
    assert low.state().alt_msl_m == pytest.approx(104.0, abs=0.1)


def test_runway_frame_along_across_and_above() -> None:
    spec = RunwaySpec.model_validate(
        {
            "id": "27",
            "threshold": {"enu_m": [1000.0, 500.0, 0.0]},
            "heading_deg": 270.0,
            "elevation_m": 100.0,
            "length_m": 2000.0,
            "width_m": 40.0,
        }
    )
    rwy = Runway.from_spec(spec, FRAME)
    # 300 m west of the threshold (along the landing direction), 10 m north (right of 270°).
    p = rwy.locate(np.array([700.0, 510.0, 30.0]), 130.0)
    assert (p.along_m, p.cross_m, p.height_m) == pytest.approx((300.0, 10.0, 30.0))
    assert rwy.contains(p) and rwy.aim_point_m == 300.0
    assert not rwy.contains(rwy.locate(np.array([700.0, 530.0, 0.0]), 100.0))
    assert rwy.to_enu(300.0, 10.0) == pytest.approx((700.0, 510.0))
