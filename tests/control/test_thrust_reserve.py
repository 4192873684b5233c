"""Chapter 5's altitude schedule in moderate turbulence keeps the throttle off its idle stop.

The schedule's −4.5° and −5.4° descents need 1.6° of throttle against the RCAM's 0.5° idle;
in turbulence the thesis's loops asked for less than idle (seed 2: 3 % of the ticks at the
stop) and, through a schedule transition, pitched at 5.1°/s against 5°/s (seed 4). The thrust
reserve trades what the engines cannot shed through the elevator, and the outer loop's pitch
command keeps within the pitch-rate limit (``harness.control.reserve``).
"""

import pytest

from harness.catalog import shipped_scenarios_dir
from harness.control.reserve import PitchCommandRoom, reserve_surplus_mps2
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


@pytest.mark.parametrize("seed", [2, 4])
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


def test_the_outer_pitch_command_moves_within_the_room_the_reference_leaves() -> None:
    room = PitchCommandRoom(pitch_rate_max_radps=0.1, margin_radps=0.02)
    assert room.limit(0.0, 0.0, 0.0, 0.1) == 0.0
    # Pitching slower than 0.1 − 2·0.02 rad/s: the command is free.
    assert room.limit(1.0, 0.05, 0.05, 0.1) == 1.0
    # Faster: the reference pitches at 0.05 rad/s, 0.03 rad/s are left, 0.003 rad a tick.
    assert room.limit(0.0, 0.05, 0.07, 0.1) == pytest.approx(1.0 - 0.003)
    # Never less than a fifth of the limit.
    assert room.limit(-1.0, 0.1, 0.09, 0.1) == pytest.approx(1.0 - 0.003 - 0.002)
