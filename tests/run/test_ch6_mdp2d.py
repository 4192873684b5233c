"""Chapter 6.1 end to end: the grid-MDP planner takes the Aerosonde around three intruders to
its goal within the aircraft's limits; without it they come inside d_safe; the layout is the
MDP core's; replay draws Figs. 6.3–6.7 and measures the path following as the run did."""

import io
import math
from pathlib import Path

import numpy as np
import pytest
from rich.console import Console

from harness.metrics.expect import check_expectations
from harness.metrics.path_tracking import summarise_errors
from harness.plan.mdp import LAYOUT_2D, thesis_2d_problem
from harness.plan.mdp.spec import MdpSpec
from harness.replay.command import replay
from harness.replay.mdp_plots import path_errors
from harness.replay.reader import read_log
from harness.run.runner import run_scenario
from harness.scenario import load_scenario
from harness.scenario.model import Role, without_avoidance

NAME = "thesis/ch6_mdp2d.yaml"
SCENARIO = Path(__file__).resolve().parents[2] / "scenarios" / NAME


@pytest.fixture
def flown(scenario_flight):
    flight = scenario_flight(NAME, log=True)
    assert flight.result.log_path is not None
    return flight.scenario, flight.result.summary, flight.result.log_path


def test_the_scenario_meets_its_expect_block(flown) -> None:
    scenario, summary, _ = flown
    assert scenario.expect is not None
    failed = [
        f"{c.name}: {c.measured}"
        for c in check_expectations(summary, scenario.expect, scenario.detect.d_safe_m)
        if not c.passed
    ]
    assert failed == []
    assert all(p.min_3d_m >= scenario.detect.d_safe_m for p in summary.pairs)
    (goal,) = summary.goals
    assert goal.reached_s is not None
    (avoid,) = summary.avoidance
    assert avoid.planner == "mdp"
    phases = [p for p, _ in avoid.phases]
    assert phases[0] == "avoid" and "cruise" in phases


def test_without_the_planner_an_intruder_comes_inside_d_safe() -> None:
    scenario = without_avoidance(load_scenario(SCENARIO))
    scenario = scenario.model_copy(update={"duration_s": 40.0, "expect": None})
    summary = run_scenario(scenario, "", None).summary
    assert min(p.min_3d_m for p in summary.pairs) < scenario.detect.d_safe_m


def test_the_layout_is_the_mdp_cores() -> None:
    """Grid, start and goal are thesis_2d_problem()'s, and each intruder flies through its
    predicted conflict point of LAYOUT_2D when the ownship would reach it on its straight
    route."""
    scenario = load_scenario(SCENARIO)
    own = next(a for a in scenario.aircraft if a.role == Role.OWNSHIP)
    spec = own.pilot.planner  # type: ignore[union-attr]
    assert isinstance(spec, MdpSpec)
    problem = thesis_2d_problem()
    assert tuple(spec.cells) == problem.shape
    assert (spec.cell_m, spec.cell_m) == tuple(problem.cell_m)
    assert np.allclose(np.asarray(spec.area_origin_enu_m) + spec.cell_m / 2, problem.origin_m)
    assert np.allclose(spec.goal_enu_m, LAYOUT_2D.goal_m)
    start = np.asarray(own.initial.position.enu_m[:2])  # type: ignore[union-attr]
    assert np.allclose(start, LAYOUT_2D.start_m)
    v_own = own.initial.airspeed_mps
    course = math.radians(own.initial.heading_deg)
    u = np.array([math.sin(course), math.cos(course)])
    assert np.allclose(u, (LAYOUT_2D.goal_m - start) / np.hypot(*(LAYOUT_2D.goal_m - start)))
    intruders = [a for a in scenario.aircraft if a.role == Role.INTRUDER]
    assert len(intruders) == len(LAYOUT_2D.intruders_m) == 3
    for a, point in zip(intruders, LAYOUT_2D.intruders_m, strict=True):
        t = float((point - start) @ u) / v_own  # the ownship abeam the point [s]
        h = math.radians(a.initial.heading_deg)
        p0 = np.asarray(a.initial.position.enu_m[:2])  # type: ignore[union-attr]
        at = p0 + a.initial.airspeed_mps * t * np.array([math.sin(h), math.cos(h)])
        assert np.hypot(*(at - point)) < 1.0, a.id


def test_replay_draws_the_figures_and_measures_the_path_following_as_the_run(
    flown, tmp_path: Path
) -> None:
    _, summary, log_path = flown
    out = io.StringIO()
    assert replay(log_path, tmp_path, False, Console(file=out, width=200)) == 0
    text = out.getvalue()
    assert "path following" in text and "89 %" in text  # ours beside the thesis's
    for fig in ("fig6-3-grid", "fig6-4-path", "fig6-5-x-error", "fig6-6-y-error",
                "fig6-7-accumulated"):  # fmt: skip
        png = tmp_path / f"ch6_mdp2d-{fig}.png"
        assert png.stat().st_size > 10_000, fig
    # The run's own measure (every sense-and-avoid tick) and the one from the log (every
    # log tick: the same 10 Hz ticks) agree.
    (online,) = summary.path_tracking
    t, desired, flown_en = path_errors(read_log(log_path), "uav")
    offline = summarise_errors("uav", t, flown_en - desired)
    assert offline.samples == pytest.approx(online.samples, abs=2)
    assert offline.x_peak_m == pytest.approx(online.x_peak_m, rel=0.05)
    assert offline.y_within_fraction == pytest.approx(online.y_within_fraction, abs=0.02)
