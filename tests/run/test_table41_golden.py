"""Golden regression of Table 4.1: the chapter 4 encounters' closest approach with S&A.

Flies ``scenarios/thesis/ch4_s1.yaml`` … ``ch4_s4.yaml`` as ``harness table41`` does (the
file as it is, with sense and avoid, no log: the shared ``scenario_flight``, which other
tests of these scenarios read too) and compares the closest approach of the pair with the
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
    repo: Path, golden: dict, name: str, scenario_flight
) -> None:
    path = repo / "scenarios" / "thesis" / f"{name}.yaml"
    # One cell of ``harness table41``'s with-S&A column: its job loads the file and flies it
    # without a log, as this shared flight does.
    flight = scenario_flight(f"thesis/{name}.yaml")
    assert flight.result.error is None, flight.result.error
    summary = flight.result.summary.to_json()
    assert summary["stop_reason"] == "completed", summary["stop_detail"]
    (avoid,) = summary["avoidance"]
    assert avoid["plans"] > 0  # the avoidance flew
    (pair,) = summary["pairs"]
    distance_m = pair["min_3d_m"]
    expect = load_scenario(path).expect
    assert expect is not None and expect.min_separation_3d_m is not None
    assert distance_m >= expect.min_separation_3d_m  # the separation S&A must keep
    assert distance_m == pytest.approx(golden["min_3d_m"][name], abs=golden["tolerance_m"])
