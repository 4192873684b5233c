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
