"""Golden regression of Table 4.1: the chapter 4 encounters' closest approach with S&A.

Flies ``scenarios/thesis/ch4_s1.yaml`` … ``ch4_s4.yaml`` as ``harness table41`` does (one
:class:`~harness.run.batch.Job` each, with sense and avoid, through
:func:`~harness.run.batch.run_job`) and compares the closest approach of the pair with the
value measured when the golden file ``tests/golden/table41.json`` was written.

The runs are deterministic (same seed, same log), so on one machine the distances repeat to
the micrometre; the tolerance stored in the file (±5 m) is for numerics across platforms and
library versions (libm, numpy, JSBSim builds). The distances are smooth in such
perturbations: moving the UAV's initial position by 1 mm moved each distance by 1 mm, with
no discrete change of the manoeuvre. A change beyond ±5 m is a change of behaviour (the
detection, the planner, the smoother, the controller or the models), to be looked at and,
if intended, recorded by refreshing the file.

Independently of the golden values, every distance must keep the scenario's own bound
(``expect.min_separation_3d_m``, D_safe = 1852 m): the separation the avoidance exists for.

To refresh the golden file after an intended change, from the repository root::

    .venv/bin/python scripts/update_table41_golden.py
"""

import json
from pathlib import Path

import pytest

from harness.run.batch import Job, run_job
from harness.run.table41 import THESIS_TABLE_4_1_M
from harness.scenario import load_scenario

GOLDEN = Path(__file__).resolve().parents[1] / "golden" / "table41.json"


@pytest.fixture(scope="module")
def golden() -> dict:
    return json.loads(GOLDEN.read_text(encoding="utf-8"))


def test_the_golden_file_covers_table_4_1(golden: dict) -> None:
    assert set(golden["min_3d_m"]) == set(THESIS_TABLE_4_1_M)
    assert 0.0 < golden["tolerance_m"] <= 10.0


@pytest.mark.parametrize("name", sorted(THESIS_TABLE_4_1_M))
def test_closest_approach_with_sense_and_avoid_matches_the_golden_value(
    repo: Path, golden: dict, name: str
) -> None:
    path = repo / "scenarios" / "thesis" / f"{name}.yaml"
    result = run_job(Job(str(path)))  # one cell of ``harness table41``'s with-S&A column
    assert result.error is None and result.summary is not None, result.error
    assert result.summary["stop_reason"] == "completed", result.summary["stop_detail"]
    (avoid,) = result.summary["avoidance"]
    assert avoid["plans"] > 0  # the avoidance flew
    (pair,) = result.summary["pairs"]
    distance_m = pair["min_3d_m"]
    expect = load_scenario(path).expect
    assert expect is not None and expect.min_separation_3d_m is not None
    assert distance_m >= expect.min_separation_3d_m  # the separation S&A must keep
    assert distance_m == pytest.approx(golden["min_3d_m"][name], abs=golden["tolerance_m"])
