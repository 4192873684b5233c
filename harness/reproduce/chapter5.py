"""Chapter 5 in ``harness reproduce``: the energy controller's tracking cases and the BBO
landing with and without its planner."""

from typing import Any

from harness.reproduce.runs import (
    Experiment,
    closest_m,
    ownship_of,
    scenario_path,
    summary_of,
    touchdown_of,
)
from harness.run.batch import Job, JobResult

CH5_TRACKING = (
    "ch5_pitch_tracking",
    "ch5_pitch_tracking_noise",
    "ch5_altitude_tracking",
    "ch5_altitude_tracking_noise",
    "ch6_turn",
    "aerosonde_energy",
)
"""The energy controller's own cases: chapter 5's pitch and altitude tracking, chapter 6's
coordinated turn and the Aerosonde flying the same controller."""


def _control(summary: dict[str, Any]) -> dict[str, Any]:
    c = summary["control"][0]
    keys = (
        "pitch_error_rms_deg",
        "pitch_error_max_deg",
        "altitude_error_rms_m",
        "altitude_error_max_m",
        "elevator_min_deg",
        "elevator_max_deg",
        "throttle_min_deg",
        "throttle_max_deg",
        "saturated_fraction",
        "airspeed_min_mps",
        "airspeed_max_mps",
        "roll_max_deg",
        "roll_error_max_deg",
    )
    return {k: c[k] for k in keys}


def ch5(quick: bool) -> Experiment:
    """The tracking cases and the BBO landing."""
    tracking = [Job(scenario_path(n)) for n in CH5_TRACKING]
    bbo = [Job(scenario_path("ch5_bbo_landing"), None, (), avoid) for avoid in (True, False)]

    def collect(results: dict[Job, JobResult]) -> dict[str, Any]:
        cases = {}
        for n in CH5_TRACKING:
            s = summary_of(results, Job(scenario_path(n)))
            cases[n] = {"seed": s["seed"], **_control(s)}
        with_sa, without = (summary_of(results, j) for j in bbo)
        own = ownship_of(with_sa)
        return {
            "tracking": cases,
            "bbo_landing": {
                "seed": with_sa["seed"],
                "closest_m": closest_m(with_sa, own),
                "closest_without_planner_m": closest_m(without, own),
                "landing": touchdown_of(with_sa),
                "plans": (with_sa.get("avoidance") or [{}])[0].get("plans"),
            },
        }

    return Experiment("ch5", "Chapter 5: tracking and the BBO landing", tracking + bbo, collect)
