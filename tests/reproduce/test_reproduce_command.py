"""``harness reproduce``: it flies an experiment and writes results.json with the keys other
tools read, the page and its figure; bad input is a clear error; ``--only`` keeps the rest."""

import json
from pathlib import Path

import pytest

from harness.cli import main
from harness.reproduce.page import page

CH4 = {
    "table_4_1": {
        "ch4_s1": {"seed": 1, "with_sa_m": 1900.0, "without_sa_m": 20.0, "rho": 1.0,
                   "first_turn_deg": 30.0, "psi_star_deg": 30.0},
    },
    "noise": {"settings": [], "runs": {"ch4_s1": {"seeds": [1], "min_3d_m": [1901.0]}}},
}  # fmt: skip


@pytest.fixture(scope="module")
def quick_ch6_1(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("reproduce")
    # Another experiment's figures, which --only must keep.
    (out / "results.json").write_text(json.dumps({"ch4": CH4}), encoding="utf-8")
    assert main(["reproduce", "--quick", "--only", "ch6_1", "--out", str(out), "--jobs", "2"]) == 0
    return out


def test_results_carry_the_contract_keys(quick_ch6_1: Path) -> None:
    results = json.loads((quick_ch6_1 / "results.json").read_text(encoding="utf-8"))
    tracking = results["ch6_1"]["tracking"]
    for reading in ("strict", "lenient"):
        for key in ("x_within_0_35_m_fraction", "y_within_0_8_m_fraction"):
            assert 0.0 <= tracking[reading][key] <= 1.0
    # The strict reading cannot be kinder than the lenient one: its reference is the same
    # path, but timed and never reset.
    assert tracking["strict"]["x_peak_m"] >= tracking["lenient"]["x_peak_m"] - 1e-9
    assert results["ch6_1"]["goal_reached_s"] is not None
    assert min(results["ch6_1"]["closest_m"].values()) > 50.0  # d_safe kept
    run = results["run"]
    assert run["quick"] is True and run["experiments"] == ["ch6_1"] and run["code"]
    assert results["ch4"] == CH4  # --only replaced just its own entry


def test_the_page_is_written_from_the_results_with_its_figure(quick_ch6_1: Path) -> None:
    results = json.loads((quick_ch6_1 / "results.json").read_text(encoding="utf-8"))
    text = (quick_ch6_1 / "README.md").read_text(encoding="utf-8")
    assert "## Chapter 6.1" in text and "strict: timed, never reset" in text
    assert (quick_ch6_1 / "ch6_1_tracking.png").stat().st_size > 10_000
    assert "| ch4_s1 | both 150 m/s | 2043 | 1900 | 20 |" in text  # the kept entry, shown
    assert page(results) == text


def test_an_unknown_experiment_is_a_clear_error(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["reproduce", "--only", "ch7", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "--only: got 'ch7'" in err and "ch4, ch5, ch6_1, ch6_2, landings" in err
    assert "Traceback" not in err and not any(tmp_path.iterdir())


def test_render_rewrites_the_page_from_the_results_without_flying(quick_ch6_1: Path) -> None:
    readme = quick_ch6_1 / "README.md"
    before = readme.read_text(encoding="utf-8")
    readme.write_text("stale\n", encoding="utf-8")
    assert main(["reproduce", "--render", "--out", str(quick_ch6_1)]) == 0
    assert readme.read_text(encoding="utf-8") == before


def test_render_without_results_is_a_clear_error(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["reproduce", "--render", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "results.json does not exist" in err and "Traceback" not in err
