"""The runways: section and the landing expectations: defaults and FILE:LINE:COL errors."""

import subprocess
import sys

import pytest

from harness.errors import ScenarioError
from harness.scenario import load_scenario

BASE = """\
schema_version: 1
name: rwy
duration_s: 10
origin: {{lat_deg: 45.5, lon_deg: -73.6, alt_m: 100}}
runways:
  - id: "09"
    threshold: {{enu_m: [0, 0, 0]}}
    heading_deg: 90
    elevation_m: {elevation}
    length_m: {length}
    width_m: 45
aircraft:
  - id: own
    role: ownship
    model: rcam
    initial: {{position: {{enu_m: [-5000, 0, 400]}}, heading_deg: 90, airspeed_mps: 75,
              flight_path_deg: {gamma}}}
    pilot: {{type: energy, control_hz: 20, approach: {{runway: "{approach}"}}}}
expect:
  landed: true
  touchdown: {{runway: "{expect}", max_sink_rate_mps: 2}}
"""


def text(
    elevation: float = 100, length: float = 3000, gamma: float = -3, approach: str = "09",
    expect: str = "09",
) -> str:  # fmt: skip
    return BASE.format(
        elevation=elevation, length=length, gamma=gamma, approach=approach, expect=expect
    )


def test_a_runway_scenario_gets_its_defaults(write_scenario) -> None:
    s = load_scenario(write_scenario(text()))
    rwy = s.runways[0]
    assert rwy.aim_point_m == 300.0 and rwy.crash_sink_rate_mps == 3.0
    assert s.aircraft[0].initial.flight_path_deg == -3.0
    assert s.expect is not None and s.expect.landed is True


@pytest.mark.parametrize(
    ("kwargs", "line", "needle"),
    [
        ({"length": -10}, 10, "runways[0].length_m: Input should be greater than 0"),
        ({"gamma": -30}, 17, "flight_path_deg: Input should be greater than or equal to -15"),
        ({"elevation": 130}, 1, "elevation_m = 130"),
        ({"approach": "27"}, 1, "approach runway '27' is not in runways"),
        ({"expect": "27"}, 1, "expect.touchdown.runway '27' is not in runways"),
    ],
)
def test_a_bad_runway_section_names_file_line_and_column(
    write_scenario, kwargs: dict[str, object], line: int, needle: str
) -> None:
    path = write_scenario(text(**kwargs))  # type: ignore[arg-type]
    with pytest.raises(ScenarioError) as err:
        load_scenario(path)
    assert f"{path}:{line}:" in str(err.value)
    assert needle in str(err.value)


def test_validate_exits_2_on_a_bad_runway(write_scenario) -> None:
    path = write_scenario(text(length=-10))
    proc = subprocess.run(
        [sys.executable, "-m", "harness", "validate", str(path)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 2
    assert f"{path}:10:" in proc.stderr and "length_m" in proc.stderr
    assert "Traceback" not in proc.stderr


def test_expecting_a_landing_needs_runways(write_scenario) -> None:
    no_runways = text().replace('approach: {runway: "09"}', "").replace("runways:", "unused:")
    lines = no_runways.splitlines()
    start = lines.index("unused:")
    del lines[start : start + 7]
    body = "\n".join(lines).replace('  touchdown: {runway: "09", max_sink_rate_mps: 2}\n', "")
    with pytest.raises(ScenarioError, match=r"expect\.landed and expect\.touchdown need a runways"):
        load_scenario(write_scenario(body + "\n"))
