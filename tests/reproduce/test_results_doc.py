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
