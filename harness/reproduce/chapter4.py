"""Chapter 4 in ``harness reproduce``: Table 4.1 with and without sense and avoid, the two-intruder
encounters, and the four scenarios over ``NOISE_SEEDS`` seeds with ADS-B noise, latency and
loss."""

import math
from typing import Any

from harness.catalog import find_scenario
from harness.reproduce.runs import (
    Experiment,
    closest_m,
    ownship_of,
    scenario_path,
    seeds_for,
    summary_of,
)
from harness.run.batch import Job, JobResult

CH4 = ("ch4_s1", "ch4_s2", "ch4_s3", "ch4_s4")
CH4_MORE = ("ch4_sequential", "ch4_simultaneous")
"""Chapter 4's scenario 1 with a second intruder: one after the other, and both at once."""
NOISE_SEEDS = 10
NOISE_FILE = "sensor_noise.set"
"""ADS-B noise, latency and loss for chapter 4: the settings file beside the scenarios."""


def noise_set() -> tuple[str, ...]:
    """The overrides of ``scenarios/thesis/sensor_noise.set``."""
    from harness.scenario.loader import read_set_file

    return tuple(read_set_file(find_scenario("ch4_s1").parent / NOISE_FILE))


def ch4(quick: bool) -> Experiment:
    """Table 4.1 and its noise sweep."""
    noise = noise_set()
    table = [Job(scenario_path(n), None, (), avoid) for n in CH4 for avoid in (True, False)]
    table += [Job(scenario_path(n), None, (), avoid) for n in CH4_MORE for avoid in (True, False)]
    seeds = seeds_for(quick, NOISE_SEEDS)
    noisy = [Job(scenario_path(n), s, noise) for n in CH4 for s in seeds]

    def collect(results: dict[Job, JobResult]) -> dict[str, Any]:
        rows = {}
        for n in CH4:
            with_sa = summary_of(results, Job(scenario_path(n), None, (), True))
            without = summary_of(results, Job(scenario_path(n), None, (), False))
            avoid = (with_sa.get("avoidance") or [{}])[0]
            details = avoid.get("details") or {}
            own = ownship_of(with_sa)
            route = next(r for r in with_sa["route"] if r["aircraft"] == own)
            control = next(c for c in with_sa["control"] if c["aircraft"] == own)
            rows[n] = {
                "seed": with_sa["seed"],
                "with_sa_m": with_sa["pairs"][0]["min_3d_m"],
                "without_sa_m": without["pairs"][0]["min_3d_m"],
                "rho": details.get("rho"),
                "first_turn_deg": avoid.get("first_turn_deg"),
                "psi_star_deg": details.get("psi_star_deg"),
                "expect_met": results[Job(scenario_path(n), None, (), True)].passed,
                "final_cross_track_m": route["final_cross_track_m"],
                "final_heading_error_deg": math.degrees(route["final_heading_error_rad"]),
                "roll_max_deg": control["roll_max_deg"],
                "roll_rate_max_dps": control["roll_rate_max_dps"],
                "airspeed_mps": [control["airspeed_min_mps"], control["airspeed_max_mps"]],
                "saturated_fraction": control["saturated_fraction"],
            }
        swept = {
            n: {
                "seeds": seeds,
                "min_3d_m": [
                    summary_of(results, Job(scenario_path(n), s, noise))["pairs"][0]["min_3d_m"]
                    for s in seeds
                ],
                "expect_met": [results[Job(scenario_path(n), s, noise)].passed for s in seeds],
            }
            for n in CH4
        }
        more = {}
        for n in CH4_MORE:
            with_sa = summary_of(results, Job(scenario_path(n), None, (), True))
            without = summary_of(results, Job(scenario_path(n), None, (), False))
            own = ownship_of(with_sa)
            avoid = (with_sa.get("avoidance") or [{}])[0]
            route = next(r for r in with_sa["route"] if r["aircraft"] == own)
            more[n] = {
                "seed": with_sa["seed"],
                "closest_m": closest_m(with_sa, own),
                "closest_without_sa_m": closest_m(without, own),
                "phases": avoid.get("phases") or [],
                "psi_star_deg": (avoid.get("details") or {}).get("psi_star_deg"),
                "first_turn_deg": avoid.get("first_turn_deg"),
                "final_cross_track_m": route["final_cross_track_m"],
                "final_heading_error_deg": math.degrees(route["final_heading_error_rad"]),
                "expect_met": results[Job(scenario_path(n), None, (), True)].passed,
            }
        return {
            "table_4_1": rows,
            "more": more,
            "noise": {"settings": list(noise), "runs": swept},
        }

    return Experiment("ch4", "Chapter 4: Table 4.1 and its noise sweep", table + noisy, collect)
