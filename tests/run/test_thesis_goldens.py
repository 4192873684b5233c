"""Golden regression of chapters 5 and 6: the BBO landing (ch5_bbo_landing), the 2-D MDP
crossing (ch6_mdp2d) and the 3-D MDP landing (ch6_mdp3d_landing), each flown as the other tests
of these scenarios fly it (the file as it is, with a log: the shared ``scenario_flight``), and
compared figure by figure with ``tests/golden/thesis.json``: the closest approach to each
intruder, the touchdown (distance from the aim point, sink rate, centreline offset), the
path-following error of chapter 6.1 (time within the thesis's bands, peaks) and the
flight-control tracking error e_tra per axis (eq. 84 as a time RMS).

The runs are deterministic, so on one machine the figures repeat exactly. Each tolerance in
the file was measured, not chosen: the scenario was flown again with the ownship's start moved
1 mm east, and the tolerance is three times how far that moved the figure (at least a floor
per kind of figure: 1 m of separation or touchdown distance, 0.01 m/s of sink, half a per cent
of time in a band, 0.005° of e_tra). A platform's numerics (libm, numpy, a JSBSim build)
perturb a run by about that much; a change of behaviour — detection, planner, smoother,
controller, models — moves the figures by far more, and is to be looked at and, if intended,
recorded by refreshing the file:

    .venv/bin/python scripts/update_thesis_goldens.py
"""

import json
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest

from harness.replay.thesis_figures import thesis_figures
from harness.scenario.model import Role

GOLDEN = Path(__file__).resolve().parents[1] / "golden" / "thesis.json"
SCENARIOS = ("ch5_bbo_landing", "ch6_mdp2d", "ch6_mdp3d_landing")


@pytest.fixture(scope="module")
def golden() -> dict[str, Any]:
    return json.loads(GOLDEN.read_text(encoding="utf-8"))


def test_the_golden_file_covers_every_scenario_and_each_kind_of_figure(
    golden: dict[str, Any],
) -> None:
    assert set(golden["scenarios"]) == set(SCENARIOS)
    kinds = {k.split(".")[0] for s in golden["scenarios"].values() for k in s["figures"]}
    assert {"min_3d_m", "landing", "path", "e_tra_deg"} <= kinds
    for name, s in golden["scenarios"].items():
        assert set(s["tolerance"]) == set(s["figures"]), name


@pytest.mark.parametrize("name", SCENARIOS)
def test_the_flight_matches_its_golden_figures(
    golden: dict[str, Any], name: str, scenario_flight: Callable[..., Any]
) -> None:
    flight = scenario_flight(f"thesis/{name}.yaml", log=True)
    assert flight.result.error is None, flight.result.error
    (own,) = (a.id for a in flight.scenario.aircraft if a.role == Role.OWNSHIP)
    figures = thesis_figures(flight.result.summary, own, flight.result.log_path)
    expected = golden["scenarios"][name]
    assert set(figures) == set(expected["figures"])
    off = {
        k: (v, expected["figures"][k], expected["tolerance"][k])
        for k, v in figures.items()
        if abs(v - expected["figures"][k]) > expected["tolerance"][k]
    }
    assert not off, f"{name}: (flown, golden, tolerance) {off}"
