"""Generated encounters are built backward from their closest approach: the straight-line
geometry of the scenario written has the miss and the time asked for."""

import math

import pytest

from harness.campaign.encounters import encounter_id, straight_line_geometry
from harness.campaign.generator import build_scenario, encounter_geometry
from harness.scenario import load_scenario_text

BASE = {
    "ownship.model": "rcam", "ownship.speed_mps": 150.0, "ownship.altitude_m": 3000.0,
    "ownship.heading_deg": 161.0, "intruder.model": "737", "intruder.speed_mps": 150.0,
    "intruder.speed_change_mps": 0.0, "intruder.speed_change_range_m": 14000.0,
    "intruder.speed_change_accel_mps2": 1.0, "vertical_miss_m": 0.0, "after_cpa_s": 60.0,
}  # fmt: skip


@pytest.mark.parametrize(
    ("rel_heading", "miss", "t_cpa", "v_i"),
    [(180.0, 0.0, 117.0, 150.0), (180.0, 1500.0, 100.0, 150.0), (120.0, -900.0, 90.0, 170.0),
     (270.0, 3000.0, 117.0, 130.0), (95.0, 2500.0, 60.0, 150.0)],
)  # fmt: skip
def test_the_closest_approach_is_where_and_when_it_was_asked(
    rel_heading: float, miss: float, t_cpa: float, v_i: float
) -> None:
    p = {**BASE, "relative_heading_deg": rel_heading, "horizontal_miss_m": miss,
         "time_to_cpa_s": t_cpa, "intruder.speed_mps": v_i}  # fmt: skip
    scenario = load_scenario_text(build_scenario(p, "g"), "g.yaml")
    g = straight_line_geometry(scenario)
    assert g["hmd_m"] == pytest.approx(abs(miss), abs=1e-3)
    assert g["t_cpa_s"] == pytest.approx(t_cpa, abs=1e-6)
    assert (g["relative_heading_deg"] - rel_heading) % 360.0 == pytest.approx(0.0, abs=1e-6) or (
        (g["relative_heading_deg"] - rel_heading) % 360.0 == pytest.approx(360.0, abs=1e-6)
    )
    assert scenario.duration_s == pytest.approx(t_cpa + 60.0)
    # The sign: a positive miss passes on the ownship's right.
    geo = encounter_geometry(p)
    own_end = geo["own_start_m"] + t_cpa * 150.0 * _unit(161.0)
    intr_end = geo["intruder_start_m"] + t_cpa * v_i * _unit(161.0 + rel_heading)
    rel = intr_end - own_end
    right = (math.cos(math.radians(161.0)), -math.sin(math.radians(161.0)))
    if miss:
        assert math.copysign(1.0, rel[0] * right[0] + rel[1] * right[1]) == math.copysign(1.0, miss)


def _unit(h: float):
    import numpy as np

    return np.array([math.sin(math.radians(h)), math.cos(math.radians(h))])


def test_a_speed_change_is_scripted_at_the_range_asked() -> None:
    p = {**BASE, "relative_heading_deg": 180.0, "horizontal_miss_m": 0.0,
         "time_to_cpa_s": 117.0, "intruder.speed_change_mps": 20.0}  # fmt: skip
    scenario = load_scenario_text(build_scenario(p, "g"), "g.yaml")
    (command,) = scenario.aircraft[1].pilot.commands  # type: ignore[union-attr]
    assert command.when_range.below_m == 14000.0 and command.airspeed_mps == 170.0


def test_ids_are_stable_and_differ_by_parameter() -> None:
    a = encounter_id("generator", {"params": {"x": 1.0, "y": "b"}})
    assert a == encounter_id("generator", {"params": {"y": "b", "x": 1.0}})
    assert a != encounter_id("generator", {"params": {"x": 1.5, "y": "b"}})
    assert a == "e258fe2f0335"  # pinned: ids must not change between versions


def test_a_climbing_intruder_flies_through_the_closest_approach_altitude_in_jsbsim() -> None:
    from harness.run.runner import run_scenario
    from harness.scenario.model import AutopilotSpec, Role

    p = {**BASE, "relative_heading_deg": 90.0, "horizontal_miss_m": 0.0, "time_to_cpa_s": 40.0,
         "vertical_miss_m": 0.0, "intruder.vertical_speed_mps": 5.0,
         "after_cpa_s": 5.0}  # fmt: skip
    text = build_scenario(p, "climb")
    scenario = load_scenario_text(text, "climb.yaml")
    intruder = scenario.aircraft[1]
    assert intruder.initial.position.enu_m[2] == pytest.approx(3000.0 - 5.0 * 40.0)
    assert intruder.initial.flight_path_deg == pytest.approx(math.degrees(math.atan(5 / 150)))
    own = next(a for a in scenario.aircraft if a.role == Role.OWNSHIP)
    autopilot = AutopilotSpec(type="autopilot")
    flown = scenario.model_copy(
        update={"aircraft": [own.model_copy(update={"pilot": autopilot}), intruder]}
    )
    (pair,) = run_scenario(flown, text, None).summary.pairs
    # It climbs 200 m in 40 s through the ownship's altitude as they meet: an NMAC at 40 s.
    assert pair.t_min_horizontal_s == pytest.approx(40.0, abs=1.0)
    assert pair.t_min_vertical_s == pytest.approx(40.0, abs=2.0)
    assert pair.min_horizontal_m < 100.0 and pair.nmac
