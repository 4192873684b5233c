"""docs/planning-bbo.md quotes `harness bench bbo` as it was measured: its table is the one
docs/results/bbo_bench.json gives, the aims it states hold there, and what it says of the
gaps in metres holds."""

import json
from pathlib import Path
from typing import Any

from harness.bench.bbo import bbo_block
from harness.campaign.results_doc import stale

DOCS = Path(__file__).resolve().parents[2] / "docs"


def _bench() -> dict[str, Any]:
    return json.loads((DOCS / "results" / "bbo_bench.json").read_text(encoding="utf-8"))


def test_the_page_holds_the_measured_table() -> None:
    page = (DOCS / "planning-bbo.md").read_text(encoding="utf-8")
    assert stale(page, {"bbo.bench": bbo_block(_bench())}) == []


def test_the_aims_hold_and_the_gaps_in_metres_read_as_the_page_says() -> None:
    data = _bench()
    bbo, no_clearing, de = data["methods"]
    assert data["seeds"] >= 20 and bbo["name"].startswith("BBO (chapter 5)")
    # The aims: median wall at most 30 ms, median gap to DP at most 0.5 %.
    assert bbo["median_wall_s"] <= 0.030 and bbo["median_gap_percent"] <= 0.5
    # The optimum needs a few metres of detour; BBO's median path several times that.
    assert 0.0 < data["optimum_detour_m"] < 50.0 and bbo["detour_multiple"] > 2.0
    # Clearing duplicates is what brings BBO that close; DE ends closer, at several times the wall.
    assert no_clearing["median_excess_m"] > 2.0 * bbo["median_excess_m"]
    assert de["median_excess_m"] < bbo["median_excess_m"] and de["wall_vs_bbo"] > 2.0


def test_the_in_loop_plans_are_the_flown_ones_each_within_metres_of_the_optimum() -> None:
    from harness.bench.bbo_loop import bbo_plans_block

    data = json.loads((DOCS / "results" / "ch5_bbo_plans.json").read_text(encoding="utf-8"))
    page = (DOCS / "planning-bbo.md").read_text(encoding="utf-8")
    assert stale(page, {"ch5.plans": bbo_plans_block(data)}) == []
    plans = data["plans"]
    assert [p["kind"] for p in plans] == ["avoid", "return", "avoid", "return", "avoid"]
    for p in plans:
        # Each plan is the best of four restarts, within a couple of metres of the DP optimum
        # (a grid optimum: BBO's continuous altitudes may end a little below it).
        assert p["restarts"] == 4 and abs(p["excess_m"]) < 2.0
        assert p["wall_in_loop_s"] is not None and p["wall_in_loop_s"] > 0.0
