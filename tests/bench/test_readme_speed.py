"""The README's speed table is the recorded ``harness bench --json`` output
(docs/results/bench.json) rendered by harness.bench.readme: no figure in it is typed by hand."""

import json
from pathlib import Path

import pytest

from harness.bench.readme import BEGIN, END, rendered_readme, speed_table

ROOT = Path(__file__).parents[2]
BENCH = ROOT / "docs" / "results" / "bench.json"

# Every target of the speed issues, as harness bench names its rows.
TARGETS = {
    "ch4_process_rtf", "ch4_process_nolog_rtf", "startup_process_s", "help_s", "scenarios_s",
    "ch4_vs_run_only", "head_on_vs_run_only", "campaign_vs_run_only", "mdp3d_solve_s",
    "ch4_log_rtf", "ch4_nolog_rtf", "ch4_ratio", "head_on_ratio", "cpa_kernel_ms",
}  # fmt: skip


def test_the_readme_shows_the_recorded_bench_table() -> None:
    data = json.loads(BENCH.read_text(encoding="utf-8"))
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    assert speed_table(data) in readme, "run python -m harness.bench.readme"
    assert rendered_readme(readme, data) == readme


def test_the_recorded_table_has_every_target_with_its_verdict() -> None:
    data = json.loads(BENCH.read_text(encoding="utf-8"))
    rows = {r["key"]: r for r in data["rows"]}
    assert set(rows) >= TARGETS
    for key in TARGETS:
        assert rows[key]["target"] is not None and rows[key]["passed"] in (True, False), key
    table = speed_table(data)
    assert table.startswith(BEGIN) and table.endswith(END)
    assert data["machine"]["date_utc"] in table
    # The rows a user times with `time` come first.
    first = table.splitlines()[5]
    assert first.startswith("| harness run ch4_s1 (process, with log)"), first


def test_a_readme_without_the_block_is_refused() -> None:
    with pytest.raises(ValueError, match="speed-table"):
        rendered_readme("# no table here\n", {"machine": {}, "rows": []})
