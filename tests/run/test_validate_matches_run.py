"""``harness validate`` rejects what ``harness run`` rejects, with the same FILE:LINE:COL line,
and a run that fails before its loop leaves nothing in its ``--out`` folder."""

import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]

TEMPLATE = """\
schema_version: 1
name: broken
duration_s: 5
@rates
origin: {lat_deg: 45.5, lon_deg: -73.6, alt_m: 0}
aircraft:
  - id: own
    role: ownship
    model: rcam
    initial: {position: {enu_m: [0, 0, 1000]}, heading_deg: 0, airspeed_mps: 80}
@own
  - id: intr
    role: intruder
    model: "737"
    initial: {position: {enu_m: [0, 5000, 1000]}, heading_deg: 180, airspeed_mps: 150}
@intr
@tail
"""

LINK = "link: {ground_station: null}"
SENSE = "    pilot: {type: sense_and_avoid, controller: energy}"


def scenario(rates: str = "", own: str = "", intr: str = "", tail: str = "") -> str:
    text = TEMPLATE
    for key, value in (("@rates", rates), ("@own", own), ("@intr", intr), ("@tail", tail)):
        text = text.replace(key, value)
    return "\n".join(line for line in text.splitlines() if line) + "\n"


# (case, text, text on the offending line, field the error names)
BROKEN = [
    (
        "pilot_hz_does_not_divide_fdm_hz",
        scenario(rates="rates: {fdm_hz: 120, pilot_hz: 50}"),
        "pilot_hz",
        "rates.pilot_hz",
    ),
    (
        "log_hz_does_not_divide_fdm_hz",
        scenario(rates="rates: {log_hz: 7}"),
        "log_hz",
        "rates.log_hz",
    ),
    (
        "energy_control_hz_above_the_default_pilot_hz",
        scenario(own="    pilot: {type: energy, control_hz: 60}"),
        "control_hz",
        "aircraft[0].pilot.control_hz",
    ),
    (
        "energy_control_hz_does_not_divide_pilot_hz",
        scenario(rates="rates: {pilot_hz: 60}", own="    pilot: {type: energy, control_hz: 45}"),
        "control_hz",
        "aircraft[0].pilot.control_hz",
    ),
    (
        "sense_and_avoid_energy_default_control_hz_above_pilot_hz",
        scenario(own=SENSE, tail=LINK),
        "controller",
        "aircraft[0].pilot.controller",
    ),
    (
        "sense_and_avoid_energy_section_control_hz",
        scenario(
            rates="rates: {pilot_hz: 60}",
            own="    pilot:\n      type: sense_and_avoid\n      controller: energy\n"
            "      energy: {type: energy, control_hz: 40}",
            tail=LINK,
        ),
        "control_hz",
        "aircraft[0].pilot.energy.control_hz",
    ),
    (
        "detect_rate_does_not_divide_fdm_hz",
        scenario(tail=LINK + "\ndetect: {rate_hz: 7}"),
        "rate_hz",
        "detect.rate_hz",
    ),
    (
        "sensor_rate_above_detect_rate",
        scenario(tail="link: {sensor: {rate_hz: 20}}"),
        "rate_hz",
        "link.sensor.rate_hz",
    ),
    (
        "sensor_rate_does_not_divide_detect_rate",
        scenario(tail="link: {sensor: {rate_hz: 3}}"),
        "rate_hz",
        "link.sensor.rate_hz",
    ),
    (
        "telemetry_rate_does_not_divide_detect_rate",
        scenario(tail="link: {telemetry_hz: 4}"),
        "telemetry_hz",
        "link.telemetry_hz",
    ),
    (
        "detect_rate_below_the_heartbeat",
        scenario(tail="link: {telemetry_hz: 0.5, sensor: {rate_hz: 0.5}}\ndetect: {rate_hz: 0.5}"),
        "rate_hz",
        "detect.rate_hz",
    ),
    (
        "expect_control_unknown_id",
        scenario(
            own="    pilot: {type: energy}",
            rates="rates: {pilot_hz: 60}",
            tail="expect:\n  control:\n    ghost: {max_roll_deg: 20}",
        ),
        "ghost",
        "expect.control.ghost",
    ),
    (
        "expect_control_on_a_pilot_without_a_flight_controller",
        scenario(tail="expect:\n  control:\n    intr: {max_roll_deg: 20}"),
        "intr: {max_roll_deg",
        "expect.control.intr",
    ),
    (
        "expect_tracking_unknown_id",
        scenario(tail="expect:\n  tracking:\n    ghost: {max_heading_error_deg: 1}"),
        "ghost",
        "expect.tracking.ghost",
    ),
    (
        "duplicate_written_icao",
        scenario(own="    icao: 0xABC123", intr="    icao: 0xabc123"),
        "icao: 0xabc123",
        "aircraft[1].icao",
    ),
    (
        "sense_and_avoid_on_an_intruder",
        scenario(intr="    pilot: {type: sense_and_avoid}", tail=LINK),
        "type: sense_and_avoid",
        "aircraft[1].pilot.type",
    ),
    (
        "when_range_names_an_unknown_aircraft",
        scenario(
            own="    pilot:\n      commands:\n"
            "        - {when_range: {aircraft: ghost, below_m: 3000}, heading_deg: 90}"
        ),
        "aircraft: ghost",
        "aircraft[0].pilot.commands[0].when_range.aircraft",
    ),
    (
        "repeated_aircraft_id",
        scenario(intr="").replace("- id: intr", "- id: own"),
        "- id: own",
        "aircraft[1].id",
    ),
    (
        "expect_detection_without_a_link",
        scenario(tail="expect:\n  detection: {all_conflicts_alerted: true}"),
        "detection",
        "expect.detection",
    ),
    (
        "nan_in_a_position",
        scenario().replace("enu_m: [0, 0, 1000]", "enu_m: [0, .nan, 1000]"),
        ".nan",
        "aircraft[0].initial.position.enu_m[1]",
    ),
    (
        "infinite_airspeed",
        scenario().replace("airspeed_mps: 80", "airspeed_mps: .inf"),
        "airspeed_mps: .inf",
        "aircraft[0].initial.airspeed_mps",
    ),
    (
        "a_number_beyond_double",
        scenario().replace("lat_deg: 45.5", "lat_deg: 1e309"),
        "lat_deg",
        "origin.lat_deg",
    ),
    (
        "a_boolean_duration",
        scenario().replace("duration_s: 5", "duration_s: true"),
        "duration_s",
        "duration_s",
    ),
    (
        "a_path_as_model",
        scenario().replace("model: rcam", "model: ../../etc/passwd"),
        "model: ../../etc",
        "aircraft[0].model",
    ),
    (
        "an_unknown_model",
        scenario().replace("model: rcam", "model: rcam2"),
        "model: rcam2",
        "aircraft[0].model",
    ),
    (
        "absurd_sensor_noise",
        scenario(tail="link: {sensor: {pos_sigma_m: 1e300}}"),
        "pos_sigma_m: 1e300",
        "link.sensor.pos_sigma_m",
    ),
    (
        "unresolvable_ground_station",
        scenario(tail="link: {ground_station: {host: no-such-host.invalid, port: 14550}}"),
        "host: no-such",
        "link.ground_station.host",
    ),
]


def harness(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "harness", *args],
        capture_output=True,
        text=True,
        cwd=REPO,
        timeout=300,
    )


def position(text: str, needle: str) -> str:
    """``LINE:COL`` (1-based) of the last line holding ``needle``, at the needle's key."""
    lines = text.splitlines()
    n = max(i for i, line in enumerate(lines) if needle in line)
    key = needle.split(":")[0].lstrip("- ").strip()
    return f"{n + 1}:{lines[n].index(key, lines[n].index(needle)) + 1}"


def test_every_shipped_scenario_validates() -> None:
    files = sorted(str(p.relative_to(REPO)) for p in (REPO / "scenarios").rglob("*.yaml"))
    # Campaign files among them validate as campaigns.
    assert len(files) >= 18
    proc = harness("validate", *files)
    assert proc.returncode == 0, proc.stderr
    assert proc.stderr == ""
    assert proc.stdout.splitlines() == [f"{f}: ok" for f in files]


@pytest.mark.parametrize(("case", "text", "needle", "field"), BROKEN, ids=[b[0] for b in BROKEN])
def test_a_broken_scenario_fails_validate_and_run_alike(
    tmp_path: Path, case: str, text: str, needle: str, field: str
) -> None:
    path = tmp_path / f"{case}.yaml"
    path.write_text(text, encoding="utf-8")
    expected = f"{path}:{position(text, needle)}: {field}: "

    val = harness("validate", str(path))
    assert val.returncode == 2, val.stdout + val.stderr
    assert "Traceback" not in val.stderr
    (line,) = val.stderr.strip().splitlines()
    assert line.startswith(expected), line
    assert val.stdout == ""

    out = tmp_path / "out"
    run = harness("run", str(path), "--out", str(out))
    assert run.returncode == 2, run.stdout + run.stderr
    assert run.stderr.strip().splitlines() == [f"harness: {line}"]
    assert not out.exists()  # nothing written, not even the folder


def test_a_run_that_fails_to_start_leaves_no_folder_behind(tmp_path: Path) -> None:
    # Valid on paper, but the ownship starts underground: JSBSim cannot trim it.
    text = scenario().replace("enu_m: [0, 0, 1000]", "enu_m: [0, 0, -500]")
    path = tmp_path / "underground.yaml"
    path.write_text(text, encoding="utf-8")
    assert harness("validate", str(path)).returncode == 0
    out = tmp_path / "logs" / "deeper"
    run = harness("run", str(path), "--out", str(out))
    assert run.returncode == 2, run.stdout + run.stderr
    assert "ground" in run.stderr and "Traceback" not in run.stderr
    assert not (tmp_path / "logs").exists()
