"""The BBO route mode timed in flight: ch4_geometry encounters flown without avoidance and
with ``planner: {type: bbo}`` alone through :func:`harness.run.runner.run_scenario`, the time
per plan read from the pilot's :class:`~harness.metrics.avoidance.PlannerTiming`
(``scripts/bench_bbo_encounters.py``; docs/planning-bbo.md, "The route mode")."""

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from rich.console import Console

__all__ = ["CH4_CAMPAIGN", "EncounterFlight", "bench_bbo_encounters", "fly_ch4_encounters"]


CH4_CAMPAIGN = "scenarios/campaigns/ch4_geometry.yaml"


@dataclass(frozen=True)
class EncounterFlight:
    """One ch4-class encounter flown without avoidance and with ``{type: bbo}``.

    Attributes
    ----------
    encounter : str
        The encounter's id.
    params : dict
        Its generator parameters (relative heading [deg], horizontal miss [m], …).
    none_min_3d_m, bbo_min_3d_m : float
        Smallest 3-D separation without avoidance and with BBO [m].
    bbo_lowc : bool
        BBO's run lost DO-365 well clear.
    final_cross_track_m : float
        BBO's ownship's distance from its initial track at the end [m].
    plans : int
        BBO plans made (hand-backs not counted).
    solve_wall_s : tuple[float, ...]
        Wall time of each BBO solve [s].
    """

    encounter: str
    params: dict[str, float | str]
    none_min_3d_m: float
    bbo_min_3d_m: float
    bbo_lowc: bool
    final_cross_track_m: float
    plans: int
    solve_wall_s: tuple[float, ...]


def fly_ch4_encounters(
    count: int = 10,
    campaign: str | Path = CH4_CAMPAIGN,
    planner: dict[str, Any] | None = None,
    conflicts_only: bool = True,
) -> list[EncounterFlight]:
    """Fly the first ``count`` encounters of a ch4 campaign through the run loop, each
    without avoidance and with the BBO planner, and read the pilot's planner timing.

    Parameters
    ----------
    count : int
        Encounters (in the campaign's order).
    campaign : str or pathlib.Path
        The campaign file (relative paths from the repository root).
    planner : dict | None
        The planner section (None: ``{type: bbo}`` alone).
    conflicts_only : bool
        Only the encounters whose straight-line miss is below D_safe (the others make no
        plan).

    Returns
    -------
    list[EncounterFlight]
        One per encounter.
    """
    from harness.campaign.encounters import build_encounters
    from harness.campaign.spec import load_campaign
    from harness.campaign.task import RunTask, flown_scenario
    from harness.plan.bbo.route_search import warm_up
    from harness.run.runner import run_scenario
    from harness.scenario import load_scenario_text

    path = Path(campaign)
    if not path.is_absolute():
        path = Path(__file__).resolve().parents[2] / path
    spec = load_campaign(path)
    section = planner or {"type": "bbo"}
    warm_up()  # numba's cache loaded (or the kernels compiled) outside the timings
    out: list[EncounterFlight] = []
    for e in build_encounters(spec, path.parent):
        if len(out) == count:
            break
        miss = abs(float(e.params.get("horizontal_miss_m", 0.0)))
        d_safe = load_scenario_text(e.text, e.filename).detect.d_safe_m
        if conflicts_only and miss >= d_safe:
            continue
        runs = {}
        for method, sec in (("none", None), ("bbo", section)):
            scenario = flown_scenario(RunTask(spec.name, e, method, sec, spec.seeds[0]))
            runs[method] = run_scenario(scenario, e.text, None)
        bbo = runs["bbo"]
        (pair,) = bbo.summary.pairs
        (route,) = [r for r in bbo.summary.route if r.aircraft == scenario.aircraft[0].id]
        timing = next(iter(bbo.planner_timing.values()))
        (avoid,) = bbo.summary.avoidance
        out.append(
            EncounterFlight(
                encounter=e.id,
                params=dict(e.params),
                none_min_3d_m=runs["none"].summary.pairs[0].min_3d_m,
                bbo_min_3d_m=pair.min_3d_m,
                bbo_lowc=pair.lowc,
                final_cross_track_m=route.final_cross_track_m,
                plans=int(avoid.details.get("plans") or 0),
                solve_wall_s=tuple(timing.solve_wall_s),
            )
        )
    return out


def bench_bbo_encounters(console: Console, count: int = 10) -> int:
    """Fly ch4_geometry encounters with ``{type: bbo}`` and print the separations and the
    median and largest time per plan; returns the exit code."""
    flights = fly_ch4_encounters(count)
    for f in flights:
        p = f.params
        console.print(
            f"{f.encounter}: rel. heading {float(p['relative_heading_deg']):6.1f}°, miss "
            f"{float(p['horizontal_miss_m']):7.0f} m, Δv "
            f"{float(p['intruder.speed_change_mps']):+.0f}"
            f" m/s: min 3-D none {f.none_min_3d_m:6.0f} m, bbo {f.bbo_min_3d_m:6.0f} m"
            f"{' (LoWC)' if f.bbo_lowc else ''}; {f.plans} plans; final cross-track "
            f"{f.final_cross_track_m:6.0f} m"
        )
    times = np.array([t for f in flights for t in f.solve_wall_s])
    if times.size:
        console.print(
            f"{times.size} plans over {len(flights)} encounters: median "
            f"{np.median(times) * 1e3:.1f} ms, max {times.max() * 1e3:.1f} ms per plan"
        )
    return 0
