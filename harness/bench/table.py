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
* per-run start-up (imports, model load, trim) reported.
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
from harness.bench.loop import bare_stepping, harness_loop, startup
from harness.catalog import find_scenario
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


def _loop_rows(
    tag: str, label: str, path: Path, progress: ProgressFn, with_rtf: bool
) -> list[BenchRow]:
    scenario = load_scenario(path)
    text = path.read_text(encoding="utf-8")
    progress(f"{label}: bare JSBSim")
    bare = bare_stepping(scenario)
    progress(f"{label}: harness with its log")
    logged = harness_loop(scenario, text, with_log=True)
    # The recorded baselines are of the shipped scenarios; another scenario has none.
    default = find_scenario(CH4_SCENARIO if with_rtf else HEAD_ON_SCENARIO)
    shipped = path.resolve() == default.resolve()
    rows = []
    if with_rtf:
        progress(f"{label}: harness without a log")
        unlogged = harness_loop(scenario, text, with_log=False)
        rows += [
            BenchRow(f"{tag}_log_rtf", f"{label} with log", "x real time",
                     logged.real_time_factor, 150.0, True, "40×" if shipped else ""),
            BenchRow(f"{tag}_nolog_rtf", f"{label} without log", "x real time",
                     unlogged.real_time_factor, 200.0, True, "48×" if shipped else ""),
        ]  # fmt: skip
    target, baseline = (4.0, "21–27×") if with_rtf else (1.5, "3.5–4.6×")
    rows += [
        BenchRow(f"{tag}_bare_rtf", f"{label} bare JSBSim (fair)", "x real time",
                 bare.real_time_factor),
        BenchRow(f"{tag}_bare_us", f"{label} bare JSBSim per aircraft-step", "µs",
                 bare.us_per_aircraft_step),
        BenchRow(f"{tag}_ratio", f"{label} harness with log / bare", "x bare",
                 logged.wall_s / bare.wall_s, target, False, baseline if shipped else ""),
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


def measure(
    ch4_path: Path,
    head_on_path: Path,
    cpa_n: int = CPA_N,
    cpa_large_n: int = CPA_LARGE_N,
    progress: ProgressFn | None = None,
) -> list[BenchRow]:
    """Every row of the table, measured now (about a minute with the shipped scenarios).

    Parameters
    ----------
    ch4_path, head_on_path : pathlib.Path
        The chapter 4 scenario and the head-on pair.
    cpa_n, cpa_large_n : int
        Aircraft counts of the all-pairs CPA rows.
    progress : callable, optional
        Called with what is being measured next.
    """
    say = progress or (lambda _: None)
    return [
        *_loop_rows("ch4", ch4_path.stem, ch4_path, say, with_rtf=True),
        *_loop_rows("head_on", head_on_path.stem, head_on_path, say, with_rtf=False),
        *_cpa_rows(cpa_n, cpa_large_n, say),
        *_startup_rows(ch4_path, say),
    ]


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
