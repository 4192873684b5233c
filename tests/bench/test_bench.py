"""``harness bench``: one table of the speed targets, and the same rows as JSON."""

import json
import subprocess
import sys
from pathlib import Path

import harness.compiled as compiled
from harness.bench.table import BenchRow, table_rows
from harness.plan.mdp.problems import FIRST_REPLAN_3D

EXPECTED_KEYS = {
    "ch4_log_rtf",
    "ch4_nolog_rtf",
    "ch4_bare_rtf",
    "ch4_bare_us",
    "ch4_ratio",
    "head_on_bare_rtf",
    "head_on_bare_us",
    "head_on_ratio",
    "cpa_kernel_ms",
    "cpa_compact_ms",
    "cpa_reference_ms",
    "cpa_large_kernel_ms",
    "cpa_large_compact_ms",
    "startup_imports_s",
    "startup_model_load_s",
    "startup_trim_s",
    "startup_run_setup_s",
    "campaign_task_s",
    "ch4_run_only_rtf",
    "ch4_vs_run_only",
    "head_on_run_only_rtf",
    "head_on_vs_run_only",
    "ch4_fdm_in_loop_us",
    "ch4_fdm_in_loop_vs_alone",
    "head_on_fdm_in_loop_us",
    "head_on_fdm_in_loop_vs_alone",
    "ch4_process_rtf",
    "ch4_process_nolog_rtf",
    "startup_process_s",
    "help_s",
    "scenarios_s",
    "mdp3d_solve_s",
    "mdp3d_solve_first_s",
    "encounter_samples_per_s",
}


def test_bench_json_has_every_target_with_its_ratio_and_verdict(
    write_scenario, short_head_on, tmp_path: Path
) -> None:
    tiny = str(write_scenario(short_head_on(duration=3)))
    proc = subprocess.run(
        [sys.executable, "-m", "harness", "bench", "--json", "--ch4", tiny, "--head-on", tiny,
         "--cpa-n", "40", "--cpa-large-n", "60", "--no-campaign"],
        capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    report = json.loads(proc.stdout)
    assert report["machine"]["cpus"] >= 1 and len(report["machine"]["load_average_1_5_15"]) == 3
    # Which compiled per-tick steps the figures were measured with.
    assert report["machine"]["compiled_steps"] == compiled.statuses()
    rows = {r["key"]: r for r in report["rows"]}
    assert set(rows) == EXPECTED_KEYS
    for row in rows.values():
        assert row["measured"] > 0.0, row
        if row["target"] is None:
            assert row["ratio"] is None and row["passed"] is None
        else:
            assert row["ratio"] == row["measured"] / row["target"]
            assert isinstance(row["passed"], bool)
    assert rows["ch4_log_rtf"]["target"] == 150.0 and rows["ch4_log_rtf"]["at_least"]
    assert rows["ch4_nolog_rtf"]["target"] == 200.0
    assert rows["ch4_ratio"]["target"] == 4.0 and not rows["ch4_ratio"]["at_least"]
    assert rows["head_on_ratio"]["target"] == 1.5
    assert rows["cpa_kernel_ms"]["target"] == 5.0
    assert rows["ch4_process_rtf"]["target"] == 100.0 and rows["ch4_process_rtf"]["at_least"]
    assert rows["ch4_vs_run_only"]["target"] == 3.0 and rows["head_on_vs_run_only"]["target"] == 1.5
    assert rows["startup_process_s"]["target"] == 0.4 and rows["mdp3d_solve_s"]["target"] == 0.3
    # A scenario other than the shipped ones has no recorded baseline to stand beside.
    assert rows["ch4_log_rtf"]["baseline"] == "" and rows["head_on_ratio"]["baseline"] == ""


def test_table_cells_say_aim_baseline_ratio_and_verdict() -> None:
    rows = [
        BenchRow("a", "loop with log", "x real time", 120.0, 150.0, True, "40×"),
        BenchRow("b", "all-pairs", "ms", 2.5, 5.0, False, "45–50 ms"),
        BenchRow("c", "imports", "s", 1.25),
    ]
    assert table_rows(rows) == [
        ("loop with log", "≥ 150×", "40×", "120×", "0.80", "FAIL"),
        ("all-pairs", "≤ 5.00 ms", "45–50 ms", "2.50 ms", "0.50", "pass"),
        ("imports", "reported", "", "1.250 s", "", ""),
    ]


def test_table_options_with_a_scenario_are_a_clean_error(write_scenario, short_head_on) -> None:
    tiny = str(write_scenario(short_head_on(duration=3)))
    for args, needle in (
        (["bench", tiny, "--json"], "--json: options of the table"),
        (["bench", "--cpa-n", "1"], "--cpa-n: expected at least 2 aircraft, got 1"),
        (["bench", "mdp2d", "--record-problem"], "--record-problem: an option of harness bench"),
    ):
        proc = subprocess.run(
            [sys.executable, "-m", "harness", *args], capture_output=True, text=True, timeout=120
        )
        assert proc.returncode == 2 and "Traceback" not in proc.stderr, proc.stderr
        lines = proc.stderr.strip().splitlines()
        assert len(lines) == 1 and needle in lines[0], proc.stderr


def test_record_problem_writes_the_shipped_first_replan(tmp_path) -> None:
    """``harness bench mdp3d --record-problem OUT`` flies the §6.2 scenario to its first
    replan and writes the record ``thesis_3d_problem()`` reads: the same, byte for byte."""
    out = tmp_path / "first.json"
    proc = subprocess.run(
        [sys.executable, "-m", "harness", "bench", "mdp3d", "--record-problem", str(out)],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert proc.returncode == 0, proc.stderr
    assert "first replan at t = " in proc.stdout
    assert out.read_text(encoding="utf-8") == FIRST_REPLAN_3D.read_text(encoding="utf-8")
