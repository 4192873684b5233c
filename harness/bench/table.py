"""``harness bench``: the speed targets of the loop, the all-pairs CPA and start-up, one table.

Each row is a target, the figure recorded before the speed work (the baseline, from the
profile that set the targets: measured then, not now), the figure measured now, the ratio of
measured to target and whether the target is met. ``--json`` prints the same rows.

The targets (all on the 2-core reference machine):

* chapter 4 scenario 1 with its log at least 150× real time, at least 200× without it;
* ``harness bench`` of that scenario at most 4× bare JSBSim, the head-on pair at most 1.5×,
  against the fair baseline of :mod:`harness.bench.loop`;
* ``closest_approach_all_pairs`` at N = 1000 in at most 5 ms (more than 100× BlueSky's
  Python detection, about 600 ms there); N = 10 000 reported;
* per-run start-up (imports, model load, trim) reported;

and, measured as a user measures them (issue "speed, second step"):

* ``harness run ch4_s1`` as a whole process (start-up, run, log, end) at least 100× real
  time, 130× with ``--no-log``;
* the loop at most 3× ``FGFDMExec.run()`` alone on ch4_s1, 1.5× on the head-on pair, with the
  fair baseline (the property traffic) beside it;
* start-up of ``harness run NAME`` before its first step at most 0.4 s (a 0.01 s run as a
  process), ``harness --help`` and ``harness scenarios`` at most 0.3 s each;
* ``thesis_3d_problem().solve()`` at most 0.3 s;
* a campaign (``ch4_geometry_ci``, 2 workers) at most 3.5× ``FGFDMExec.run()`` per simulated
  second (wall × workers ÷ simulated seconds).
"""

import datetime
import os
import platform
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import jsbsim

import harness
from harness.bench.loop import (
    LoopTiming,
    bare_run_only,
    bare_stepping,
    fdm_in_loop,
    harness_loop,
    process_wall_s,
    startup,
)
from harness.catalog import find_scenario
from harness.compiled import statuses
from harness.scenario import load_scenario

CH4_SCENARIO = "thesis/ch4_s1"
HEAD_ON_SCENARIO = "encounters/head_on"
CPA_N = 1000
CPA_LARGE_N = 10_000
# Published by the profile that set the targets (not measured here): BlueSky's all-pairs
# state-based detection at N = 1000 on the same machine.
BLUESKY_PYTHON_MS = 600.0  # [ms]
BLUESKY_CPP_MS = 380.0  # [ms]


@dataclass(frozen=True)
class BenchRow:
    """One target of the table.

    Attributes
    ----------
    key : str
        Stable identifier (for ``--json`` readers).
    what : str
        What is measured.
    unit : str
        Unit of ``measured`` and ``target``: ``x real time``, ``x bare``, ``ms`` or ``s``.
    measured : float
        The figure measured now.
    target : float | None
        The target value; None for a figure that is only reported.
    at_least : bool
        True when the target is a floor (measured ≥ target passes), False for a ceiling.
    baseline : str
        The figure recorded before the speed work, as text with its unit ("" when there is
        none, or when the row's scenario is not the shipped one the figure was of).
    """

    key: str
    what: str
    unit: str
    measured: float
    target: float | None = None
    at_least: bool = False
    baseline: str = ""

    @property
    def ratio(self) -> float | None:
        """Measured over target (None when only reported)."""
        return None if self.target is None else self.measured / self.target

    @property
    def passed(self) -> bool | None:
        """The target is met (None when only reported)."""
        if self.target is None:
            return None
        return self.measured >= self.target if self.at_least else self.measured <= self.target

    def to_json(self) -> dict[str, Any]:
        """The row as a JSON-ready dict (with ``ratio`` and ``passed``)."""
        return {**asdict(self), "ratio": self.ratio, "passed": self.passed}


ProgressFn = Callable[[str], None]


LOOP_REPEATS = 2  # best of this many: one run on a shared machine can lose tens of percent


def _best(measure: Callable[[], LoopTiming]) -> LoopTiming:
    """The fastest of ``LOOP_REPEATS`` timings of the same loop."""
    return min((measure() for _ in range(LOOP_REPEATS)), key=lambda t: t.wall_s)


def _loop_rows(
    tag: str, label: str, path: Path, progress: ProgressFn, with_rtf: bool
) -> list[BenchRow]:
    scenario = load_scenario(path)
    text = path.read_text(encoding="utf-8")
    progress(f"{label}: bare JSBSim")
    bare = _best(lambda: bare_stepping(scenario))
    progress(f"{label}: harness with its log")
    logged = _best(lambda: harness_loop(scenario, text, with_log=True))
    # The recorded baselines are of the shipped scenarios; another scenario has none.
    default = find_scenario(CH4_SCENARIO if with_rtf else HEAD_ON_SCENARIO)
    shipped = path.resolve() == default.resolve()
    rows = []
    if with_rtf:
        progress(f"{label}: harness without a log")
        unlogged = _best(lambda: harness_loop(scenario, text, with_log=False))
        rows += [
            BenchRow(f"{tag}_log_rtf", f"{label} with log", "x real time",
                     logged.real_time_factor, 150.0, True, "40×" if shipped else ""),
            BenchRow(f"{tag}_nolog_rtf", f"{label} without log", "x real time",
                     unlogged.real_time_factor, 200.0, True, "48×" if shipped else ""),
        ]  # fmt: skip
    progress(f"{label}: FGFDMExec.run() alone")
    run_only = _best(lambda: bare_run_only(scenario))
    progress(f"{label}: JSBSim's steps inside the loop")
    in_loop = _best(lambda: fdm_in_loop(scenario, text))
    target, baseline = (4.0, "21–27×") if with_rtf else (1.5, "3.5–4.6×")
    floor_target, floor_baseline = (3.0, "12×") if with_rtf else (1.5, "")
    rows += [
        BenchRow(f"{tag}_run_only_rtf", f"{label} FGFDMExec.run() alone", "x real time",
                 run_only.real_time_factor),
        BenchRow(f"{tag}_vs_run_only", f"{label} harness with log / FGFDMExec.run() alone",
                 "x bare", logged.wall_s / run_only.wall_s, floor_target, False,
                 floor_baseline if shipped else ""),
        BenchRow(f"{tag}_bare_rtf", f"{label} bare JSBSim (fair)", "x real time",
                 bare.real_time_factor),
        BenchRow(f"{tag}_bare_us", f"{label} bare JSBSim per aircraft-step", "µs",
                 bare.us_per_aircraft_step),
        BenchRow(f"{tag}_ratio", f"{label} harness with log / bare", "x bare",
                 logged.wall_s / bare.wall_s, target, False, baseline if shipped else ""),
        BenchRow(f"{tag}_fdm_in_loop_us", f"{label} JSBSim's steps inside the loop, per "
                 "aircraft-step", "µs", in_loop.us_per_aircraft_step),
        BenchRow(f"{tag}_fdm_in_loop_vs_alone", f"{label} JSBSim's steps inside the loop / "
                 "FGFDMExec.run() alone", "x bare",
                 in_loop.us_per_aircraft_step / run_only.us_per_aircraft_step),
    ]  # fmt: skip
    return rows


def _cpa_rows(n: int, large_n: int, progress: ProgressFn) -> list[BenchRow]:
    from harness.bench.cpa import time_all_pairs_s

    progress(f"all-pairs CPA, N = {n}")
    small = time_all_pairs_s(n, budget_s=2.0)  # best of many: a shared machine is noisy
    kernel_ms = 1e3 * small["kernel_s"]
    rows = [
        BenchRow("cpa_kernel_ms", f"all-pairs CPA N = {n}", "ms", kernel_ms, 5.0, False,
                 "45–50 ms" if n == CPA_N else ""),
        BenchRow("cpa_compact_ms", f"pairs in conflict N = {n}", "ms",
                 1e3 * small["compact_s"]),
    ]  # fmt: skip
    if "reference_s" in small:
        rows.append(
            BenchRow("cpa_reference_ms", f"numpy reference N = {n}", "ms",
                     1e3 * small["reference_s"])
        )  # fmt: skip
    if n == CPA_N:  # BlueSky's figure is of N = 1000
        rows.append(
            BenchRow("cpa_vs_bluesky", f"BlueSky Python ({BLUESKY_PYTHON_MS:g} ms) / kernel",
                     "x", BLUESKY_PYTHON_MS / kernel_ms, 100.0, True)
        )  # fmt: skip
    progress(f"all-pairs CPA, N = {large_n}")
    large = time_all_pairs_s(large_n, budget_s=2.0)
    rows += [
        BenchRow("cpa_large_kernel_ms", f"all-pairs CPA N = {large_n}", "ms",
                 1e3 * large["kernel_s"]),
        BenchRow("cpa_large_compact_ms", f"pairs in conflict N = {large_n}", "ms",
                 1e3 * large["compact_s"]),
    ]  # fmt: skip
    return rows


def _startup_rows(path: Path, progress: ProgressFn) -> list[BenchRow]:
    progress("start-up")
    s = startup(load_scenario(path), path.read_text(encoding="utf-8"))
    return [
        BenchRow("startup_imports_s", "start-up: imports (once per process)", "s", s.imports_s),
        BenchRow("startup_model_load_s", "start-up: model load (all aircraft)", "s",
                 s.model_load_s),
        BenchRow("startup_trim_s", "start-up: trim (all aircraft)", "s", s.trim_s),
        BenchRow("startup_run_setup_s", "start-up: run set-up (world, pilots, link)", "s",
                 s.run_setup_s),
        BenchRow("campaign_task_s", "campaign task set-up (with its parse)", "s",
                 s.campaign_task_s),
    ]  # fmt: skip


def _process_rows(path: Path, sim_s: float, progress: ProgressFn) -> list[BenchRow]:
    import tempfile

    shipped = path.resolve() == find_scenario(CH4_SCENARIO).resolve()
    name = path.stem if shipped else str(path)  # a user runs the shipped one by its name
    progress(f"harness run {name} as a process")
    with tempfile.TemporaryDirectory() as tmp:
        logged = process_wall_s("run", name, "--out", f"{tmp}/run.mcap", "--force", repeats=3)
    unlogged = process_wall_s("run", name, "--no-log", repeats=3)
    progress("start-up as a process")
    first_step = process_wall_s("run", name, "--no-log", "--set", "duration_s=0.01", repeats=5)
    help_s = process_wall_s("--help", repeats=5)
    listing = process_wall_s("scenarios", repeats=5)
    return [
        BenchRow("ch4_process_rtf", f"harness run {name} (process, with log)", "x real time",
                 sim_s / logged, 100.0, True, "30–34×" if shipped else ""),
        BenchRow("ch4_process_nolog_rtf", f"harness run {name} --no-log (process)",
                 "x real time", sim_s / unlogged, 130.0, True),
        BenchRow("startup_process_s", f"harness run {name}: start-up to the first step "
                 "(a 0.01 s run)", "s", first_step, 0.4, False, "1.2–1.3 s" if shipped else ""),
        BenchRow("help_s", "harness --help (process)", "s", help_s, 0.3),
        BenchRow("scenarios_s", "harness scenarios (process)", "s", listing, 0.3),
    ]  # fmt: skip


def _solve_rows(progress: ProgressFn) -> list[BenchRow]:
    import time

    from harness.plan.mdp import thesis_3d_problem

    progress("thesis_3d_problem().solve()")
    problem = thesis_3d_problem()
    t0 = time.perf_counter()
    first = problem.solve()
    first_s = time.perf_counter() - t0
    best = float("inf")
    for _ in range(3):
        t0 = time.perf_counter()
        problem.solve()
        best = min(best, time.perf_counter() - t0)
    return [
        BenchRow("mdp3d_solve_s", f"thesis_3d_problem().solve() ({first.method})", "s", best,
                 0.3, False, "24 s"),
        BenchRow("mdp3d_solve_first_s", "the same, first call (compiled code loaded)", "s",
                 first_s),
    ]  # fmt: skip


def _sampler_rows(progress: ProgressFn) -> list[BenchRow]:
    import time

    import numpy as np

    from harness.encounters import CORRELATED
    from harness.encounters.model_file import read_model
    from harness.encounters.sampler import sample

    progress("encounter-model sampler")
    model = read_model(CORRELATED)
    rng = np.random.default_rng(0)
    sample(model, 1000, rng)
    n, best = 50_000, float("inf")
    for _ in range(3):
        t0 = time.perf_counter()
        sample(model, n, rng)
        best = min(best, time.perf_counter() - t0)
    return [
        BenchRow("encounter_samples_per_s", "correlated encounter samples per second "
                 "(50 s each, one core)", "/s", n / best, 20_000.0, True),
    ]  # fmt: skip


CAMPAIGN = "ch4_geometry_ci"
CAMPAIGN_WORKERS = 2


def _campaign_rows(progress: ProgressFn) -> list[BenchRow]:
    import tempfile
    import time

    from harness.campaign.dataset import read_rows
    from harness.campaign.engine import campaign_tasks, run_campaign
    from harness.campaign.spec import load_campaign
    from harness.campaign.task import flown_scenario
    from harness.catalog import find_campaign

    path = find_campaign(CAMPAIGN)
    spec = load_campaign(path)
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "campaign"
        first = flown_scenario(campaign_tasks(spec, path, out)[0])
        progress(f"campaign {CAMPAIGN}: FGFDMExec.run() alone on its first encounter")
        bare = _best(lambda: bare_run_only(first))
        progress(f"campaign {CAMPAIGN} on {CAMPAIGN_WORKERS} workers")
        t0 = time.perf_counter()
        outcome = run_campaign(spec, path, out, workers=CAMPAIGN_WORKERS)
        wall = time.perf_counter() - t0
        sim = sum(s or 0.0 for s in read_rows(out).column("sim_s").to_pylist())
    per_sim = wall * max(outcome.workers, 1) / sim
    bare_per_sim = bare.wall_s / bare.sim_s
    return [
        BenchRow("campaign_s_per_sim_s", f"campaign {CAMPAIGN}: wall × workers / simulated",
                 "s", per_sim),
        BenchRow("campaign_vs_run_only", f"campaign {CAMPAIGN} / FGFDMExec.run() alone, per "
                 "simulated second", "x bare", per_sim / bare_per_sim, 3.5, False, "18.5×"),
    ]  # fmt: skip


def measure(
    ch4_path: Path,
    head_on_path: Path,
    cpa_n: int = CPA_N,
    cpa_large_n: int = CPA_LARGE_N,
    progress: ProgressFn | None = None,
    campaign: bool = True,
) -> list[BenchRow]:
    """Every row of the table, measured now (a few minutes with the shipped scenarios).

    Parameters
    ----------
    ch4_path, head_on_path : pathlib.Path
        The chapter 4 scenario and the head-on pair.
    cpa_n, cpa_large_n : int
        Aircraft counts of the all-pairs CPA rows.
    progress : callable, optional
        Called with what is being measured next.
    campaign : bool
        Also fly the campaign of the campaign row (a minute or two); False leaves it out.
    """
    say = progress or (lambda _: None)
    rows = [
        *_loop_rows("ch4", ch4_path.stem, ch4_path, say, with_rtf=True),
        *_loop_rows("head_on", head_on_path.stem, head_on_path, say, with_rtf=False),
        *_cpa_rows(cpa_n, cpa_large_n, say),
        *_startup_rows(ch4_path, say),
    ]
    sim_s = load_scenario(ch4_path).duration_s
    rows += [*_process_rows(ch4_path, sim_s, say), *_solve_rows(say), *_sampler_rows(say)]
    if campaign:
        rows += _campaign_rows(say)
    return rows


def machine() -> dict[str, Any]:
    """Where and when the table was measured: date, cores, load, versions."""
    load = os.getloadavg() if hasattr(os, "getloadavg") else (float("nan"),) * 3
    return {
        "date_utc": datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%d %H:%M"),
        "cpus": os.cpu_count(),
        "load_average_1_5_15": [round(x, 2) for x in load],
        "python": platform.python_version(),
        "jsbsim": jsbsim.__version__,
        "harness": harness.__version__,
        "compiled_steps": statuses(),
    }


def _fmt(value: float | None, unit: str) -> str:
    if value is None:
        return ""
    if unit == "s":
        return f"{value:.3f} s"
    if unit == "ms":
        return f"{value:.2f} ms"
    if unit == "µs":
        return f"{value:.1f} µs"
    if unit == "/s":
        return f"{value:,.0f}/s"
    return f"{value:.1f}×" if value < 100 else f"{value:.0f}×"


def table_rows(rows: list[BenchRow]) -> list[tuple[str, str, str, str, str, str]]:
    """The table as text cells: what, target, baseline, measured, measured/target, pass."""
    out = []
    for r in rows:
        target = (
            "reported"
            if r.target is None
            else f"{'≥' if r.at_least else '≤'} " + _fmt(r.target, r.unit)
        )
        ratio = "" if r.ratio is None else f"{r.ratio:.2f}"
        verdict = "" if r.passed is None else ("pass" if r.passed else "FAIL")
        out.append((r.what, target, r.baseline, _fmt(r.measured, r.unit), ratio, verdict))
    return out


def to_json(rows: list[BenchRow]) -> dict[str, Any]:
    """The table as JSON: the machine, the rows, BlueSky's published figures."""
    return {
        "machine": machine(),
        "baseline_note": "baseline: the figures recorded before the speed work, not measured now",
        "bluesky_n1000_ms": {"python": BLUESKY_PYTHON_MS, "cpp": BLUESKY_CPP_MS},
        "rows": [r.to_json() for r in rows],
    }
