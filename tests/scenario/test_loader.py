"""Scenario loading: shipped files are valid; bad files give FILE:LINE:COL errors."""

import json
from pathlib import Path

import pytest

from harness.catalog import scenario_files
from harness.errors import ScenarioError
from harness.scenario import load_scenario
from harness.scenario.model import Role, Scenario
from harness.scenario.position import EnuPosition, GeodeticPosition

MINIMAL = """\
schema_version: 1
name: minimal
duration_s: 10
origin: {lat_deg: 45, lon_deg: -73}
aircraft:
  - id: a
    role: ownship
    model: c172p
    initial:
      position: {lat_deg: 45.0, lon_deg: -73.0, alt_msl_m: 1000}
      heading_deg: 0
      airspeed_mps: 55
"""


def shipped() -> list[Path]:
    return scenario_files(Path(__file__).resolve().parents[2] / "scenarios")


@pytest.mark.parametrize("path", shipped(), ids=lambda p: p.stem)
def test_every_shipped_scenario_is_valid(path: Path) -> None:
    s = load_scenario(path)
    assert s.schema_version == 1
    assert s.aircraft


def test_minimal_scenario_gets_documented_defaults(write_scenario) -> None:
    s = load_scenario(write_scenario(MINIMAL))
    assert s.rates.fdm_hz == 120 and s.rates.log_hz == 20
    assert s.seed == 0
    assert s.aircraft[0].role is Role.OWNSHIP
    assert isinstance(s.aircraft[0].initial.position, GeodeticPosition)
    assert s.expect is None


def test_enu_position_is_chosen_by_its_key(write_scenario) -> None:
    text = MINIMAL.replace(
        "{lat_deg: 45.0, lon_deg: -73.0, alt_msl_m: 1000}", "{enu_m: [10, 20, 1000]}"
    )
    s = load_scenario(write_scenario(text))
    assert isinstance(s.aircraft[0].initial.position, EnuPosition)
    assert s.aircraft[0].initial.position.enu_m == (10, 20, 1000)


def _error(write_scenario, text: str) -> str:
    path = write_scenario(text)
    with pytest.raises(ScenarioError) as info:
        load_scenario(path)
    return str(info.value).replace(str(path), "FILE")


def test_unknown_key_names_file_line_column_and_valid_keys(write_scenario) -> None:
    msg = _error(
        write_scenario, MINIMAL.replace("    model: c172p\n", "    model: c172p\n    colour: red\n")
    )
    assert msg.startswith("FILE:9:5: aircraft[0].colour: unknown key 'colour'")
    assert "expected one of: id, role, model" in msg


def test_wrong_type_shows_what_was_received(write_scenario) -> None:
    msg = _error(write_scenario, MINIMAL.replace("airspeed_mps: 55", "airspeed_mps: fast"))
    assert msg.startswith("FILE:12:7: aircraft[0].initial.airspeed_mps:")
    assert "'fast'" in msg


def test_out_of_range_value_is_reported(write_scenario) -> None:
    msg = _error(write_scenario, MINIMAL.replace("heading_deg: 0", "heading_deg: 400"))
    assert (
        "FILE:11:7: aircraft[0].initial.heading_deg: Input should be less than 360 (got 400)" in msg
    )


def test_missing_field_is_reported_at_its_parent(write_scenario) -> None:
    msg = _error(write_scenario, MINIMAL.replace("duration_s: 10\n", ""))
    assert msg == "FILE:1:1: duration_s: required field is missing"


def test_every_error_is_listed(write_scenario) -> None:
    text = MINIMAL.replace("duration_s: 10", "duration_s: -1").replace(
        "heading_deg: 0", "heading_deg: -5"
    )
    lines = _error(write_scenario, text).splitlines()
    assert len(lines) == 2
    assert all(line.startswith("FILE:") for line in lines)


def test_bad_yaml_gives_line_and_column(write_scenario) -> None:
    msg = _error(write_scenario, "schema_version: 1\nname: [a, b\nduration_s: 3\n")
    assert msg.startswith("FILE:3:")
    assert "invalid YAML" in msg


def test_duplicate_key_is_an_error(write_scenario) -> None:
    msg = _error(write_scenario, MINIMAL + "duration_s: 20\n")
    assert "invalid YAML" in msg and "duplicate" in msg


def test_cross_references_are_checked(write_scenario) -> None:
    text = MINIMAL + "expect:\n  tracking:\n    ghost: {max_heading_error_deg: 1}\n"
    assert "unknown aircraft 'ghost'" in _error(write_scenario, text)


def test_missing_file_is_a_clear_error(tmp_path: Path) -> None:
    with pytest.raises(ScenarioError, match="no such scenario file"):
        load_scenario(tmp_path / "absent.yaml")


def test_json_schema_describes_the_format() -> None:
    schema = Scenario.model_json_schema()
    text = json.dumps(schema)
    assert schema["additionalProperties"] is False
    for key in ("schema_version", "duration_s", "origin", "aircraft", "expect"):
        assert key in schema["properties"]
    assert "AircraftSpec" in text and "Command" in text


def test_the_shipped_json_schema_is_current() -> None:
    shipped = Path(__file__).resolve().parents[2] / "docs" / "scenario.schema.json"
    assert json.loads(shipped.read_text()) == Scenario.model_json_schema(), (
        "docs/scenario.schema.json is stale: run `harness schema --out docs/scenario.schema.json`"
    )


def test_overrides_change_fields_and_report_bad_values(write_scenario) -> None:
    path = write_scenario(MINIMAL)
    s = load_scenario(path, ["seed=9", "aircraft.0.initial.airspeed_mps=60"])
    assert s.seed == 9 and s.aircraft[0].initial.airspeed_mps == 60
    with pytest.raises(ScenarioError, match=r"aircraft\[0\].initial.airspeed_mps"):
        load_scenario(path, ["aircraft.0.initial.airspeed_mps=fast"])
    with pytest.raises(ScenarioError, match="not an index"):
        load_scenario(path, ["aircraft.3.model=c172p"])
