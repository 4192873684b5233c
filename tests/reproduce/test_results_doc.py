"""docs/results/README.md and the project README's chapter tables are what results.json (a
full ``harness reproduce``) gives: a number typed into either, or left behind by a controller
change, fails here. results.json carries the keys other tools read, in their shapes."""

import json
from pathlib import Path

import pytest

from harness.campaign.results_doc import stale
from harness.reproduce.document import DOC_BLOCKS, blocks, in_box
from harness.reproduce.experiments import LANDING_SEEDS, LANDINGS, NAMES
from harness.reproduce.page import page

ROOT = Path(__file__).resolve().parents[2]
RESULTS = ROOT / "docs" / "results"


@pytest.fixture(scope="module")
def results() -> dict:
    return json.loads((RESULTS / "results.json").read_text(encoding="utf-8"))


def test_the_results_are_a_full_run_of_every_experiment(results: dict) -> None:
    made = results["made_by"]
    assert set(made) == set(NAMES)
    for name, m in made.items():
        assert m["quick"] is False and m["commit"] and m["code"], name
    for n in LANDINGS:
        assert results["landings"][n]["seeds"] == list(range(1, LANDING_SEEDS + 1))


def test_the_keys_other_tools_read(results: dict) -> None:
    for reading in ("strict", "lenient"):
        t = results["ch6_1"]["tracking"][reading]
        assert 0.0 <= t["x_within_0_35_m_fraction"] <= 1.0
        assert 0.0 <= t["y_within_0_8_m_fraction"] <= 1.0
    e_tra = results["ch6_2"]["e_tra_deg"]
    assert len(e_tra["as_printed_100hz"]) == 3 and len(e_tra["rms"]) == 3
    for n in LANDINGS:
        d = results["landings"][n]
        for key in ("aim_point_distance_m", "sink_rate_mps", "centreline_offset_m"):
            assert len(d[key]) == len(d["seeds"]), (n, key)


def test_the_results_page_is_generated_from_them(results: dict) -> None:
    assert (RESULTS / "README.md").read_text(encoding="utf-8") == page(results)
    for figure in results["run"]["figures"]:
        assert (RESULTS / figure).stat().st_size > 10_000, figure


@pytest.mark.parametrize("doc", sorted(DOC_BLOCKS))
def test_the_pages_tables_are_generated_from_them(results: dict, doc: str) -> None:
    shown = {k: v for k, v in blocks(results).items() if k in DOC_BLOCKS[doc]}
    assert set(shown) == set(DOC_BLOCKS[doc])
    assert stale((ROOT / doc).read_text(encoding="utf-8"), shown) == []


def test_the_autoland_box() -> None:
    # Aim point 300 m beyond the threshold: the box is 239 m before it to 523 m past it.
    assert in_box(300.0, -239.0, 1.0, 0.0) and in_box(300.0, 523.0, 1.5, -8.0)
    assert not in_box(300.0, 524.0, 1.0, 0.0) and not in_box(300.0, -240.0, 1.0, 0.0)
    assert not in_box(300.0, 0.0, 1.51, 0.0) and not in_box(300.0, 0.0, 1.0, 8.1)


def test_what_planning_mdp2d_says_of_the_tracking_holds(results: dict) -> None:
    r = results["ch6_1"]
    x_band, y_band = "x_within_0_35_m_fraction", "y_within_0_8_m_fraction"
    # "Tracked, the scenario's seed is inside the thesis's bands in both readings, with
    # smaller peaks" (89 % in x, 85 % in y; peaks 0.55 and 1.3 m).
    for reading in ("lenient", "strict"):
        t = r["tracking"][reading]
        assert t[x_band] >= 0.89 and t[y_band] >= 0.85
        assert t["x_peak_m"] < 0.55 and t["y_peak_m"] < 1.3
    # "over 20 seeds every seed is inside them in the lenient reading, and in the strict one
    # the x band is what some seeds miss".
    sweep = r["sweep"]
    assert len(sweep) == 20
    assert all(s[f"lenient.{x_band}"] >= 0.89 and s[f"lenient.{y_band}"] >= 0.85 for s in sweep)
    assert any(s[f"strict.{x_band}"] < 0.89 for s in sweep)
    assert all(s[f"strict.{y_band}"] >= 0.85 for s in sweep)
    # "with the noise off every cell of 20 m and 25° is inside them in both readings";
    # "the larger roll limit (45°) is worse, not better".
    cells = {(c["cell_m"], c["roll_limit_deg"], c["noise"]): c for c in r["sensitivity"]}
    quiet = cells[20, 25, False]
    assert all(quiet[f"{rd}.{b}"] >= (0.89 if b == x_band else 0.85)
               for rd in ("lenient", "strict") for b in (x_band, y_band))  # fmt: skip
    for cell in (20, 40):
        for noise in (True, False):
            assert (
                cells[cell, 45, noise][f"lenient.{x_band}"]
                < cells[cell, 25, noise][f"lenient.{x_band}"]
            )
    # The followers' table: the fly-by follower's errors were metres; the shipped tracker
    # beats the first guess and the default speed loop on the strict x median.
    rows = {f["follower"]: f for f in r["followers"]}
    assert min(rows["fly_by"]["lenient.x_peak_m"]) > 2.0
    median = {k: sorted(f[f"strict.{x_band}"])[len(f[f"strict.{x_band}"]) // 2]
              for k, f in rows.items()}  # fmt: skip
    assert median["track"] > median["track_speed_default"] > median["track_first_guess"]
