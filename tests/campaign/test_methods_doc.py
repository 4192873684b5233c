"""docs/methods.md quotes the methods campaigns as they were flown: every generated block is
the one its report.json gives, every figure it shows exists, and the campaigns meet what they
are there to show (full size, every method flown without an error, no method with more NMACs
than flying without avoidance, no NMAC induced)."""

import json
import re
from pathlib import Path

import pytest

from harness.campaign.results_doc import campaign_blocks, stale

DOCS = Path(__file__).resolve().parents[2] / "docs"
METHODS = ["none", "dgg", "bbo", "mdp", "mdp3d", "bands"]
CAMPAIGNS = [p.stem for p in sorted((DOCS / "methods").glob("*.json"))]


def test_the_methods_campaign_is_there() -> None:
    assert "methods" in CAMPAIGNS


@pytest.mark.parametrize("name", CAMPAIGNS)
def test_the_page_holds_the_campaigns_blocks_and_figures(name: str) -> None:
    report = json.loads((DOCS / "methods" / f"{name}.json").read_text(encoding="utf-8"))
    blocks = campaign_blocks(name, report, f"methods/{name}")
    page = (DOCS / "methods.md").read_text(encoding="utf-8")
    page_blocks = {k: v for k, v in blocks.items() if not k.endswith(".sizing")}
    assert stale(page, page_blocks) == []
    if name == "methods":
        sizing = {k: v for k, v in blocks.items() if k.endswith(".sizing")}
        assert stale((DOCS / "campaigns.md").read_text(encoding="utf-8"), sizing) == []
    for figure in re.findall(rf"\]\((methods/{name}/[^)]+)\)", page):
        assert (DOCS / figure).is_file(), figure


@pytest.mark.parametrize("name", CAMPAIGNS)
def test_the_campaign_is_whole_and_no_method_adds_nmacs(name: str) -> None:
    report = json.loads((DOCS / "methods" / f"{name}.json").read_text(encoding="utf-8"))
    assert report["methods"] == METHODS
    assert report["encounters"] >= 300 and report["runs"] == report["encounters"] * len(METHODS)
    stats = report["stats"]
    for method in METHODS:
        assert stats[method]["errors"] == 0, method
        assert stats[method]["runs"] == report["encounters"], method
        assert stats[method]["nmac"] <= stats["none"]["nmac"], method
        assert stats[method]["induced_nmac"] == 0, method
