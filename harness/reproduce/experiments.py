"""The thesis's experiments as runs: which scenarios, seeds and settings each flies, and the
figures it reads from them.

Every experiment is a list of :class:`~harness.run.batch.Job` and a function from their
results to a JSON-ready dict. Jobs that two experiments share (chapter 5's BBO landing is also
one of the landings) are flown once.

- **ch4**: Table 4.1 — the four chapter 4 scenarios at their own seed with and without sense
  and avoid (closest approach, ρ, the turn ψ*); and the same four with ADS-B noise, latency
  and loss (``scenarios/thesis/sensor_noise.set``) over ``NOISE_SEEDS`` seeds.
- **ch5**: the pitch and altitude tracking cases with and without measurement noise
  (tracking errors, actuator ranges, saturation: the thesis's claims are qualitative), and
  the BBO landing at its own seed with and without the planner (closest approach per Cessna,
  the touchdown).
- **ch6_1**: the 2-D MDP crossing at its own seed, with and without the planner: the path
  following in the lenient and the strict reading (:mod:`harness.metrics.timed_tracking`),
  the closest approaches, the goal; and the same over ``SWEEP_SEEDS`` seeds.
- **ch6_2**: the 3-D MDP landing at its own seed with its log at the pilot's 60 Hz: e_tra
  every way (:mod:`harness.replay.eq84`), the closest approaches with and without the
  planner, the touchdown.
- **landings**: each landing scenario over ``LANDING_SEEDS`` seeds with its noise: aim-point
  distance, sink rate and centreline offset per seed, against the autoland box.
"""

import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from harness.catalog import find_scenario
from harness.run.batch import Job, JobResult

CH4 = ("ch4_s1", "ch4_s2", "ch4_s3", "ch4_s4")
CH4_MORE = ("ch4_sequential", "ch4_simultaneous")
"""Chapter 4's scenario 1 with a second intruder: one after the other, and both at once."""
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
LANDINGS = ("ch5_bbo_landing", "ch6_mdp3d_landing", "rcam_landing")
EQ84_LOG_HZ = 60  # [Hz] the pilot's control rate: the log samples every control tick

NOISE_SEEDS = 10
SWEEP_SEEDS = 20
LANDING_SEEDS = 20
VARIANT_SEEDS = 5

NOISE_SET = (
    "link.sensor.pos_sigma_m=10",
    "link.sensor.vel_sigma_mps=1.5",
    "link.sensor.att_sigma_rad=0.01",
    "link.sensor.latency_s=0.2",
    "link.sensor.drop_prob=0.02",
)
"""ADS-B noise, latency and loss for chapter 4 (the settings of ``sensor_noise.set``)."""


@dataclass(frozen=True)
class Experiment:
    """One experiment: its jobs and how its figures are read from their results.

    Attributes
    ----------
    name : str
        Key in ``results.json``.
    title : str
        What it reproduces.
    jobs : list[Job]
        The runs it needs.
    collect : callable
        ``collect(results)`` → its figures, ``results`` mapping each job to its result.
    """

    name: str
    title: str
    jobs: list[Job]
    collect: Callable[[dict[Job, JobResult]], dict[str, Any]]


def _path(name: str) -> str:
    return str(find_scenario(name))


def _seeds(quick: bool, n: int) -> list[int]:
    return [1] if quick else list(range(1, n + 1))


def _summary(results: dict[Job, JobResult], job: Job) -> dict[str, Any]:
    r = results[job]
    if r.summary is None or r.error is not None:
        raise RuntimeError(f"{r.name} (seed {job.seed}): {r.error}")
    return r.summary


def _closest(summary: dict[str, Any], ownship: str) -> dict[str, float]:
    """Closest approach [m] to each intruder."""
    out = {}
    for p in summary["pairs"]:
        if ownship in (p["a"], p["b"]):
            out[p["b"] if p["a"] == ownship else p["a"]] = p["min_3d_m"]
    return out


def _ownship(summary: dict[str, Any]) -> str:
    avoid = summary.get("avoidance") or []
    if avoid:
        return str(avoid[0]["aircraft"])
    return str(summary["control"][0]["aircraft"])


def _landing(summary: dict[str, Any]) -> dict[str, Any] | None:
    d = summary.get("landing")
    if not d:
        return None
    keys = ("t_s", "aim_point_distance_m", "sink_rate_mps", "centreline_offset_m", "outcome")
    return {k: d[k] for k in keys}


def ch4(quick: bool) -> Experiment:
    """Table 4.1 and its noise sweep."""
    table = [Job(_path(n), None, (), avoid) for n in CH4 for avoid in (True, False)]
    table += [Job(_path(n), None, (), avoid) for n in CH4_MORE for avoid in (True, False)]
    seeds = _seeds(quick, NOISE_SEEDS)
    noisy = [Job(_path(n), s, NOISE_SET) for n in CH4 for s in seeds]

    def collect(results: dict[Job, JobResult]) -> dict[str, Any]:
        rows = {}
        for n in CH4:
            with_sa = _summary(results, Job(_path(n), None, (), True))
            without = _summary(results, Job(_path(n), None, (), False))
            avoid = (with_sa.get("avoidance") or [{}])[0]
            details = avoid.get("details") or {}
            own = _ownship(with_sa)
            route = next(r for r in with_sa["route"] if r["aircraft"] == own)
            control = next(c for c in with_sa["control"] if c["aircraft"] == own)
            rows[n] = {
                "seed": with_sa["seed"],
                "with_sa_m": with_sa["pairs"][0]["min_3d_m"],
                "without_sa_m": without["pairs"][0]["min_3d_m"],
                "rho": details.get("rho"),
                "first_turn_deg": avoid.get("first_turn_deg"),
                "psi_star_deg": details.get("psi_star_deg"),
                "expect_met": results[Job(_path(n), None, (), True)].passed,
                "final_cross_track_m": route["final_cross_track_m"],
                "final_heading_error_deg": math.degrees(route["final_heading_error_rad"]),
                "roll_max_deg": control["roll_max_deg"],
                "roll_rate_max_dps": control["roll_rate_max_dps"],
                "airspeed_mps": [control["airspeed_min_mps"], control["airspeed_max_mps"]],
                "saturated_fraction": control["saturated_fraction"],
            }
        noise = {
            n: {
                "seeds": seeds,
                "min_3d_m": [
                    _summary(results, Job(_path(n), s, NOISE_SET))["pairs"][0]["min_3d_m"]
                    for s in seeds
                ],
                "expect_met": [results[Job(_path(n), s, NOISE_SET)].passed for s in seeds],
            }
            for n in CH4
        }
        more = {}
        for n in CH4_MORE:
            with_sa = _summary(results, Job(_path(n), None, (), True))
            without = _summary(results, Job(_path(n), None, (), False))
            own = _ownship(with_sa)
            avoid = (with_sa.get("avoidance") or [{}])[0]
            route = next(r for r in with_sa["route"] if r["aircraft"] == own)
            more[n] = {
                "seed": with_sa["seed"],
                "closest_m": _closest(with_sa, own),
                "closest_without_sa_m": _closest(without, own),
                "phases": avoid.get("phases") or [],
                "psi_star_deg": (avoid.get("details") or {}).get("psi_star_deg"),
                "first_turn_deg": avoid.get("first_turn_deg"),
                "final_cross_track_m": route["final_cross_track_m"],
                "final_heading_error_deg": math.degrees(route["final_heading_error_rad"]),
                "expect_met": results[Job(_path(n), None, (), True)].passed,
            }
        return {
            "table_4_1": rows,
            "more": more,
            "noise": {"settings": list(NOISE_SET), "runs": noise},
        }

    return Experiment("ch4", "Chapter 4: Table 4.1 and its noise sweep", table + noisy, collect)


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
    tracking = [Job(_path(n)) for n in CH5_TRACKING]
    bbo = [Job(_path("ch5_bbo_landing"), None, (), avoid) for avoid in (True, False)]

    def collect(results: dict[Job, JobResult]) -> dict[str, Any]:
        cases = {}
        for n in CH5_TRACKING:
            s = _summary(results, Job(_path(n)))
            cases[n] = {"seed": s["seed"], **_control(s)}
        with_sa, without = (_summary(results, j) for j in bbo)
        own = _ownship(with_sa)
        return {
            "tracking": cases,
            "bbo_landing": {
                "seed": with_sa["seed"],
                "closest_m": _closest(with_sa, own),
                "closest_without_planner_m": _closest(without, own),
                "landing": _landing(with_sa),
                "plans": (with_sa.get("avoidance") or [{}])[0].get("plans"),
            },
        }

    return Experiment("ch5", "Chapter 5: tracking and the BBO landing", tracking + bbo, collect)


def _tracking(summary: dict[str, Any]) -> dict[str, Any]:
    """Lenient and strict path-following figures (contract keys included)."""
    (lenient,) = summary["path_tracking"]
    (strict,) = summary["path_tracking_strict"]
    xy = strict["xy"]

    def reading(t: dict[str, Any]) -> dict[str, Any]:
        return {
            "x_within_0_35_m_fraction": t["x_within_fraction"],
            "y_within_0_8_m_fraction": t["y_within_fraction"],
            "x_peak_m": t["x_peak_m"],
            "y_peak_m": t["y_peak_m"],
            "x_sum_m": t["x_sum_m"],
            "y_sum_m": t["y_sum_m"],
            "x_rms_m": t["x_rms_m"],
            "y_rms_m": t["y_rms_m"],
            "samples": t["samples"],
            "duration_s": t["duration_s"],
        }

    return {
        "lenient": reading(lenient),
        "strict": {
            **reading(xy),
            **{
                k: strict[k]
                for k in (
                    "along_peak_m",
                    "cross_peak_m",
                    "along_rms_m",
                    "cross_rms_m",
                    "along_final_m",
                    "plans",
                )
            },
        },
    }


def _goal_s(summary: dict[str, Any]) -> float | None:
    goals = summary.get("goals") or []
    return goals[0]["reached_s"] if goals else None


CELL_OVERRIDES = {20: ("cells=[40, 40]", "cell_m=20"), 40: ("cells=[20, 20]", "cell_m=40")}
ROLL_OVERRIDES = {25: (f"path_limit_fraction={25 / 45:.6f}",), 45: ("path_limit_fraction=1",)}
NOISE_OVERRIDES = {True: ("energy.noise.enabled=true",), False: ("energy.noise.enabled=false",)}
"""Chapter 6.1's sensitivity cells: the grid's cell (the same 800 m area), the roll limit the
path's turns are smoothed to (of the Aerosonde's 45°), the measurement noise on or off."""
_PILOT = "aircraft.0.pilot."


def _sensitivity_jobs(path: str, seeds: list[int]) -> dict[tuple[int, int, bool], list[Job]]:
    cells = {}
    for cell, grid in CELL_OVERRIDES.items():
        for roll, smoothing in ROLL_OVERRIDES.items():
            for noise, sensed in NOISE_OVERRIDES.items():
                overrides = (
                    *(f"{_PILOT}planner.{o}" for o in grid),
                    *(f"{_PILOT}{o}" for o in (*smoothing, *sensed)),
                )
                cells[cell, roll, noise] = [Job(path, s, overrides) for s in seeds]
    return cells


def _sensitivity(
    results: dict[Job, JobResult], cells: dict[tuple[int, int, bool], list[Job]]
) -> list[dict[str, Any]]:
    import statistics

    rows = []
    for (cell, roll, noise), jobs in cells.items():
        runs = [_summary(results, j) for j in jobs]
        tracking = [_tracking(r) for r in runs]
        o = _ownship(runs[0])

        def median(reading: str, key: str, tracking: list[dict[str, Any]] = tracking) -> float:
            return statistics.median(t[reading][key] for t in tracking)

        rows.append(
            {
                "cell_m": cell,
                "roll_limit_deg": roll,
                "noise": noise,
                "seeds": [r["seed"] for r in runs],
                **{
                    f"{reading}.{key}": median(reading, key)
                    for reading in ("lenient", "strict")
                    for key in (
                        "x_within_0_35_m_fraction",
                        "y_within_0_8_m_fraction",
                        "x_peak_m",
                        "y_peak_m",
                    )
                },
                "closest_m": min(min(_closest(r, o).values()) for r in runs),
                "goal_reached": sum(_goal_s(r) is not None for r in runs),
            }
        )
    return rows


def ch6_1(quick: bool) -> Experiment:
    """Chapter 6.1's crossing: its path following both ways, its seed sweep, and which of
    the Aerosonde's limits holds it back (the sensitivity cells)."""
    path = _path("ch6_mdp2d")
    own, base = Job(path), Job(path, None, (), False)
    seeds = [] if quick else list(range(1, SWEEP_SEEDS + 1))
    sweep = [Job(path, s) for s in seeds]
    cells = _sensitivity_jobs(path, _seeds(quick, SWEEP_SEEDS))

    def collect(results: dict[Job, JobResult]) -> dict[str, Any]:
        s, b = _summary(results, own), _summary(results, base)
        o = _ownship(s)
        runs = [_summary(results, j) for j in sweep]
        per_seed = [
            {"seed": r["seed"], "closest_m": min(_closest(r, o).values()),
             "goal_reached_s": _goal_s(r), **{
                 f"{k}.{f}": v for k, t in _tracking(r).items() for f, v in t.items()
                 if f.endswith("fraction") or f.endswith("peak_m")}}
            for r in runs
        ]  # fmt: skip
        return {
            "scenario": "ch6_mdp2d",
            "seed": s["seed"],
            "tracking": _tracking(s),
            "closest_m": _closest(s, o),
            "closest_without_planner_m": _closest(b, o),
            "goal_reached_s": _goal_s(s),
            "sweep": per_seed,
            "sensitivity": _sensitivity(results, cells),
        }

    jobs = [own, base, *sweep, *(j for c in cells.values() for j in c)]
    return Experiment("ch6_1", "Chapter 6.1: the 2-D MDP crossing", jobs, collect)


def ch6_2(quick: bool, log_dir: Path) -> Experiment:
    """Chapter 6.2's landing: e_tra every way, from its 60 Hz log."""
    path = _path("ch6_mdp3d_landing")
    own = Job(path, None, (f"rates.log_hz={EQ84_LOG_HZ}",), True, str(log_dir))
    base = Job(path, None, (), False)

    def collect(results: dict[Job, JobResult]) -> dict[str, Any]:
        from harness.replay.control_metrics import (
            THESIS_E_TRA_DEG,
            control_metrics,
            read_control_channels,
        )
        from harness.replay.eq84 import eq84_figures

        s, b = _summary(results, own), _summary(results, base)
        o = _ownship(s)
        log = log_dir / f"{results[own].name}.mcap"
        channels = read_control_channels(log)
        e_tra = eq84_figures(control_metrics(channels[o]), THESIS_E_TRA_DEG[results[own].name])
        control = s["control"][0]
        return {
            "scenario": results[own].name,
            "seed": s["seed"],
            "log_hz": EQ84_LOG_HZ,
            "e_tra_deg": e_tra,
            "closest_m": _closest(s, o),
            "closest_without_planner_m": _closest(b, o),
            "landing": _landing(s),
            "roll_max_deg": control["roll_max_deg"],
            "elevator_deg": [control["elevator_min_deg"], control["elevator_max_deg"]],
            "aileron_max_deg": control["aileron_max_deg"],
            "rudder_max_deg": control["rudder_max_deg"],
            "throttle_deg": [control["throttle_min_deg"], control["throttle_max_deg"]],
            "saturated_fraction": control["saturated_fraction"],
        }

    return Experiment("ch6_2", "Chapter 6.2: the 3-D MDP landing", [own, base], collect)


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
    jobs = [Job(_path(n), s) for n in LANDINGS for s in seeds[n]]
    variant_seeds = [] if quick else list(range(1, VARIANT_SEEDS + 1))
    variants = {
        v: {n: [Job(_path(n), s, tuple(f"{APPROACH_AT[n]}.{o}" for o in overrides))
                for s in variant_seeds] for n in LANDINGS}
        for v, overrides in VARIANTS.items()
    }  # fmt: skip
    jobs += [j for v in variants.values() for js in v.values() for j in js]

    def collect(results: dict[Job, JobResult]) -> dict[str, Any]:
        out = _landings(results, {n: [Job(_path(n), s) for s in seeds[n]] for n in LANDINGS})
        if variant_seeds:
            out["variants"] = {v: _landings(results, flown) for v, flown in variants.items()}
        return out

    return Experiment("landings", "Landings: 20 seeds of each with its noise", jobs, collect)


def _landings(results: dict[Job, JobResult], jobs: dict[str, list[Job]]) -> dict[str, Any]:
    """Per scenario, per seed: the touchdown figures."""
    from harness.scenario import load_scenario

    out: dict[str, Any] = {}
    for n, flown in jobs.items():
        runs = [_summary(results, j) for j in flown]
        lands = [_landing(r) or {} for r in runs]
        runway = {r.id: r for r in load_scenario(_path(n)).runways}
        touched = {d.get("runway") for d in (r.get("landing") or {} for r in runs)}
        aims = {runway[t].aim_point_m for t in touched if t in runway}
        out[n] = {
            "aim_point_m": aims.pop() if len(aims) == 1 else None,
            "seeds": [r["seed"] for r in runs],
            "outcome": [d.get("outcome") for d in lands],
            "aim_point_distance_m": [d.get("aim_point_distance_m") for d in lands],
            "sink_rate_mps": [d.get("sink_rate_mps") for d in lands],
            "centreline_offset_m": [d.get("centreline_offset_m") for d in lands],
            "closest_m": [_closest(r, _ownship(r)) for r in runs],
        }
    return out


def experiments(quick: bool, log_dir: Path) -> list[Experiment]:
    """Every experiment, in the thesis's order."""
    return [ch4(quick), ch5(quick), ch6_1(quick), ch6_2(quick, log_dir), landings(quick)]


NAMES = ("ch4", "ch5", "ch6_1", "ch6_2", "landings")
"""The experiments' names, as ``--only`` takes them."""
