"""Chapter 5's BBO plans as flown in the loop: ``scenarios/thesis/ch5_bbo_landing.yaml`` at its
seed, each plan's gap to the DP optimum in metres and the wall time of the planner update that
made it (its restarts and the DP optimum included).

A clean path's cost is its length, so per plan: the **detour** is its cost less the straight
line from the start to the goal altitude over the range; the optimum's detour is the DP
optimum's cost less the same line; the **excess** is the plan's cost less the optimum's (a
few tenths of a metre below it are no contradiction: the planner's DP works on a
``DP_STEP_M`` altitude grid, BBO continuously). The
detour's multiple of the optimum's is given when the optimum detours by a metre or more (a
return to the descent profile needs almost none).

:func:`fly_bbo_plans` flies the scenario; :func:`bbo_plans_block` renders its figures for
``docs/planning-bbo.md`` (``scripts/ch5_plans_doc.py`` writes both).
"""

import math
import os
import tempfile
from pathlib import Path
from typing import Any

from harness.errors import HarnessError

MIN_OPTIMUM_DETOUR_M = 1.0  # [m] below it a detour's multiple of the optimum's is not given


def fly_bbo_plans(path: Path) -> dict[str, Any]:
    """Fly the BBO landing scenario ``path`` once; every plan's figures (module docstring)."""
    from harness.replay.reader import read_log
    from harness.run.runner import run_scenario
    from harness.scenario import load_scenario

    scenario = load_scenario(path)
    with tempfile.TemporaryDirectory(prefix="bbo-plans-") as tmp:
        log = Path(tmp) / "run.mcap"
        result = run_scenario(scenario, path.read_text(encoding="utf-8"), log)
        records = read_log(log).topics.get("/planner", [])
    if result.error is not None:
        raise HarnessError(f"{path.name}: {result.summary.stop_detail}")
    (own,) = (a for a, p in result.plans.items() if p)
    timing = result.planner_timing[own]
    walls = {round(p.t_s, 6): w for p, w in zip(result.plans[own], timing.plan_wall_s, strict=True)}
    plans = []
    for r in records:
        straight = math.hypot(r["range_m"], r["goal_alt_m"] - r["start_alt_m"])
        cost, dp = r["cost_m"], r["dp_cost_m"]
        optimum_detour = None if dp is None else dp - straight
        detour = cost - straight
        multiple = (
            detour / optimum_detour
            if optimum_detour is not None and optimum_detour >= MIN_OPTIMUM_DETOUR_M
            else None
        )
        plans.append({
            "t_s": r["t_s"],
            "kind": "avoid" if r["zones"] else "return",
            "start_alt_m": r["start_alt_m"],
            "goal_alt_m": r["goal_alt_m"],
            "cost_m": cost,
            "dp_cost_m": dp,
            "straight_m": straight,
            "detour_m": detour,
            "optimum_detour_m": optimum_detour,
            "excess_m": None if dp is None else cost - dp,
            "detour_multiple": multiple,
            "restarts": len(r["restart_costs_m"]),
            "wall_in_loop_s": walls.get(round(r["t_s"], 6)),
        })  # fmt: skip
    from harness.plan.bbo.planner import DP_STEP_M

    return {
        "scenario": scenario.name,
        "dp_step_m": DP_STEP_M,
        "seed": scenario.seed,
        "load_average": os.getloadavg()[0],
        "cores": os.cpu_count(),
        "plans": plans,
    }


def bbo_plans_block(data: dict[str, Any]) -> str:
    """The Markdown table of :func:`fly_bbo_plans`'s figures."""

    def m(v: float | None, sign: bool = False) -> str:
        return "—" if v is None else (f"{v:+.1f}" if sign else f"{v:.1f}")

    rows = [
        f"`{data['scenario']}`, seed {data['seed']} (`scripts/ch5_plans_doc.py` → "
        f"`docs/results/ch5_bbo_plans.json`); the DP optimum on a {data['dp_step_m']:g} m "
        "altitude grid; the wall time is that of the planner update that "
        f"made the plan, at a load average of {data['load_average']:.1f} on {data['cores']} "
        "cores.",
        "",
        "| t [s] | plan | from → goal [m] | cost [m] | DP optimum [m] | detour [m] "
        "| optimum's detour [m] | excess [m] | × the optimum's detour | restarts "
        "| wall in the loop [ms] |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for p in data["plans"]:
        wall = "—" if p["wall_in_loop_s"] is None else f"{p['wall_in_loop_s'] * 1e3:.0f}"
        mult = "—" if p["detour_multiple"] is None else f"{p['detour_multiple']:.2f}"
        rows.append(
            f"| {p['t_s']:.1f} | {p['kind']} | {p['start_alt_m']:.0f} → {p['goal_alt_m']:.0f} "
            f"| {p['cost_m']:.1f} | {m(p['dp_cost_m'])} | {p['detour_m']:.1f} "
            f"| {m(p['optimum_detour_m'])} | {m(p['excess_m'], sign=True)} | {mult} "
            f"| {p['restarts']} | {wall} |"
        )
    return "\n".join(rows) + "\n"


__all__ = ["MIN_OPTIMUM_DETOUR_M", "bbo_plans_block", "fly_bbo_plans"]
