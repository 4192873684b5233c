"""Chapter 4's encounter in moderate turbulence stays within the RCAM's limits.

Before the weather terms of the energy controller (the gust split of the speed loop, the
lateral disturbance observer, the roll-rate margin of the turns) chapter 4 in moderate
turbulence had the throttle at its stop in a quarter of the control ticks and rolled at up
to 5.5°/s against the RCAM's 3°/s (seeds 1–5), straight flight included.
"""

import math

import pytest

from harness.catalog import shipped_scenarios_dir
from harness.metrics.envelope import envelope_breaches
from harness.run.runner import RunResult, run_scenario
from harness.scenario import load_scenario
from harness.world.limits import load_limits


@pytest.fixture(scope="module")
def rough() -> RunResult:
    root = shipped_scenarios_dir()
    assert root is not None
    path = root / "thesis" / "ch4_s1.yaml"
    scenario = load_scenario(path, ("atmosphere.turbulence.severity=moderate", "seed=3"))
    return run_scenario(scenario, path.read_text(encoding="utf-8"), None)


def test_the_rcam_keeps_its_limits_in_moderate_turbulence(rough: RunResult) -> None:
    (control,) = rough.summary.to_json()["control"]
    assert envelope_breaches(control, load_limits("rcam")) == ()
    assert control["saturated_fraction"] == 0.0
    assert control["roll_rate_max_dps"] <= 3.0


def test_it_still_keeps_d_safe_and_its_route(rough: RunResult) -> None:
    (pair,) = rough.summary.pairs
    assert pair.min_3d_m >= 1852.0
    (route,) = rough.summary.route
    assert abs(route.final_cross_track_m) <= 200.0
    assert math.isfinite(route.final_cross_track_m)


def test_a_breach_is_named_with_its_value_and_limit() -> None:
    control = {"saturated_fraction": 0.2, "roll_rate_max_dps": 4.7, "pitch_rate_max_dps": 1.0}
    lines = envelope_breaches(control, load_limits("rcam"))
    assert lines == (
        "a command at its stop in 20 % of the ticks (limit 0)",
        "roll rate 4.7°/s (limit 3°/s)",
    )


def test_pitch_tracking_in_moderate_turbulence_keeps_the_throttle_off_its_stops() -> None:
    # Eq. (57)'s weight term along the path through the low-passed air mass: with γ over
    # ground, a long downdraft asked for less than idle (seed 10: 0.22 % of the ticks).
    root = shipped_scenarios_dir()
    assert root is not None
    path = root / "thesis" / "ch5_pitch_tracking.yaml"
    scenario = load_scenario(path, ("atmosphere.turbulence.severity=moderate", "seed=10"))
    result = run_scenario(scenario, path.read_text(encoding="utf-8"), None)
    (control,) = result.summary.to_json()["control"]
    assert envelope_breaches(control, load_limits("rcam")) == ()
    assert control["saturated_fraction"] == 0.0
