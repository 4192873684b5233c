"""The bands planner flown in JSBSim (chapter 4's head-on, scenario 1): without avoidance the
RCAM loses DO-365 well clear with the 737; with the bands it keeps it, with no NMAC, and is
handed back to its route in one return decision; and its section's errors are located."""

import math
import re
import subprocess
import sys
from pathlib import Path

import pytest

from harness.run.runner import RunResult, run_scenario
from harness.scenario import load_scenario_text
from harness.scenario.model import without_avoidance

REPO = Path(__file__).resolve().parents[3]
DGG_SECTION = "planner: {type: dgg, detection_range_m: 14000, margin: 1.05}"


def ch4_s1(planner: str, duration_s: float = 240.0) -> str:
    """Scenario 1 of chapter 4 with another planner section, flown ``duration_s`` [s] (the
    return to the route ends at about 233 s)."""
    text = (REPO / "scenarios" / "thesis" / "ch4_s1.yaml").read_text(encoding="utf-8")
    assert DGG_SECTION in text
    text = text.replace(DGG_SECTION, f"planner: {planner}")
    return re.sub(r"^duration_s: .*$", f"duration_s: {duration_s:g}", text, flags=re.M)


@pytest.fixture(scope="module")
def flights() -> dict[str, RunResult]:
    text = ch4_s1("{type: bands}")
    scenario = load_scenario_text(text)
    return {
        "none": run_scenario(without_avoidance(scenario), text, None),
        "bands": run_scenario(scenario, text, None),
    }


def test_without_avoidance_well_clear_is_lost(flights: dict[str, RunResult]) -> None:
    (pair,) = flights["none"].summary.pairs
    assert pair.lowc and pair.time_lowc_s > 5.0
    assert pair.min_3d_m < 200.0  # on a collision course


def test_the_bands_keep_well_clear_with_no_nmac(flights: dict[str, RunResult]) -> None:
    result = flights["bands"]
    assert result.error is None
    (pair,) = result.summary.pairs
    assert not pair.lowc and not pair.nmac
    assert pair.min_horizontal_m > 1222.0  # beyond the corrective DMOD, 0.66 NM


def test_the_return_hands_back_to_the_route_as_one_decision(
    flights: dict[str, RunResult],
) -> None:
    summary = flights["bands"].summary
    (route,) = summary.route
    assert abs(route.final_cross_track_m) < 100.0
    assert abs(math.degrees(route.final_heading_error_rad)) < 3.0
    (avoid,) = summary.avoidance
    assert avoid.planner == "bands"
    # One avoidance, one return, back to cruise: the intercept's re-aims are revisions.
    assert [p for p, _ in avoid.phases] == ["avoid", "return", "cruise"]
    assert avoid.plans == 3 and avoid.revisions > 5
    assert avoid.details["hand_backs"] == 1.0
    t_avoid, t_return, t_cruise = (t for _, t in avoid.phases)
    assert t_avoid < t_return < t_cruise < 240.0
    assert math.isfinite(avoid.first_turn_deg or math.nan)


def test_a_negative_lookahead_is_one_located_error(tmp_path: Path) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text(ch4_s1("{type: bands, lookahead_s: -1}"), encoding="utf-8")
    proc = subprocess.run(
        [sys.executable, "-m", "harness", "validate", str(path)],
        capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, proc.stderr
    line = lines[0]
    row = next(i for i, t in enumerate(path.read_text().splitlines(), 1) if "lookahead_s" in t)
    assert line.startswith(f"{path}:{row}:")
    assert "aircraft[0].pilot.planner.lookahead_s" in line
    assert "-1" in line and "greater than 0" in line
    assert "pydantic" not in line.lower() and "http" not in line and "Traceback" not in line


def test_the_docs_tell_this_flight(flights: dict[str, RunResult]) -> None:
    # docs/bands.md §4 and §7 quote this flight: its phases, plans, re-aims, turn and CPA.
    doc = (REPO / "docs" / "bands.md").read_text(encoding="utf-8")
    summary = flights["bands"].summary
    (avoid,) = summary.avoidance
    (pair,) = summary.pairs
    phases = ", ".join(f"{p} {t:.1f}" for p, t in avoid.phases)
    assert f"`{phases}`" in doc
    assert f"`{avoid.plans} (+{avoid.revisions} re-aimed)`" in doc
    assert f"{avoid.revisions} re-aims between" in doc
    assert f"turns {avoid.first_turn_deg:.0f}° right at {avoid.phases[0][1]:.1f} s" in doc
    assert f"keeps {pair.min_3d_m:.0f} m at the" in doc
