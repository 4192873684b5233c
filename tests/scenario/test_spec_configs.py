"""Runtime configurations built from scenario sections: same fields, so they cannot drift."""

import dataclasses
import math

import pytest
from pydantic import BaseModel

from harness.control.gains import EnergyGains
from harness.detect.conflicts import DetectorConfig
from harness.link.sensor import SensorConfig
from harness.metrics.control import ControlSummary, check_control
from harness.pilots.autopilot import AutopilotGains
from harness.pilots.energy import energy_gains
from harness.pilots.scripted import DEGREE_GAINS, autopilot_gains
from harness.plan.dgg import DggSpec
from harness.plan.dgg.planner import DGG_SPEC_ONLY, DggConfig
from harness.scenario.control_expect import ControlExpect
from harness.scenario.energy import EnergyGainsSpec, EnergyPilotSpec
from harness.scenario.model import Gains
from harness.scenario.sense import DetectSpec, SensorSpec
from harness.sense.station import DETECT_SPEC_ONLY, detector_config
from harness.sense.traffic import sensor_config

# Set by the pilot, not by the planner's section.
FROM_THE_PILOT = {"max_heading_rate_radps"}


def _config_fields(config: type) -> set[str]:
    return {f.name for f in dataclasses.fields(config)} - FROM_THE_PILOT


def _spec_fields(spec: type[BaseModel], renamed: dict[str, str] | None = None) -> set[str]:
    renamed = renamed or {}
    return {renamed.get(name, name) for name in spec.model_fields}


@pytest.mark.parametrize(
    ("spec", "config", "renamed", "spec_only"),
    [
        (Gains, AutopilotGains, DEGREE_GAINS, set()),
        (EnergyGainsSpec, EnergyGains, {}, set()),
        (SensorSpec, SensorConfig, {}, set()),
        (DetectSpec, DetectorConfig, {}, set(DETECT_SPEC_ONLY)),
        (DggSpec, DggConfig, {}, set(DGG_SPEC_ONLY)),
    ],
    ids=["autopilot gains", "energy gains", "sensor", "detector", "dgg planner"],
)
def test_a_scenario_section_and_its_runtime_config_have_the_same_fields(
    spec: type[BaseModel], config: type, renamed: dict[str, str], spec_only: set[str]
) -> None:
    spec_fields = _spec_fields(spec, renamed) - spec_only
    assert spec_fields == _config_fields(config), (
        f"{spec.__name__} and {config.__name__} differ: only in the spec "
        f"{sorted(spec_fields - _config_fields(config))}, only in the config "
        f"{sorted(_config_fields(config) - spec_fields)}"
    )


def test_every_autopilot_gain_set_in_a_scenario_reaches_the_autopilot() -> None:
    values = {name: 0.5 + 0.01 * i for i, name in enumerate(Gains.model_fields)}
    gains = autopilot_gains(Gains(**values))
    for name, value in values.items():
        if name in DEGREE_GAINS:
            assert getattr(gains, DEGREE_GAINS[name]) == pytest.approx(math.radians(value))
        else:
            assert getattr(gains, name) == value


def test_unset_autopilot_gains_keep_the_autopilots_defaults() -> None:
    assert autopilot_gains(Gains()) == AutopilotGains()


def test_every_energy_gain_set_in_a_scenario_reaches_the_controller() -> None:
    values = {name: 0.5 + 0.01 * i for i, name in enumerate(EnergyGainsSpec.model_fields)}
    spec = EnergyPilotSpec.model_validate({"type": "energy", "gains": values})
    assert dataclasses.asdict(energy_gains(spec)) == values
    assert energy_gains(EnergyPilotSpec.model_validate({"type": "energy"})) == EnergyGains()


def test_the_sensor_and_detector_take_every_value_of_their_sections() -> None:
    sensor = SensorSpec(
        rate_hz=2.0,
        pos_sigma_m=3.0,
        vel_sigma_mps=0.4,
        att_sigma_rad=0.02,
        latency_s=0.3,
        drop_prob=0.1,
    )
    assert dataclasses.asdict(sensor_config(sensor)) == sensor.model_dump()
    detect = DetectSpec(rate_hz=5.0, d_safe_m=900.0, p_na=0.2, lookahead_s=60.0)
    assert dataclasses.asdict(detector_config(detect)) == detect.model_dump(
        exclude=set(DETECT_SPEC_ONLY)
    )


def test_the_detectors_defaults_are_the_scenarios() -> None:
    assert detector_config(DetectSpec()) == DetectorConfig()


def test_every_control_criterion_of_a_scenario_is_checked() -> None:
    # A bound in expect.control that no check reads would pass silently.
    values = {f.name: 1.0 for f in dataclasses.fields(ControlSummary)}
    summary = ControlSummary(**{**values, "aircraft": "own", "model": "rcam", "samples": 10})
    bounds = dict.fromkeys(ControlExpect.model_fields, 0.5)
    checks = check_control([summary], {"own": ControlExpect(**bounds)})
    assert sorted(c.name for c in checks) == sorted(f"{name}[own]" for name in bounds)
    assert all(c.measured != "not measured" for c in checks)
