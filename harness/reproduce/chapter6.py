"""Chapter 6 in ``harness reproduce``: 6.1's 2-D MDP crossing (the path error in the lenient
and the strict reading, its seed sweep and its sensitivity cells) and 6.2's 3-D MDP landing
(e_tra every way from its 60 Hz log)."""

from pathlib import Path
from typing import Any

from harness.reproduce.runs import (
    Experiment,
    closest_m,
    ownship_of,
    scenario_path,
    seeds_for,
    summary_of,
    touchdown_of,
)
from harness.run.batch import Job, JobResult

SWEEP_SEEDS = 20
EQ84_LOG_HZ = 60  # [Hz] the pilot's control rate: the log samples every control tick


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


READINGS = ("lenient", "strict")
SPREAD_KEYS = ("x_within_0_35_m_fraction", "y_within_0_8_m_fraction", "x_peak_m", "y_peak_m")
"""The path-following figures a seed sweep gives per reading."""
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
        runs = [summary_of(results, j) for j in jobs]
        tracking = [_tracking(r) for r in runs]
        o = ownship_of(runs[0])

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
                    for reading in READINGS
                    for key in SPREAD_KEYS
                },
                "closest_m": min(min(closest_m(r, o).values()) for r in runs),
                "goal_reached": sum(_goal_s(r) is not None for r in runs),
            }
        )
    return rows


_SHIPPED = "tracked, default gains, K_ds 1 s⁻¹ (the scenario as shipped)"
_SPEED_DEFAULT = "energy.gains.speed_kds_ps=0.3"  # the controller's default speed loop
FOLLOWERS = {
    "fly_by": (
        "the fly-by follower (heading steps at the 10 Hz ticks, carrot), K_ds 0.3 s⁻¹",
        ("path_following=fly_by", _SPEED_DEFAULT),
    ),
    "track_first_guess": (
        "tracked, first-guess gains (k_c 0.5, k_ci 0.02, k_a 0.3, k_ai 0.02, ω 2 rad/s),"
        " K_ds 0.3 s⁻¹",
        ("path_track.cross_track_per_s=0.5", "path_track.cross_track_integral_per_s2=0.02",
         "path_track.along_track_per_s=0.3", "path_track.along_track_integral_per_s2=0.02",
         "path_track.filter_rad_per_s=2", _SPEED_DEFAULT),
    ),
    "track_speed_default": (
        "tracked, default gains, K_ds 0.3 s⁻¹ (the controller's default speed loop)",
        (_SPEED_DEFAULT,),
    ),
}  # fmt: skip
"""Chapter 6.1 flown by other path followers than the scenario's (the tracker at its default
gains): what the tracker changed, and its gains before they were chosen."""


def _follower_rows(
    results: dict[Job, JobResult], followers: dict[str, list[Job]], shipped: list[Job]
) -> list[dict[str, Any]]:
    rows = []
    for name, jobs in (*followers.items(), ("track", shipped)):
        runs = [summary_of(results, j) for j in jobs]
        tracking = [_tracking(r) for r in runs]
        label = FOLLOWERS[name][0] if name in FOLLOWERS else _SHIPPED
        rows.append(
            {
                "follower": name,
                "label": label,
                "seeds": [r["seed"] for r in runs],
                **{
                    f"{reading}.{key}": [t[reading][key] for t in tracking]
                    for reading in READINGS
                    for key in SPREAD_KEYS
                },
            }
        )
    return rows


def ch6_1(quick: bool) -> Experiment:
    """Chapter 6.1's crossing: its path following both ways, its seed sweep, and which of
    the Aerosonde's limits holds it back (the sensitivity cells)."""
    path = scenario_path("ch6_mdp2d")
    own, base = Job(path), Job(path, None, (), False)
    seeds = [] if quick else list(range(1, SWEEP_SEEDS + 1))
    sweep = [Job(path, s) for s in seeds]
    cells = _sensitivity_jobs(path, seeds_for(quick, SWEEP_SEEDS))
    follower_seeds = seeds_for(quick, SWEEP_SEEDS)
    followers = {
        name: [Job(path, s, tuple(f"{_PILOT}{o}" for o in ovs)) for s in follower_seeds]
        for name, (_, ovs) in FOLLOWERS.items()
    }
    shipped = sweep if sweep else [Job(path, s) for s in follower_seeds]

    def collect(results: dict[Job, JobResult]) -> dict[str, Any]:
        s, b = summary_of(results, own), summary_of(results, base)
        o = ownship_of(s)
        runs = [summary_of(results, j) for j in sweep]
        per_seed = [
            {"seed": r["seed"], "closest_m": min(closest_m(r, o).values()),
             "goal_reached_s": _goal_s(r), **{
                 f"{k}.{f}": v for k, t in _tracking(r).items() for f, v in t.items()
                 if f.endswith("fraction") or f.endswith("peak_m")}}
            for r in runs
        ]  # fmt: skip
        return {
            "scenario": "ch6_mdp2d",
            "seed": s["seed"],
            "tracking": _tracking(s),
            "closest_m": closest_m(s, o),
            "closest_without_planner_m": closest_m(b, o),
            "goal_reached_s": _goal_s(s),
            "sweep": per_seed,
            "sensitivity": _sensitivity(results, cells),
            "followers": _follower_rows(results, followers, shipped),
        }

    extra = [j for js in followers.values() for j in js] + [j for j in shipped if j not in sweep]
    jobs = [own, base, *sweep, *(j for c in cells.values() for j in c), *extra]
    return Experiment("ch6_1", "Chapter 6.1: the 2-D MDP crossing", jobs, collect)


def ch6_2(quick: bool, log_dir: Path) -> Experiment:
    """Chapter 6.2's landing: e_tra every way, from its 60 Hz log."""
    path = scenario_path("ch6_mdp3d_landing")
    own = Job(path, None, (f"rates.log_hz={EQ84_LOG_HZ}",), True, str(log_dir))
    base = Job(path, None, (), False)

    def collect(results: dict[Job, JobResult]) -> dict[str, Any]:
        from harness.replay.control_metrics import (
            THESIS_E_TRA_DEG,
            control_metrics,
            read_control_channels,
        )
        from harness.replay.eq84 import eq84_figures

        s, b = summary_of(results, own), summary_of(results, base)
        o = ownship_of(s)
        log = log_dir / f"{results[own].name}.mcap"
        channels = read_control_channels(log)
        e_tra = eq84_figures(control_metrics(channels[o]), THESIS_E_TRA_DEG[results[own].name])
        control = s["control"][0]
        return {
            "scenario": results[own].name,
            "seed": s["seed"],
            "log_hz": EQ84_LOG_HZ,
            "e_tra_deg": e_tra,
            "closest_m": closest_m(s, o),
            "closest_without_planner_m": closest_m(b, o),
            "landing": touchdown_of(s),
            "roll_max_deg": control["roll_max_deg"],
            "elevator_deg": [control["elevator_min_deg"], control["elevator_max_deg"]],
            "aileron_max_deg": control["aileron_max_deg"],
            "rudder_max_deg": control["rudder_max_deg"],
            "throttle_deg": [control["throttle_min_deg"], control["throttle_max_deg"]],
            "saturated_fraction": control["saturated_fraction"],
        }

    return Experiment("ch6_2", "Chapter 6.2: the 3-D MDP landing", [own, base], collect)
