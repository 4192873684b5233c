"""Chapter 4 by the printed method and over the tuned planner's settings
(harness.bench.ch4_study): docs/sense-and-avoid.md shows the figures
docs/results/ch4_study.json holds, and what it says of them holds."""

import json
import math
from pathlib import Path
from typing import Any

import pytest

from harness.bench.ch4_study import PRINTED_RANGE_M, printed_block, sensitivity_block
from harness.campaign.results_doc import stale

DOCS = Path(__file__).resolve().parents[2] / "docs"


@pytest.fixture(scope="module")
def study() -> dict[str, Any]:
    return json.loads((DOCS / "results" / "ch4_study.json").read_text(encoding="utf-8"))


def test_the_page_shows_the_flown_study(study: dict[str, Any]) -> None:
    page = (DOCS / "sense-and-avoid.md").read_text(encoding="utf-8")
    blocks = {"ch4.printed": printed_block(study), "ch4.sensitivity": sensitivity_block(study)}
    assert stale(page, blocks) == []


def test_what_the_page_says_of_the_study_holds(study: dict[str, Any]) -> None:
    settings = study["settings"]
    printed = settings["printed"]
    # The printed turn is eq. (25)-(26)'s size, ≈ 2·atan(D_safe / R) with ρ ≈ 1, and larger
    # against the faster intruder; flown by the RCAM it loses D_safe everywhere.
    psi = math.degrees(2.0 * math.atan(study["d_safe_m"] / PRINTED_RANGE_M))
    assert printed["runs"]["ch4_s1"]["psi_star_deg"] == pytest.approx(psi, abs=1.0)
    assert printed["runs"]["ch4_s3"]["psi_star_deg"] > printed["runs"]["ch4_s1"]["psi_star_deg"]
    assert all(r["min_3d_m"] < study["d_safe_m"] for r in printed["runs"].values())
    # Scenarios 2 and 4: the printed turn is scenario 1's.
    assert printed["turn_vs_s1_deg"]["ch4_s2"] == 0.0 and printed["turn_vs_s1_deg"]["ch4_s4"] == 0.0
    # The tuned planner: D_safe kept at R 14 and 16 km for every margin, at 10.5 km for none.
    for m in study["margins"]:
        assert settings[f"margin {m:.2f}, R 14 km"]["keeps_d_safe"]
        assert settings[f"margin {m:.2f}, R 16 km"]["keeps_d_safe"]
        assert not settings[f"margin {m:.2f}, R 10.5 km"]["keeps_d_safe"]
    assert settings["tuned"]["keeps_d_safe"]
    # No setting reproduces the thesis's order.
    assert not any(s["thesis_order"] for s in settings.values())
