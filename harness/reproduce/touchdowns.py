"""The landings of ``harness reproduce``: every landing scenario over ``LANDING_SEEDS`` seeds
with its noise, against the autoland box, and the guidance's earlier settings beside."""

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

LANDINGS = ("ch5_bbo_landing", "ch6_mdp3d_landing", "rcam_landing")
LANDING_SEEDS = 20
VARIANT_SEEDS = 5


APPROACH_AT = {
    "ch5_bbo_landing": "aircraft.0.pilot.energy.approach",
    "ch6_mdp3d_landing": "aircraft.0.pilot.energy.approach",
    "rcam_landing": "aircraft.0.pilot.approach",
}
"""Where each landing scenario's ``approach:`` section is (for the variants)."""

VARIANTS = {
    "flare_12m": ("flare_height_m=12",),
    "flare_12m_glide_path_aim": ("flare_height_m=12", "aim=glide_path"),
}
"""The landing guidance's earlier settings, flown beside the default over ``VARIANT_SEEDS``:
the 12 m flare, and the 12 m flare with the glide path meeting the runway at the aim point
(the guidance before the glide path was aimed short by the flare's float)."""


def landings(quick: bool) -> Experiment:
    """Every landing scenario over its seeds, with its noise, as shipped; and (full runs) each
    of :data:`VARIANTS` over ``VARIANT_SEEDS``, beside it."""
    seeds = {n: [None] if quick else list(range(1, LANDING_SEEDS + 1)) for n in LANDINGS}
    jobs = [Job(scenario_path(n), s) for n in LANDINGS for s in seeds[n]]
    variant_seeds = [] if quick else list(range(1, VARIANT_SEEDS + 1))
    variants = {
        v: {n: [Job(scenario_path(n), s, tuple(f"{APPROACH_AT[n]}.{o}" for o in overrides))
                for s in variant_seeds] for n in LANDINGS}
        for v, overrides in VARIANTS.items()
    }  # fmt: skip
    jobs += [j for v in variants.values() for js in v.values() for j in js]

    def collect(results: dict[Job, JobResult]) -> dict[str, Any]:
        out = _landings(
            results, {n: [Job(scenario_path(n), s) for s in seeds[n]] for n in LANDINGS}
        )
        if variant_seeds:
            out["variants"] = {v: _landings(results, flown) for v, flown in variants.items()}
        return out

    return Experiment("landings", "Landings: 20 seeds of each with its noise", jobs, collect)


def _landings(results: dict[Job, JobResult], jobs: dict[str, list[Job]]) -> dict[str, Any]:
    """Per scenario, per seed: the touchdown figures."""
    from harness.scenario import load_scenario

    out: dict[str, Any] = {}
    for n, flown in jobs.items():
        runs = [summary_of(results, j) for j in flown]
        lands = [touchdown_of(r) or {} for r in runs]
        runway = {r.id: r for r in load_scenario(scenario_path(n)).runways}
        touched = {d.get("runway") for d in (r.get("landing") or {} for r in runs)}
        aims = {runway[t].aim_point_m for t in touched if t in runway}
        out[n] = {
            "aim_point_m": aims.pop() if len(aims) == 1 else None,
            "seeds": [r["seed"] for r in runs],
            "outcome": [d.get("outcome") for d in lands],
            "aim_point_distance_m": [d.get("aim_point_distance_m") for d in lands],
            "sink_rate_mps": [d.get("sink_rate_mps") for d in lands],
            "centreline_offset_m": [d.get("centreline_offset_m") for d in lands],
            "closest_m": [closest_m(r, ownship_of(r)) for r in runs],
        }
    return out
