"""A campaign's run task: one parse per encounter, no command-line imports in a worker."""

import subprocess
import sys

import pytest

from harness.campaign.encounters import Encounter
from harness.campaign.task import RunTask, flown_scenario, run_task
from harness.catalog import find_scenario
from harness.errors import HarnessError


def _encounter(overrides: tuple[str, ...] = ()) -> Encounter:
    path = find_scenario("encounters/head_on")
    return Encounter("e1", "scenario", path.read_text(encoding="utf-8"), path.name, overrides)


def test_each_seed_of_one_encounter_flies_its_own_seed_on_a_shared_parse() -> None:
    enc = _encounter(("duration_s=30",))
    a = flown_scenario(RunTask("c", enc, "none", None, 3))
    b = flown_scenario(RunTask("c", enc, "none", None, 4))
    assert (a.seed, b.seed) == (3, 4)
    assert a.duration_s == b.duration_s == 30.0
    assert a.aircraft == b.aircraft


def test_a_bad_encounter_fails_every_time_it_is_flown() -> None:
    enc = _encounter(("duration_s=-1",))
    for seed in (1, 2):
        with pytest.raises(HarnessError, match="duration_s"):
            flown_scenario(RunTask("c", enc, "none", None, seed))
        row = run_task(RunTask("c", enc, "none", None, seed))
        assert row["status"] == "error" and "duration_s" in row["error"]


def test_a_worker_imports_neither_the_command_line_nor_its_console() -> None:
    code = (
        "import sys, harness.campaign.task, harness.run.runner; "
        "print(sorted(m for m in ('harness.cli', 'rich', 'matplotlib') if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"
