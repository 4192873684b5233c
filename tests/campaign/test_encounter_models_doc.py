"""docs/campaigns.md quotes the encounter-model campaigns as they were flown: every generated
block is the one its report.json gives, every figure it shows exists, and each campaign is
whole (at least 2000 encounters, every method, no run failed)."""

import json
import re
from pathlib import Path

import pytest

from harness.campaign.results_doc import campaign_blocks, stale

DOCS = Path(__file__).resolve().parents[2] / "docs"
SHOWN = ("summary", "encounter_set", "outcomes", "costs", "endings", "by_intruder", "figures")
METHODS = {"none", "dgg", "bands", "bbo", "mdp", "mdp3d"}
FLOWN = [
    n for n in ("ll_correlated", "ll_uncorrelated") if (DOCS / "campaigns" / f"{n}.json").is_file()
]


def test_the_correlated_campaign_is_there() -> None:
    assert "ll_correlated" in FLOWN


@pytest.mark.parametrize("name", FLOWN)
def test_the_page_holds_the_campaigns_blocks_and_figures(name: str) -> None:
    report = json.loads((DOCS / "campaigns" / f"{name}.json").read_text(encoding="utf-8"))
    blocks = campaign_blocks(name, report, f"campaigns/{name}")
    page = (DOCS / "campaigns.md").read_text(encoding="utf-8")
    shown = {k: v for k, v in blocks.items() if k.split(".", 1)[1] in SHOWN}
    assert stale(page, shown) == []
    for figure in re.findall(rf"\]\((campaigns/{name}/[^)]+)\)", page):
        assert (DOCS / figure).is_file(), figure


@pytest.mark.parametrize("name", FLOWN)
def test_the_campaign_is_whole(name: str) -> None:
    report = json.loads((DOCS / "campaigns" / f"{name}.json").read_text(encoding="utf-8"))
    assert report["encounters"] >= 2000
    assert set(report["methods"]) == METHODS
    assert report["runs"] == report["encounters"] * len(METHODS)
    assert all(s["errors"] == 0 for s in report["stats"].values())
    assert report["encounter_set"] and "rejected" in report["encounter_set"]


def test_what_the_page_says_of_the_correlated_campaign_holds() -> None:
    report = json.loads((DOCS / "campaigns" / "ll_correlated.json").read_text(encoding="utf-8"))
    stats, costs = report["stats"], report["costs"]
    methods = [m for m in report["methods"] if m != "none"]
    lowc = {m: stats[m]["lowc_ratio"][0] for m in methods}
    # DGG keeps well clear best, with no NMAC, resolving every NMAC of flying without.
    assert min(lowc, key=lowc.get) == "dgg"
    assert stats["dgg"]["nmac"] == 0 and stats["dgg"]["resolved_nmac"] == stats["none"]["nmac"]
    plans = {m: costs[m]["plans"][0] for m in methods}
    assert max(plans, key=plans.get) == "dgg"
    assert costs["dgg"]["plan_compute_ms"][1] > 1000.0
    # The bands and the 3-D MDP: no NMAC, LoWC ratios near 0.4.
    for m in ("bands", "mdp3d"):
        assert stats[m]["nmac"] == 0 and 0.3 < lowc[m] < 0.5
    # The 2-D MDP second on well clear, at the largest extra path.
    assert sorted(lowc, key=lowc.get)[1] == "mdp"
    extra = {m: costs[m]["extra_path_m"][0] for m in methods}
    assert max(extra, key=extra.get) == "mdp"
    # BBO alone induces NMACs.
    induced = {m: stats[m]["induced_nmac"] for m in methods}
    assert induced["bbo"] > 0 and all(n == 0 for m, n in induced.items() if m != "bbo")
    assert min(extra, key=extra.get) == "bbo"
    # The 3-D MDP departs controlled flight the most.
    endings = {row[0]: int(row[2]) for row in report["tables"]["endings"][1:]}
    assert max(endings, key=endings.get) == "mdp3d"


def test_what_the_page_says_of_the_uncorrelated_campaign_holds() -> None:
    report = json.loads((DOCS / "campaigns" / "ll_uncorrelated.json").read_text(encoding="utf-8"))
    stats, costs = report["stats"], report["costs"]
    methods = [m for m in report["methods"] if m != "none"]
    lowc = {m: stats[m]["lowc_ratio"][0] for m in methods}
    order = sorted(lowc, key=lowc.get)
    # Weighted, with the effective sample size the page quotes.
    assert all(stats[m]["weighted"] for m in report["methods"])
    assert round(stats["none"]["effective_runs"]) == 628 and report["encounters"] == 2141
    # DGG best, no NMAC, every NMAC of none resolved, the longest plan computations.
    assert order[0] == "dgg" and stats["dgg"]["nmac"] == 0
    assert stats["dgg"]["resolved_nmac"] == stats["none"]["nmac"]
    assert costs["dgg"]["plan_compute_ms"][1] > 1000.0
    assert max(costs, key=lambda m: costs[m]["plan_compute_ms"][1] or 0.0) == "dgg"
    # The bands second with no NMAC, and their ratio far below the correlated model's.
    correlated = json.loads((DOCS / "campaigns" / "ll_correlated.json").read_text("utf-8"))
    assert order[1] == "bands" and stats["bands"]["nmac"] == 0
    assert lowc["bands"] < 0.5 * correlated["stats"]["bands"]["lowc_ratio"][0]
    # The 2-D MDP: no NMAC, the largest extra path.
    extra = {m: costs[m]["extra_path_m"][0] for m in methods}
    assert stats["mdp"]["nmac"] == 0 and max(extra, key=extra.get) == "mdp"
    # BBO and the 3-D MDP worst on well clear, both inducing NMACs.
    assert set(order[-2:]) == {"bbo", "mdp3d"}
    assert stats["bbo"]["induced_nmac"] > 0 and stats["mdp3d"]["induced_nmac"] > 0
    endings = {row[0]: (int(row[2]), int(row[3])) for row in report["tables"]["endings"][1:]}
    departed = endings["mdp3d"][0] / report["encounters"]
    assert 0.05 < departed < 0.09 and max(endings, key=lambda m: endings[m][0]) == "mdp3d"
    assert [m for m, (_, ground) in endings.items() if ground > 0] == ["mdp3d"]
    # No risk ratio resolved: every method's interval reaches far above 1.
    assert all(stats[m]["risk_ratio"][2] > 5.0 for m in methods)
    # The LoWC ratios are resolved: every upper bound below 1.
    assert all(stats[m]["lowc_ratio"][2] < 1.0 for m in methods)
