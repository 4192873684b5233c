"""``harness check-planner ENTRY``: a planner flown on three standard encounters, judged.

The planner — a built-in's name, an installed entry point's name or a ``module:attr``
builder, with its parameters — flies the ownship of three encounters of chapter 4's class
(the RCAM at 150 m/s and 3000 m against a Boeing 737, on a collision course: head-on,
crossing from the left at 90°, and overtaken by a 737 at 150 m/s on the same course while
the RCAM flies 100 m/s, the slowest speed the 737 trims at there being above the RCAM's), each
also flown without a planner (``none``). For each it reports what the planner returned (every
plan: its time, phase and target), the separations it kept against ``none``'s (3-D,
horizontal and vertical minima, a loss of DO-365 well clear, an NMAC) and any exception with
its traceback. A plan the follower cannot fly (:func:`harness.plan.registry.check_plan`) is
such an exception. The check fails (exit 1) on an exception or a malformed plan; separations
are reported, not judged, since a planner may be meant for other encounters.
"""

import itertools
import math
import traceback
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from pydantic import ValidationError
from rich.console import Console
from rich.table import Table

from harness.campaign.generator import OWN_ID, build_scenario
from harness.campaign.spec import GeneratorSource
from harness.campaign.values import flatten
from harness.errors import HarnessError
from harness.metrics.separation import PairSummary
from harness.plan.base import (
    AltitudeProfile,
    GoAround,
    HeadingTarget,
    PathTarget,
    Plan,
    Rejoin,
)
from harness.scenario.planners import (
    describe_errors,
    method_name,
    planner_names,
    validate_planner,
)

ENCOUNTERS: dict[str, dict[str, Any]] = {
    "head-on": {"relative_heading_deg": 180.0, "time_to_cpa_s": 90.0},
    "crossing": {"relative_heading_deg": 90.0, "time_to_cpa_s": 90.0},
    "overtaking": {
        "relative_heading_deg": 0.0,
        "ownship.speed_mps": 100.0,
        "time_to_cpa_s": 100.0,
    },
}
"""The three standard encounters: overrides of :class:`GeneratorSource`'s defaults (the RCAM
at 150 m/s against a 737 at 150 m/s, 3000 m, zero miss, 60 s flown past the CPA)."""
_PLANS_SHOWN = 8  # plans listed per run; the rest are counted


@dataclass
class CheckRun:
    """One encounter flown by one method.

    Attributes
    ----------
    encounter, method : str
        The encounter's name and the method (the planner's, or ``none``).
    pair : PairSummary | None
        The ownship–intruder separation minima; None when the run failed before its end.
    plans : list[Plan]
        What the planner returned, in order.
    error : str | None
        The exception with its traceback, None when the run finished.
    """

    encounter: str
    method: str
    pair: PairSummary | None = None
    plans: list[Plan] = field(default_factory=list)
    error: str | None = None


def planner_section(entry: str, params: dict[str, Any]) -> tuple[dict[str, Any], str]:
    """The scenario section of ``entry`` (a planner's name or ``module:attr``) with
    ``params``, and the method's name as runs will carry it.

    Raises
    ------
    HarnessError
        When the section does not validate: one line, each field with its problem.
    """
    if entry in planner_names():
        section: dict[str, Any] = {**params, "type": entry}
    else:
        section = {"type": "plugin", "entry": entry, "params": params}
    try:
        spec = validate_planner(section)
    except ValidationError as exc:
        raise HarnessError(f"check-planner: {entry}: {describe_errors(exc)}") from None
    return spec.model_dump(mode="json", exclude_none=True), method_name(spec)


def encounter_text(name: str, planner: dict[str, Any]) -> str:
    """The scenario YAML of a standard encounter flown with ``planner``'s section."""
    values = flatten(
        {
            k: v
            for k, v in dict(GeneratorSource(type="generator")).items()
            if k not in ("type", "samples", "seed")
        }
    )
    values = {k: v for k, v in values.items() if v is not None}
    values.update(ENCOUNTERS[name])
    return build_scenario(values, f"check-{name}", planner)


def fly(name: str, method: str, planner: dict[str, Any]) -> CheckRun:
    """Fly encounter ``name`` with ``planner`` (``{type: none}`` for the baseline); never
    raises: an exception is the run's ``error``."""
    from harness.run.runner import run_scenario
    from harness.scenario import load_scenario_text

    run = CheckRun(name, method)
    try:
        text = encounter_text(name, planner)
        result = run_scenario(load_scenario_text(text, f"<{name}>"), text, None)
    except Exception as exc:
        run.error = "".join(traceback.format_exception(exc))
        return run
    run.plans = result.plans.get(OWN_ID, [])
    if result.error is not None:
        run.error = "".join(traceback.format_exception(result.error))
    pairs = result.summary.pairs
    run.pair = pairs[0] if pairs else None
    return run


def describe_plan(plan: Plan) -> str:
    """One plan in a line: its time, phase and target."""
    t = plan.target
    if isinstance(t, HeadingTarget):
        what = (
            f"heading {math.degrees(t.heading_rad) % 360.0:.1f}° at "
            f"{math.degrees(t.heading_rate_radps):.2f}°/s"
        )
    elif isinstance(t, AltitudeProfile):
        t_end, alt_end = t.knots[-1]
        what = f"altitude profile, {len(t.knots)} knots, to {alt_end:.0f} m at {t_end:.1f} s"
    elif isinstance(t, PathTarget):
        wp = t.waypoints_enu_m
        length = float(sum(math.dist(a[:2], b[:2]) for a, b in itertools.pairwise(wp)))
        what = f"path, {len(wp)} waypoints, {length:.0f} m"
    elif isinstance(t, GoAround | Rejoin):
        what = f"{type(t).__name__.lower()}: {t.reason}"
    else:
        what = type(t).__name__
    speed = f", airspeed {plan.airspeed_mps:.1f} m/s" if plan.airspeed_mps is not None else ""
    note = f" — {plan.note}" if plan.note else ""
    again = " (re-aim)" if plan.revises else ""
    return f"{plan.t_s:7.1f} s  {plan.phase}{again}: {what}{speed}{note}"


def check_planner(
    entry: str,
    params: dict[str, Any],
    console: Console,
    encounters: Sequence[str] | None = None,
) -> tuple[list[CheckRun], bool]:
    """Fly the standard encounters (``encounters``: some of :data:`ENCOUNTERS`' names; None:
    all three) with and without the planner and print the judgement; returns the runs and
    whether the planner passed (no exception, no malformed plan).

    Raises
    ------
    HarnessError
        A section that does not validate, or an unknown encounter (before anything flies).
    """
    names = list(ENCOUNTERS) if not encounters else list(dict.fromkeys(encounters))
    unknown = [n for n in names if n not in ENCOUNTERS]
    if unknown:
        raise HarnessError(
            f"check-planner: --encounter: got {unknown[0]!r}, expected one of "
            + ", ".join(ENCOUNTERS)
        )
    section, method = planner_section(entry, params)
    runs: list[CheckRun] = []
    for name in names:
        for label, sec in (("none", {"type": "none"}), (method, section)):
            console.print(f"flying {name} with {label} …", highlight=False)
            runs.append(fly(name, label, sec))
    _print_runs(runs, method, console)
    for r in runs:
        if r.method == "none" and r.error is not None:
            console.print(f"\n[bold red]{r.encounter}: the baseline (none) failed[/]")
            console.print(r.error, markup=False, highlight=False, soft_wrap=True)
    failed = [r for r in runs if r.method == method and r.error is not None]
    for r in failed:
        console.print(f"\n[bold red]{r.encounter}: {method} raised[/]", highlight=False)
        console.print(r.error, markup=False, highlight=False, soft_wrap=True)
    ok = not failed
    verdict = "passed" if ok else f"failed ({len(failed)} of {len(names)} encounters)"
    console.print(f"\ncheck-planner {entry}: {verdict}", highlight=False)
    return runs, ok


def _print_runs(runs: list[CheckRun], method: str, console: Console) -> None:
    table = Table(title=f"{method} against none on the standard encounters")
    for col in ("encounter", "method", "min 3-D [m]", "min horiz. [m]", "min vert. [m]"):
        table.add_column(col, justify="left" if col in ("encounter", "method") else "right")
    for col in ("LoWC", "NMAC", "decisions", "result"):
        table.add_column(col)
    for r in runs:
        p = r.pair
        nums = [
            f"{x:.0f}" if p is not None and math.isfinite(x) else "–"
            for x in ((p.min_3d_m, p.min_horizontal_m, p.min_vertical_m) if p else (0, 0, 0))
        ]
        flags = ["yes" if p.lowc else "no", "yes" if p.nmac else "no"] if p else ["–", "–"]
        result = "error" if r.error else "ok"
        plans = str(sum(not p.revises for p in r.plans)) if r.method != "none" else "–"
        table.add_row(r.encounter, r.method, *nums, *flags, plans, result)
    console.print(table)
    for r in runs:
        if r.method == "none":
            continue
        again = sum(p.revises for p in r.plans)
        console.print(
            f"\n{r.encounter}: {method} returned {len(r.plans)} plans ({len(r.plans) - again} "
            f"decisions, {again} re-aims of the plan in force)",
            highlight=False,
        )
        for plan in r.plans[:_PLANS_SHOWN]:
            console.print("  " + describe_plan(plan), highlight=False, markup=False)
        if len(r.plans) > _PLANS_SHOWN:
            console.print(f"  … and {len(r.plans) - _PLANS_SHOWN} more", highlight=False)
