"""``harness weather-table``: chapter 4's four encounters and chapter 5's tracking cases in
calm air, a 10 m/s crosswind, light and moderate turbulence and ±10 % coefficient mismatch.

Each case runs in parallel (``harness.run.batch``); the table gives, over its seeds, the
smallest separation, the largest final cross-track error, and the largest RMS and peak
pitch and altitude tracking errors, roll, roll rate and saturated fraction of the ownship's
controller, and how many runs keep the ownship's limits (``harness.metrics.envelope``) and, in
chapter 4, D_safe — the issue's verdict, on which the command's exit code rests; the
scenarios' own ``expect:`` blocks (tighter, calm-air tracking bounds) are counted beside it.
Cases without random inputs (calm, crosswind, mismatch, with noise-free
sensors) fly the same run for every seed, so they run once; turbulence runs ``seeds`` seeds.
"""

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from harness.metrics.envelope import envelope_breaches
from harness.run.batch import Job, JobResult, progress_runner, run_jobs
from harness.scenario import load_scenario
from harness.scenario.model import Role
from harness.world.limits import load_limits

SCENARIOS = ("ch4_s1", "ch4_s2", "ch4_s3", "ch4_s4", "ch5_pitch_tracking", "ch5_altitude_tracking")
_COEFFICIENTS = (
    "lift", "drag", "side_force", "rolling_moment", "pitching_moment", "yawing_moment", "control",
)  # fmt: skip
START, END = "<!-- weather-table: start -->", "<!-- weather-table: end -->"


@dataclass(frozen=True)
class Condition:
    """One weather or plant condition: its name, its key on the command line
    (``--conditions``) and whether its runs depend on the seed."""

    name: str
    key: str
    random: bool


CONDITIONS = (
    Condition("calm", "calm", False),
    Condition("crosswind 10 m/s", "crosswind", False),
    Condition("light turbulence", "light", True),
    Condition("moderate turbulence", "moderate", True),
    Condition("mismatch +10 %", "mismatch+10", False),
    Condition("mismatch −10 %", "mismatch-10", False),
)
CONDITION_KEYS = tuple(c.key for c in CONDITIONS)


def overrides(condition: Condition, heading_deg: float, ownship: int) -> tuple[str, ...]:
    """The ``--set`` overrides of a condition, for an ownship (its index in ``aircraft``)
    starting on ``heading_deg``: the crosswind blows from its right, perpendicular."""
    name = condition.name
    if name == "crosswind 10 m/s":
        return (
            f"atmosphere.wind.from_deg={(heading_deg + 90.0) % 360.0:g}",
            "atmosphere.wind.speed_mps=10",
        )
    if name.endswith("turbulence"):
        return (f"atmosphere.turbulence.severity={name.split()[0]}",)
    if name.startswith("mismatch"):
        k = 1.1 if "+" in name else 0.9
        return tuple(f"aircraft.{ownship}.mismatch.{c}={k:g}" for c in _COEFFICIENTS)
    return ()


def jobs_for(
    folder: Path,
    seeds: int,
    names: tuple[str, ...] = SCENARIOS,
    conditions: tuple[str, ...] = CONDITION_KEYS,
) -> list[Job]:
    """Every run of the table, for the scenarios ``names`` and the conditions whose keys are
    ``conditions``."""
    out = []
    for name in names:
        path = folder / f"{name}.yaml"
        scenario = load_scenario(path)
        own = next((j for j, a in enumerate(scenario.aircraft) if a.role == Role.OWNSHIP), 0)
        heading = scenario.aircraft[own].initial.heading_deg
        for c in (c for c in CONDITIONS if c.key in conditions):
            sets = overrides(c, heading, own)
            for seed in range(1, seeds + 1) if c.random else (None,):
                out.append(Job(str(path), seed, sets))
    return out


def breaches(r: JobResult) -> tuple[str, ...]:
    """Why a run fails the table's verdict: it did not run, lost D_safe (it is in the
    summary's separation pairs) or passed a limit of its ownship (empty: it kept them)."""
    if r.error is not None or r.summary is None:
        return (f"did not run: {r.error}",)
    s = r.summary
    out = []
    for p in s["pairs"][:1]:
        if p["min_3d_m"] < p["loss_threshold_m"]:
            out.append(f"separation {p['min_3d_m']:.0f} m (D_safe {p['loss_threshold_m']:g} m)")
    for c in (s.get("control") or [])[:1]:
        out.extend(envelope_breaches(c, load_limits(c["model"])))
    return tuple(out)


def _cell(values: list[float], fmt: str) -> str:
    good = [v for v in values if v is not None and math.isfinite(v)]
    return format(max(good), fmt) if good else "—"


def table_rows(results: list[JobResult], names: tuple[str, ...] = SCENARIOS) -> list[str]:
    """The markdown rows, one per scenario and condition."""
    by_case: dict[tuple[str, tuple[str, ...]], list[JobResult]] = {}
    for r in results:
        by_case.setdefault((Path(r.job.path).stem, r.job.overrides), []).append(r)
    rows = []
    for name in names:
        for c in CONDITIONS:
            runs = [
                r for (n, sets), rs in by_case.items() if n == name for r in rs
                if _condition_of(sets) == c.name
            ]  # fmt: skip
            if runs:  # (a condition not chosen has no row)
                rows.append(_row(name, c, runs))
    return rows


def _condition_of(sets: tuple[str, ...]) -> str:
    if not sets:
        return "calm"
    s = sets[0]
    if s.startswith("atmosphere.wind"):
        return "crosswind 10 m/s"
    if s.startswith("atmosphere.turbulence"):
        return f"{s.split('=')[1]} turbulence"
    return "mismatch +10 %" if s.endswith("=1.1") else "mismatch −10 %"


def _row(name: str, c: Condition, runs: list[JobResult]) -> str:
    ok = [r.summary for r in runs if r.summary is not None]
    failed = sum(not r.passed for r in runs)
    sep = [p["min_3d_m"] for s in ok for p in s["pairs"][:1]]
    route = [abs(x["final_cross_track_m"]) for s in ok for x in s.get("route") or []]
    ctl: list[dict[str, Any]] = [s["control"][0] for s in ok if s.get("control")]
    cells = [
        name,
        c.name,
        str(len(runs)),
        f"{min(sep):.0f}" if sep else "—",
        _cell(route, ".1f") if name.startswith("ch4") else "—",
        _cell([x["pitch_error_rms_deg"] for x in ctl], ".3f"),
        _cell([x["pitch_error_max_deg"] for x in ctl], ".3f"),
        _cell([x["altitude_error_rms_m"] for x in ctl], ".2f"),
        _cell([x["altitude_error_max_m"] for x in ctl], ".2f"),
        _cell([x["roll_max_deg"] for x in ctl], ".1f"),
        _cell([x["roll_rate_max_dps"] for x in ctl], ".2f"),
        _cell([x["pitch_rate_max_dps"] for x in ctl], ".2f"),
        _cell([x["saturated_fraction"] for x in ctl], ".4f"),
        f"{sum(not breaches(r) for r in runs)}/{len(runs)}",
        f"{len(runs) - failed}/{len(runs)}",
    ]
    return "| " + " | ".join(cells) + " |"


HEADER = (
    "| scenario | condition | runs | min separation [m] | final cross-track [m] "
    "| pitch RMS [°] | pitch peak [°] | altitude RMS [m] | altitude peak [m] | roll max [°] "
    "| roll rate max [°/s] | pitch rate max [°/s] | saturated | limits and D_safe kept "
    "| expect passed |\n"
    "|---|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|"
)


def weather_table(
    folder: Path,
    seeds: int,
    jobs: int | None,
    out: Path | None,
    console: Any,
    names: tuple[str, ...] = SCENARIOS,
    conditions: tuple[str, ...] = CONDITION_KEYS,
) -> int:
    """Run the table and print it (and write it between the markers of ``out``).

    Parameters
    ----------
    folder : pathlib.Path
        The thesis scenarios' folder.
    seeds : int
        Seeds of each turbulence case (1 … ``seeds``).
    jobs : int | None
        Parallel runs (None: the machine's cores).
    out : pathlib.Path | None
        A markdown file whose table (between the markers) is replaced, or appended to.
    console : rich.console.Console
        Where the table is printed.
    names : tuple[str, ...]
        The scenarios (of :data:`SCENARIOS`) to run.
    conditions : tuple[str, ...]
        The conditions (keys of :data:`CONDITIONS`) to run.

    Returns
    -------
    int
        0 when every run kept its ownship's limits and (chapter 4) D_safe; 1 when some run
        flew but did not; 3 when some run could not fly at all (an error).
    """
    todo = jobs_for(folder, seeds, names, conditions)
    bar, done = progress_runner(console, len(todo), "weather table")
    with bar:
        results = run_jobs(todo, jobs, done)
    for r in results:
        why = breaches(r)
        if why:
            case = f"{Path(r.job.path).stem} ({_condition_of(r.job.overrides)}, seed {r.job.seed})"
            console.print(f"{case}: " + "; ".join(why), markup=False, highlight=False)
    text = "\n".join([HEADER, *table_rows(results, names)])
    console.print(text, markup=False, highlight=False)
    if out is not None:
        block = f"{START}\n{text}\n{END}"
        old = out.read_text(encoding="utf-8") if out.is_file() else ""
        if START in old and END in old:
            head, rest = old.split(START, 1)
            new = head + block + rest.split(END, 1)[1]
        else:
            new = old + ("\n" if old else "") + block + "\n"
        out.write_text(new, encoding="utf-8")
    if any(r.error is not None or r.summary is None for r in results):
        return 3
    return 0 if not any(breaches(r) for r in results) else 1
