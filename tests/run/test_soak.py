"""Two hours on steady legs: the holds stay inside their bounds and memory stays flat."""

import math
import os
from pathlib import Path

from harness.run.runner import run_scenario
from harness.scenario import load_scenario

SOAK = Path(__file__).resolve().parents[2] / "scenarios" / "soak" / "ch4_steady_legs.yaml"


def test_two_hours_on_steady_legs_hold_their_targets_with_flat_memory() -> None:
    scenario = load_scenario(SOAK)
    samples: dict[int, int] = {}  # simulated minute -> resident bytes
    page = os.sysconf("SC_PAGE_SIZE")

    def progress(t_s: float) -> None:
        minute = int(t_s // 60)
        if minute % 10 == 0 and minute not in samples:
            with open("/proc/self/statm") as f:
                samples[minute] = int(f.read().split()[1]) * page

    result = run_scenario(scenario, SOAK.read_text(encoding="utf-8"), None, progress)
    summary = result.summary
    assert summary.stop_reason == "completed" and summary.t_end_s == 7200
    for hold in summary.tracking:
        # The same bounds as the shorter pilot scenarios, over the whole two hours.
        assert hold.max_heading_error_rad < math.radians(1.0), hold
        assert hold.max_altitude_error_m < 5.0, hold
        assert hold.max_airspeed_error_mps < 1.5, hold
    (pair,) = summary.pairs
    assert pair.min_horizontal_m > 5000
    # Memory after the first ten minutes: no growth with simulated time.
    settled = [samples[m] for m in sorted(samples) if m >= 10]
    assert len(settled) >= 10
    growth_mib = (max(settled) - settled[0]) / 2**20
    assert growth_mib < 20.0, [round(s / 2**20, 1) for s in settled]
