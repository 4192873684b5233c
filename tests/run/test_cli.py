"""The command line as a user runs it: exit codes, one-line errors, files left behind."""

import json
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest


def harness(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "harness", *args],
        capture_output=True,
        text=True,
        cwd=cwd,
        timeout=300,
    )


def assert_clean_error(proc: subprocess.CompletedProcess[str], *needles: str) -> None:
    assert proc.returncode == 2, proc.stderr
    assert "Traceback" not in proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, proc.stderr
    for n in needles:
        assert n in lines[0]


def test_run_prints_summary_and_writes_a_log(write_scenario, short_head_on, tmp_path: Path) -> None:
    path = write_scenario(short_head_on(duration=25))
    out = tmp_path / "logs"
    proc = harness("run", str(path), "--out", str(out), "--seed", "3")
    assert proc.returncode == 0, proc.stderr
    assert "own – intr" in proc.stdout and "min 3-D" in proc.stdout
    logs = list(out.glob("short_head_on-*.mcap"))
    assert len(logs) == 1 and not list(out.glob("*.part"))
    rep = harness("replay", str(logs[0]), "--json")
    assert rep.returncode == 0, rep.stderr
    summary = json.loads(rep.stdout)
    assert summary["seed"] == 3
    (pair,) = summary["pairs"]
    assert pair["min_3d_m"] == pytest.approx(200.0, abs=20.0)
    assert pair["nmac"] is False


def test_replay_writes_plots(head_on_flight, tmp_path: Path) -> None:
    log = head_on_flight.result.log_path  # a finished log, shared with the log tests
    proc = harness("replay", str(log), "--plots", str(tmp_path / "plots"))
    assert proc.returncode == 0, proc.stderr
    pngs = sorted(p.name for p in (tmp_path / "plots").glob("*.png"))
    assert pngs == [
        "short_head_on-altitude.png",
        "short_head_on-separation.png",
        "short_head_on-tracks.png",
    ]
    for p in (tmp_path / "plots").glob("*.png"):
        assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and p.stat().st_size > 10_000


def test_check_fails_when_expectations_fail(write_scenario, short_head_on, tmp_path: Path) -> None:
    path = write_scenario(short_head_on(duration=25, min_sep=1000))
    proc = harness("run", str(path), "--out", str(tmp_path), "--check")
    assert proc.returncode == 1
    assert "FAIL" in proc.stdout and ">= 1000 m" in proc.stdout


def test_missing_scenario_file(tmp_path: Path) -> None:
    assert_clean_error(
        harness("run", str(tmp_path / "nope.yaml")), "nope.yaml", "no such scenario file"
    )


def test_bad_yaml(write_scenario) -> None:
    path = write_scenario("schema_version: 1\nname: [oops\n")
    assert_clean_error(harness("run", str(path)), str(path), "invalid YAML")


def test_unknown_model_and_nothing_left_behind(
    write_scenario, short_head_on, tmp_path: Path
) -> None:
    path = write_scenario(short_head_on().replace('model: "737"', "model: boeing999", 1))
    out = tmp_path / "logs"
    assert_clean_error(
        harness("run", str(path), "--out", str(out)), "unknown aircraft model 'boeing999'"
    )
    assert not out.exists() or not any(out.iterdir())


def test_impossible_initial_condition(write_scenario, short_head_on, tmp_path: Path) -> None:
    text = short_head_on().replace('model: "737"', "model: c172p", 1)
    path = write_scenario(text)
    proc = harness("run", str(path), "--out", str(tmp_path / "logs"))
    assert_clean_error(proc, "aircraft 'own'", "cannot be trimmed", "150.0 m/s")
    where, _, rest = proc.stderr.partition(": aircraft[0].initial:")
    assert rest and where.startswith(f"harness: {path}:")  # FILE:LINE:COL of its initial:
    assert where.rsplit(":", 2)[1].isdigit()
    assert not (tmp_path / "logs").exists() or not any((tmp_path / "logs").iterdir())


def test_unwritable_log_path(write_scenario, short_head_on, tmp_path: Path) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    proc = harness("run", str(write_scenario(short_head_on())), "--out", str(blocker / "logs"))
    assert_clean_error(proc, "cannot write the log", str(blocker))
    proc = harness("run", str(write_scenario(short_head_on())), "--out", str(blocker / "x.mcap"))
    assert_clean_error(proc, f"{blocker} is a file, not a folder")  # not "File exists"


def test_out_is_checked_before_the_run(write_scenario, short_head_on, tmp_path: Path) -> None:
    path = str(write_scenario(short_head_on(duration=5)))
    folder_named_like_a_log = tmp_path / "looks.mcap"
    folder_named_like_a_log.mkdir()
    proc = harness("run", path, "--out", str(folder_named_like_a_log))
    assert_clean_error(proc, "is a folder, expected a FILE.mcap")
    assert_clean_error(harness("run", path, "--out", ""), "--out: got an empty path")
    log = tmp_path / "run.mcap"
    assert harness("run", path, "--out", str(log)).returncode == 0
    before = log.read_bytes()
    assert_clean_error(harness("run", path, "--out", str(log), "--seed", "9"), "--force")
    assert log.read_bytes() == before  # the existing log is untouched
    assert harness("run", path, "--out", str(log), "--seed", "9", "--force").returncode == 0
    assert log.read_bytes() != before
    assert_clean_error(harness("run", path, "--seed", str(2**64)), "--seed", "2**63 - 1")


def test_validate_reports_each_bad_file(write_scenario, repo: Path) -> None:
    good = repo / "scenarios" / "encounters" / "head_on.yaml"
    bad = write_scenario("schema_version: 2\n", "bad.yaml")
    proc = harness("validate", str(good), str(bad))
    assert proc.returncode == 2
    assert f"{good}: ok" in proc.stdout
    assert f"{bad}:1:" in proc.stderr and "Traceback" not in proc.stderr


def test_schema_is_exported(tmp_path: Path) -> None:
    out = tmp_path / "schema.json"
    assert harness("schema", "--out", str(out)).returncode == 0
    schema = json.loads(out.read_text())
    assert schema["title"] == "Scenario" and "aircraft" in schema["properties"]


def test_regress_runs_expectations_and_writes_junit(
    write_scenario, short_head_on, tmp_path: Path
) -> None:
    folder = tmp_path / "suite"
    folder.mkdir()
    (folder / "pass.yaml").write_text(short_head_on(duration=25, min_sep=100))
    (folder / "fail.yaml").write_text(
        short_head_on(duration=25, min_sep=5000).replace("name: short_head_on", "name: too_strict")
    )
    (folder / "no_expect.yaml").write_text(
        short_head_on().split("expect:")[0].replace("name: short_head_on", "name: plain")
    )
    junit = tmp_path / "junit.xml"
    proc = harness("regress", str(folder), "--junit", str(junit), "--out", str(tmp_path / "logs"))
    assert proc.returncode == 1, proc.stderr
    assert "1 passed, 1 failed" in proc.stdout
    suite = ET.parse(junit).getroot().find("testsuite")
    assert suite is not None
    assert suite.get("tests") == "2" and suite.get("failures") == "1"
    failing = [c.get("name") for c in suite.iter("testcase") if c.find("failure") is not None]
    assert failing == ["too_strict"]


def test_bench_prints_the_ratio(write_scenario, short_head_on) -> None:
    proc = harness("bench", str(write_scenario(short_head_on(duration=5))))
    assert proc.returncode == 0, proc.stderr
    assert "bare JSBSim stepping" in proc.stdout and "ratio harness / bare" in proc.stdout


def test_set_overrides_a_field_and_sweep_reports_the_distribution(
    write_scenario, short_head_on, tmp_path: Path
) -> None:
    path = write_scenario(short_head_on(duration=25, min_sep=100))
    log = tmp_path / "x.mcap"
    run = harness(
        "run",
        str(path),
        "--out",
        str(log),
        "--set",
        "aircraft.1.initial.enu_m=[0,0,0]",
        "--set",
        "seed=4",
    )
    assert_clean_error(run, "aircraft[1].initial.enu_m: unknown key 'enu_m'")
    run = harness("run", str(path), "--out", str(log), "--set", "seed=4")
    assert run.returncode == 0, run.stderr
    assert json.loads(harness("replay", str(log), "--json").stdout)["seed"] == 4
    plot = tmp_path / "sweep.png"
    sweep = harness(
        "sweep",
        str(path),
        "--seeds",
        "3",
        "--set",
        "aircraft.1.initial.position.enu_m=[400,3000,3000]",
        "--plot",
        str(plot),
    )
    assert sweep.returncode == 0, sweep.stderr
    row = next(line for line in sweep.stdout.splitlines() if "own – intr" in line)
    cells = [c.strip() for c in row.split("│") if c.strip()]
    # scenario, pair, runs, min, median, max, expect met, errors
    assert cells[2] == "3" and cells[6] == "3/3" and cells[7] == "0"
    # The override moved the intruder 400 m east: the closest approach is about 400 m.
    assert 350 < float(cells[3]) <= float(cells[5]) < 450
    assert plot.read_bytes()[:4] == b"\x89PNG"


def test_compare_puts_two_runs_side_by_side(head_on_flight, tmp_path: Path) -> None:
    log = str(head_on_flight.result.log_path)
    proc = harness("compare", log, log)
    assert proc.returncode == 0, proc.stderr
    assert "closest approach per pair" in proc.stdout and "+0" in proc.stdout
    assert_clean_error(harness("compare", log, str(tmp_path / "missing.mcap")), "no such log")


def test_sweep_fails_when_a_seed_fails_its_expect_block(write_scenario, short_head_on) -> None:
    # The closest approach is about 200 m: an expect block asking for 1000 m fails every seed.
    path = write_scenario(short_head_on(duration=25, min_sep=1000))
    sweep = harness("sweep", str(path), "--seeds", "2", "--jobs", "1")
    assert sweep.returncode == 1, sweep.stderr
    row = next(line for line in sweep.stdout.splitlines() if "own – intr" in line)
    cells = [c.strip() for c in row.split("│") if c.strip()]
    assert cells[2] == "2" and cells[6] == "0/2" and cells[7] == "0"
    # Each failing seed names the checks it missed.
    assert "seed 1: min_separation_3d_m[own-intr]" in sweep.stdout.replace("\n", "")


def test_a_log_that_cannot_be_written_mid_run_is_one_line_after_the_summary(
    tmp_path: Path,
) -> None:
    import resource
    import signal

    def small_files() -> None:  # a full disk, as the run sees it: writes past 200 kB fail
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (200_000, 200_000))

    log = tmp_path / "run.mcap"
    proc = subprocess.run(
        [sys.executable, "-m", "harness", "run", "ch4_s1", "--out", str(log)],
        capture_output=True, text=True, timeout=600, preexec_fn=small_files,
    )  # fmt: skip
    assert proc.returncode == 2, proc.stderr
    assert "Traceback" not in proc.stderr and len(proc.stderr.strip().splitlines()) == 1
    assert "the log could not be written" in proc.stderr and "harness recover" in proc.stderr
    assert "verdict: completed at 260.0 s" in proc.stdout  # the run went on to its end
    part = log.with_name(log.name + ".part")
    assert not log.exists() and part.is_file() and str(part) in proc.stderr
