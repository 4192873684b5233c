"""Chapter 5's altitude schedule in moderate turbulence keeps the throttle off its idle stop.

The schedule's −4.5° and −5.4° descents need 1.6° of throttle against the RCAM's 0.5° idle;
in turbulence the thesis's loops asked for less than idle (seed 2: 3 % of the ticks at the
stop) and, through a schedule transition, pitched at 5.1°/s against 5°/s (seed 4). The thrust
reserve trades what the engines cannot shed through the elevator, and the inner loop's
pitch-rate target is held within the limit (``harness.control.reserve``).
"""

import pytest

from harness.catalog import shipped_scenarios_dir
from harness.control.reserve import protected_rate_radps, reserve_surplus_mps2
from harness.metrics.envelope import envelope_breaches
from harness.run.runner import run_scenario
from harness.scenario import load_scenario
from harness.world.limits import load_limits

_GAIN = "aircraft.0.pilot.gains"


def _control(seed: int, *sets: str) -> dict[str, float]:
    root = shipped_scenarios_dir()
    assert root is not None
    path = root / "thesis" / "ch5_altitude_tracking.yaml"
    scenario = load_scenario(
        path, ("atmosphere.turbulence.severity=moderate", f"seed={seed}", *sets)
    )
    result = run_scenario(scenario, path.read_text(encoding="utf-8"), None)
    (control,) = result.summary.to_json()["control"]
    return dict(control)


@pytest.mark.parametrize("seed", [2, 4, 20])
def test_the_descents_in_moderate_turbulence_keep_the_rcams_limits(seed: int) -> None:
    control = _control(seed)
    assert envelope_breaches(control, load_limits("rcam")) == ()
    assert control["saturated_fraction"] == 0.0
    assert control["throttle_min_deg"] > 0.5


def test_without_the_reserve_the_throttle_meets_its_idle_stop() -> None:
    control = _control(2, f"{_GAIN}.idle_reserve_fraction=0")
    assert control["saturated_fraction"] > 0.0
    assert control["throttle_min_deg"] < 0.5  # asked for below idle


def _surplus(throttle: float, accel_mps2: float, fractions: tuple[float, float]) -> float:
    # 10 m/s² per unit of throttle, over a range 0…1.
    return reserve_surplus_mps2(throttle, accel_mps2, (0.0, 1.0), fractions, lambda th: 10.0 * th)


def test_the_surplus_is_what_the_reserves_edge_gives_beyond_the_demand() -> None:
    assert _surplus(0.5, 5.0, (0.1, 0.1)) == 0.0
    assert _surplus(0.05, 0.5, (0.1, 0.1)) == pytest.approx(0.5)
    assert _surplus(0.95, 9.5, (0.1, 0.1)) == pytest.approx(-0.5)
    assert _surplus(0.95, 9.5, (0.1, 0.0)) == 0.0


def test_the_pitch_rate_target_is_held_within_the_limit_less_the_margin() -> None:
    assert protected_rate_radps(0.05, 0.1, 0.02) == 0.05
    assert protected_rate_radps(0.12, 0.1, 0.02) == pytest.approx(0.08)
    assert protected_rate_radps(-0.12, 0.1, 0.02) == pytest.approx(-0.08)
    assert protected_rate_radps(0.12, 0.1, -1.0) == 0.12  # off
