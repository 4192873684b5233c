"""Chapter 5's plans on the log and its figures from the log: the ``/planner`` channel decodes
with plain mcap + json, holds one message per BBO plan consistent with the run's summary, and
``harness replay`` draws every chapter 5 figure from it; the same seed logs the same plans."""

import itertools
import json
import math
from pathlib import Path
from typing import Any

import pytest
from mcap.reader import make_reader
from rich.console import Console

from harness.replay.bbo_plots import FIGURES, plot_bbo
from harness.replay.command import replay
from harness.replay.reader import read_log
from harness.run.runner import run_scenario
from harness.scenario import load_scenario

NAME = "thesis/ch5_bbo_landing.yaml"
SCENARIO = Path(__file__).resolve().parents[2] / "scenarios" / NAME
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def _planner_messages(path: Path) -> tuple[list[dict[str, Any]], list[bytes], dict[str, Any]]:
    """The /planner messages (decoded and raw) and the channel's JSON Schema."""
    with open(path, "rb") as f:
        reader = make_reader(f)
        decoded, raw, schema = [], [], {}
        for sch, channel, message in reader.iter_messages(topics=["/planner"]):
            assert channel.message_encoding == "json" and sch is not None
            assert sch.encoding == "jsonschema"
            schema = json.loads(sch.data)
            decoded.append(json.loads(message.data))
            raw.append(bytes(message.data))
    return decoded, raw, schema


@pytest.fixture
def flown(scenario_flight):
    flight = scenario_flight(NAME, log=True)
    assert flight.result.log_path is not None
    return flight


def test_one_planner_message_per_plan_consistent_with_the_summary(flown) -> None:
    messages, _, schema = _planner_messages(flown.result.log_path)
    (avoid,) = flown.result.summary.avoidance
    spec = flown.scenario.aircraft[0].pilot.planner
    path_plans = [t for p, t in avoid.phases if p == "avoid"]
    assert messages, "a BBO run logs its plans"
    assert len(messages) == avoid.details["plans"] == len(path_plans)
    assert set(schema["required"]) <= set(messages[0])
    for k, (m, t_plan) in enumerate(zip(messages, path_plans, strict=True)):
        assert (m["aircraft"], m["planner"], m["index"], m["kind"]) == ("rcam", "bbo", k, "path")
        assert math.isclose(m["t_s"], t_plan, abs_tol=1e-6)
        assert len(m["x_m"]) == len(m["alt_msl_m"]) == len(m["waypoints_enu_m"]) == spec.waypoints
        assert len(m["history_m"]) == spec.generations
        assert len(m["restart_costs_m"]) == spec.restarts
        assert (m["zone_radius_m"], m["threat_weight"]) == (spec.zone_radius_m, spec.threat_weight)
        # The path starts where the ownship was, at its altitude, and ends range_m ahead.
        assert m["waypoints_enu_m"][0] == pytest.approx(m["origin_enu_m"], abs=1e-6)
        assert m["x_m"][0] == 0.0 and m["x_m"][-1] == pytest.approx(spec.range_m)
        assert m["alt_msl_m"][0] == pytest.approx(m["start_alt_m"])
        # The best cost never rises over the generations; the plan is the best restart and
        # lies within 1 % of the (zone-only, 10 m grid) DP optimum.
        history = m["history_m"]
        assert all(b <= a + 1e-3 for a, b in itertools.pairwise(history))
        assert m["cost_m"] == pytest.approx(min(m["restart_costs_m"]))
        assert m["dp_cost_m"] is not None and abs(m["cost_m"] / m["dp_cost_m"] - 1.0) < 0.01
        # Every zone is a conflict the detector predicted, ahead of the ownship in the plane
        # (a return to the descent profile between two avoidances has none).
        for zone in m["zones"]:
            assert 0.0 < zone["centre_m"][0] < spec.range_m
            assert zone["t_cpa_s"] > m["t_s"]
            assert len(zone["conflict_enu_m"]) == 3
    # One avoidance, with its zone, per intruder.
    assert sum(1 for m in messages if m["zones"]) == 3
    # The last plan's figures are the summary's.
    assert messages[-1]["cost_m"] == pytest.approx(avoid.details["best_cost_m"])


def test_replay_writes_every_chapter5_figure(flown, tmp_path: Path) -> None:
    folder = tmp_path / "plots"
    code = replay(flown.result.log_path, folder, as_json=True, console=Console(quiet=True))
    assert code == 0
    for name in FIGURES:
        data = (folder / name).read_bytes()
        assert data.startswith(PNG_MAGIC) and len(data) > 10_000, name


def _planner_bytes(tmp: Path, name: str) -> list[bytes]:
    scenario = load_scenario(SCENARIO).model_copy(update={"duration_s": 175.0, "expect": None})
    result = run_scenario(scenario, SCENARIO.read_text(), tmp / f"{name}.mcap")
    assert result.log_path is not None
    return _planner_messages(result.log_path)[1]


def test_the_same_seed_logs_the_same_plans(tmp_path: Path) -> None:
    first = _planner_bytes(tmp_path, "a")
    assert first
    assert _planner_bytes(tmp_path, "b") == first


def test_a_planner_without_records_opens_no_planner_channel(
    scenario_flight, tmp_path: Path
) -> None:
    # The DGG planner offers no plan records: its log has no /planner channel, and replay
    # draws no chapter 5 figure.
    flight = scenario_flight("landing/rcam_sense_avoid_go_around.yaml", log=True)
    with open(flight.result.log_path, "rb") as f:
        summary = make_reader(f).get_summary()
    assert summary is not None
    assert flight.result.summary.avoidance[0].planner == "dgg"
    assert "/planner" not in {c.topic for c in summary.channels.values()}
    assert plot_bbo(read_log(flight.result.log_path), {}, tmp_path) == []
