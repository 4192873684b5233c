"""``harness weather-table``: which runs a choice of scenarios and conditions makes, and the
error for a condition it does not know."""

import pytest

from harness.catalog import shipped_scenarios_dir
from harness.cli import main
from harness.run.weather_table import CONDITION_KEYS, jobs_for


def test_the_conditions_chosen_are_the_runs_made() -> None:
    root = shipped_scenarios_dir()
    assert root is not None
    folder = root / "thesis"
    every = jobs_for(folder, 3, ("ch4_s1",))
    # Four seedless conditions fly once, the two turbulence ones once a seed.
    assert len(every) == 4 + 2 * 3
    calm_wind = jobs_for(folder, 3, ("ch4_s1", "ch4_s2"), ("calm", "crosswind"))
    assert len(calm_wind) == 4
    windy = [j for j in calm_wind if j.overrides]
    assert len(windy) == 2
    assert all("atmosphere.wind.speed_mps=10" in j.overrides for j in windy)
    assert set(CONDITION_KEYS) >= {"calm", "crosswind", "light", "moderate"}


def test_an_unknown_condition_is_a_one_line_error(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["weather-table", "--conditions", "calm,hail"]) == 2
    err = capsys.readouterr().err
    assert "--conditions 'calm,hail'" in err and "mismatch-10" in err
    assert "Traceback" not in err


def test_the_verdict_names_a_lost_separation_and_a_limit_passed() -> None:
    from harness.run.batch import Job, JobResult
    from harness.run.weather_table import breaches

    control = {"model": "rcam", "saturated_fraction": 0.0, "roll_rate_max_dps": 3.2}
    pair = {"min_3d_m": 1800.0, "loss_threshold_m": 1852.0}
    bad = JobResult(Job("ch4_s1.yaml", 1), "ch4_s1", {"pairs": [pair], "control": [control]},
                    [], None, 1.0)  # fmt: skip
    assert breaches(bad) == (
        "separation 1800 m (D_safe 1852 m)",
        "roll rate 3.2°/s (limit 3°/s)",
    )
    good = {
        "pairs": [{**pair, "min_3d_m": 1900.0}],
        "control": [{**control, "roll_rate_max_dps": 2.9}],
    }
    assert breaches(JobResult(Job("ch4_s1.yaml", 1), "ch4_s1", good, [], None, 1.0)) == ()
    failed = JobResult(Job("ch4_s1.yaml", 1), "ch4_s1", None, [], "trim failed", 1.0)
    assert breaches(failed) == ("did not run: trim failed",)
