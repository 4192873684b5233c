"""The DGG back on its track in turbulence: the drift the gusts put across the original
track is taken out after the rejoin, so chapter 4's route bound holds in rough air too."""

import pytest

from harness.catalog import shipped_scenarios_dir
from harness.run.runner import run_scenario
from harness.scenario import load_scenario


@pytest.mark.parametrize(("severity", "seed"), [("light", 2), ("moderate", 2)])
def test_ch4_s1_in_turbulence_ends_on_the_original_track(severity: str, seed: int) -> None:
    root = shipped_scenarios_dir()
    assert root is not None
    path = root / "thesis" / "ch4_s1.yaml"
    overrides = (f"atmosphere.turbulence.severity={severity}", f"seed={seed}")
    scenario = load_scenario(path, overrides)
    result = run_scenario(scenario, path.read_text(encoding="utf-8"), None)
    (route,) = result.summary.route
    # Without cross-track feedback after the rejoin these ended 246 m and 388 m off it.
    assert abs(route.final_cross_track_m) <= 200.0
    (pair,) = result.summary.pairs
    assert pair.min_3d_m >= 1852.0
