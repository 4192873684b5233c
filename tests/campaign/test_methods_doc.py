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
D_SAFE_M = 1852.0  # [m] the methods campaign's d_safe (chapter 4's 1 NM)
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
    ends = (".sizing", ".summary") if name == "methods" else (".summary",)
    quoted = {k: v for k, v in blocks.items() if k.endswith(ends)}
    assert stale((DOCS / "campaigns.md").read_text(encoding="utf-8"), quoted) == []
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
    assert all(stats[m]["induced_nmac"] == 0 for m in METHODS), name


def test_what_the_page_says_of_the_methods_campaign_holds() -> None:
    report = json.loads((DOCS / "methods" / "methods.json").read_text(encoding="utf-8"))
    stats, costs = report["stats"], report["costs"]
    avoiding = [m for m in METHODS if m != "none"]
    for m in avoiding:  # every NMAC resolved, no loss induced
        assert stats[m]["nmac"] == 0 and stats[m]["resolved_nmac"] == stats["none"]["nmac"]
        assert stats[m]["induced_nmac"] == 0 and stats[m]["induced_lowc"] == 0
        assert costs[m]["plan_compute_ms"][0] < 10.0  # a few milliseconds a plan
    # The 2-D MDP: never a loss, the largest detour and the widest passes.
    assert stats["mdp"]["lowc"] == 0
    assert max(avoiding, key=lambda m: costs[m]["extra_path_m"][0]) == "mdp"
    assert max(avoiding, key=lambda m: stats[m]["median_min_3d_m"]) == "mdp"
    # BBO and the 3-D MDP: one loss each, a crossing; far smaller detours; the 3-D MDP alone
    # changes altitude.
    geometry = {row[0]: dict(zip(report["tables"]["by_geometry"][0], row, strict=True))
                for row in report["tables"]["by_geometry"][1:]}  # fmt: skip

    def lowc(cls: str, m: str) -> int:
        return int(geometry[cls][m].split(" · ")[0])

    for m in ("bbo", "mdp3d"):
        assert stats[m]["lowc"] == 1 and lowc("crossing", m) == 1 and lowc("head-on", m) == 0
        assert costs[m]["extra_path_m"][0] < costs["mdp"]["extra_path_m"][0] / 3
    assert max(avoiding, key=lambda m: costs[m]["altitude_change_m"][0]) == "mdp3d"
    assert all(costs[m]["altitude_change_m"][0] < 5.0 for m in avoiding if m != "mdp3d")
    # DGG: every loss head-on, a few seconds long, never inside the thesis's D_safe.
    assert stats["dgg"]["lowc"] > 0 and lowc("crossing", "dgg") == 0
    assert stats["dgg"]["min_min_3d_m"] > D_SAFE_M and stats["dgg"]["max_lowc_s"] < 10.0
    # The bands: the cheapest, in path, heading and plans; their losses brief.
    for key in ("extra_path_m", "heading_change_deg", "plans"):
        assert min(avoiding, key=lambda m, k=key: costs[m][k][0]) == "bands", key
    assert stats["bands"]["mean_lowc_s"] < 1.0 and stats["bands"]["max_lowc_s"] < 5.0


def test_what_the_page_says_of_the_small_uav_campaign_holds() -> None:
    report = json.loads((DOCS / "methods" / "small_uav.json").read_text(encoding="utf-8"))
    stats, costs = report["stats"], report["costs"]
    avoiding = [m for m in METHODS if m != "none"]
    # DO-365's well clear is lost in every run, whatever the method.
    assert all(stats[m]["lowc"] == stats[m]["runs"] for m in METHODS)
    # No NMAC with any method: all of none's resolved, none induced.
    for m in avoiding:
        assert stats[m]["nmac"] == 0 and stats[m]["induced_nmac"] == 0, m
        assert stats[m]["resolved_nmac"] == stats["none"]["nmac"] > 0, m
    # The small-UAS well clear: the bands lose it a handful of times; DGG and the 2-D MDP
    # in about one run in five (the 2-D MDP never head-on); BBO and the 3-D MDP in over two
    # in five, most often in crossings.
    share = {m: costs[m]["lowc_small_uas"] / stats[m]["runs"] for m in avoiding}
    assert costs["bands"]["lowc_small_uas"] < 10
    assert all(0.1 < share[m] < 0.3 for m in ("dgg", "mdp"))
    assert all(share[m] > 0.4 for m in ("bbo", "mdp3d"))
    geometry = {row[0]: dict(zip(report["tables"]["by_geometry"][0], row, strict=True))
                for row in report["tables"]["by_geometry"][1:]}  # fmt: skip

    def small(cls: str, m: str) -> int:
        return int(geometry[cls][m].split(" · ")[1])

    assert small("head-on", "mdp") == 0
    for m in ("bbo", "mdp3d"):
        assert small("crossing", m) > max(small(c, m) for c in geometry if c != "crossing")
    # The 3-D MDP alone climbs or descends, with the smallest heading change and detour.
    assert costs["mdp3d"]["altitude_change_m"][0] > 10.0
    assert all(costs[m]["altitude_change_m"][0] < 1.0 for m in avoiding if m != "mdp3d")
    for key in ("heading_change_deg", "extra_path_m"):
        assert min(avoiding, key=lambda m, k=key: costs[m][k][0]) == "mdp3d", key
    # Compute: DGG's mean a few milliseconds, its slowest plan most of a second; the 2-D
    # MDP's slowest over a second; the 3-D MDP's mean about a tenth of a second.
    assert costs["dgg"]["plan_compute_ms"][0] < 20.0 and costs["dgg"]["plan_compute_ms"][1] > 500
    assert costs["mdp"]["plan_compute_ms"][1] > 1000.0
    assert 50.0 < costs["mdp3d"]["plan_compute_ms"][0] < 200.0


def test_the_small_uav_campaign_before_the_core_had_induced_nmacs() -> None:
    """What the page says of the campaign flown without the near-miss core and no-harm."""
    earlier = DOCS / "methods" / "earlier" / "small_uav_without_core.json"
    stats = json.loads(earlier.read_text(encoding="utf-8"))["stats"]
    for m in ("bbo", "mdp", "mdp3d"):
        assert stats[m]["nmac"] > 0 and stats[m]["induced_nmac"] > 0, m
    assert stats["bands"]["nmac"] == 0 and stats["dgg"]["nmac"] == 0


def test_the_page_quotes_the_core_and_the_fan_as_built() -> None:
    from harness.plan.bbo.placement import CORE_WEIGHT
    from harness.plan.clearance import CORE_MARGIN
    from harness.plan.mdp.placement import FAN_ROWS
    from harness.plan.mdp.problems import CORE_PENALTY

    page = " ".join((DOCS / "methods.md").read_text(encoding="utf-8").split())
    assert f"(500 ft, ±100 ft) × {CORE_MARGIN:g}" in page
    assert f"up to {CORE_WEIGHT:g} per metre of segment" in page
    assert f"the MDPs: {CORE_PENALTY:g} a step" in page
    assert f"at most {FAN_ROWS} to the farthest conflict" in page


def test_the_compute_per_plan_is_the_measured_one_and_meets_its_targets() -> None:
    from harness.bench.plans import TARGETS_S, plans_block

    data = json.loads((DOCS / "methods" / "bench" / "plans.json").read_text(encoding="utf-8"))
    page = (DOCS / "methods.md").read_text(encoding="utf-8")
    assert stale(page, {"plans.bench": plans_block(data)}) == []
    assert data["encounters"] >= 6 and set(data["methods"]) == set(METHODS) - {"none"}
    for method, target in TARGETS_S.items():
        m = data["methods"][method]
        assert m["errors"] == 0 and m["plans"] > 0, method
        assert m["median_s"] <= target, method  # BBO 50 ms, 2-D MDP 20 ms, 3-D MDP 150 ms


def test_the_route_table_is_the_flown_one_and_every_method_hands_back_to_the_waypoints() -> None:
    from harness.bench.route import METHODS as ROUTE_METHODS
    from harness.bench.route import route_block

    data = json.loads((DOCS / "methods" / "route" / "route_dogleg.json").read_text("utf-8"))
    page = (DOCS / "methods.md").read_text(encoding="utf-8")
    assert stale(page, {"route.table": route_block(data)}) == []
    methods = data["methods"]
    assert list(methods) == list(ROUTE_METHODS)
    unavoided = methods["none"]
    # The encounters are real (each intruder within 200 m unavoided); the route alone is flown
    # through every waypoint at no cost against itself.
    assert max(unavoided["min_3d_m"].values()) < 200.0 and unavoided["hand_backs"] == 0
    assert abs(unavoided["extra_path_m"]) < 200.0
    for name, m in methods.items():
        assert m["waypoints_reached"] == [1, 2, 3], name
        if name == "none":
            continue
        assert m["nmacs"] == 0 and m["hand_backs"] == 2, name
        assert min(m["min_3d_m"].values()) > 4.0 * max(unavoided["min_3d_m"].values()), name
    # The 2-D MDP ends farthest off the last leg.
    end = {name: abs(m["final_cross_track_m"]) for name, m in methods.items()}
    assert max(end, key=end.get) == "mdp"  # type: ignore[arg-type]
