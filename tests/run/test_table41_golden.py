"""Golden regression of Table 4.1: the chapter 4 encounters' closest approach with S&A.

Flies ``scenarios/thesis/ch4_s1.yaml`` … ``ch4_s4.yaml`` with sense and avoid and compares
the closest approach of the pair (``pairs[0].min_3d_m`` of the summary, the number
``harness table41`` prints) with the value measured when the golden file
``tests/golden/table41.json`` was written. The flights are the shared ones of
``tests/conftest.py`` (``scenario_flight``), so any other test of these encounters reuses
them; the refresh script flies them as ``harness table41`` does (``run_jobs``), and the two
agree to the micrometre (writing a log does not change a run).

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

from harness.run.summary import StopReason
from harness.run.table41 import THESIS_TABLE_4_1_M

GOLDEN = Path(__file__).resolve().parents[1] / "golden" / "table41.json"


@pytest.fixture(scope="module")
def golden() -> dict:
    return json.loads(GOLDEN.read_text(encoding="utf-8"))


def test_the_golden_file_covers_table_4_1(golden: dict) -> None:
    assert set(golden["min_3d_m"]) == set(THESIS_TABLE_4_1_M)
    assert 0.0 < golden["tolerance_m"] <= 10.0


@pytest.mark.parametrize("name", sorted(THESIS_TABLE_4_1_M))
def test_closest_approach_with_sense_and_avoid_matches_the_golden_value(
    scenario_flight, golden: dict, name: str
) -> None:
    flight = scenario_flight(f"thesis/{name}.yaml")
    summary = flight.result.summary
    assert summary.stop_reason == StopReason.COMPLETED, summary.stop_detail
    (avoid,) = summary.avoidance
    assert avoid.plans > 0  # the avoidance flew, this is the with-S&A column
    (pair,) = summary.pairs
    expect = flight.scenario.expect
    assert expect is not None and expect.min_separation_3d_m is not None
    assert pair.min_3d_m >= expect.min_separation_3d_m  # the separation S&A must keep
    assert pair.min_3d_m == pytest.approx(golden["min_3d_m"][name], abs=golden["tolerance_m"])
