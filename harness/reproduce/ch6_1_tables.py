"""Chapter 6.1's tables of ``results.json``: the path following in both readings beside the
thesis's, the path followers side by side, and the sensitivity cells."""

from typing import Any

from harness.reproduce.formatting import pct as _pct
from harness.reproduce.formatting import spread as _spread
from harness.run.report import THESIS_PATH_TRACKING

_CONTRACT_KEY = {"x_within_fraction": "x_within_0_35_m_fraction",
                 "y_within_fraction": "y_within_0_8_m_fraction"}  # fmt: skip
THESIS_6_1 = {_CONTRACT_KEY.get(k, k): v for k, v in THESIS_PATH_TRACKING.items()}
"""Chapter 6.1's path following as §6.1.4 (L1442) gives it, under results.json's keys."""


def ch6_1_table(r: dict[str, Any]) -> str:
    """The path following in both readings beside the thesis's."""
    le, st = r["tracking"]["lenient"], r["tracking"]["strict"]
    th = THESIS_6_1
    closest = ", ".join(f"{v:.0f}" for v in r["closest_m"].values())
    without = ", ".join(f"{v:.1f}" for v in r["closest_without_planner_m"].values())
    goal = (
        "not reached" if r["goal_reached_s"] is None else f"reached at {r['goal_reached_s']:.1f} s"
    )
    lines = [
        f"Seed {r['seed']}: closest approach to the three intruders {closest} m ({without} m"
        f" without the planner); goal {goal}.",
        "",
        "| | lenient: nearest point, reset each plan | strict: timed, never reset | thesis |",
        "|---|---|---|---|",
        f"| x error within ±0.35 m | {_pct(le['x_within_0_35_m_fraction'])} |"
        f" {_pct(st['x_within_0_35_m_fraction'])} | {100 * th['x_within_0_35_m_fraction']:.0f} % |",
        f"| y error within ±0.8 m | {_pct(le['y_within_0_8_m_fraction'])} |"
        f" {_pct(st['y_within_0_8_m_fraction'])} | {100 * th['y_within_0_8_m_fraction']:.0f} % |",
        f"| peak x, y [m] | {le['x_peak_m']:.2f}, {le['y_peak_m']:.2f} |"
        f" {st['x_peak_m']:.2f}, {st['y_peak_m']:.2f} | {th['x_peak_m']:g}, {th['y_peak_m']:g} |",
        f"| Σ\\|e\\| x, y [m] ({le['samples']} samples at 10 Hz; thesis: sample time unstated) |"
        f" {le['x_sum_m']:.1f}, {le['y_sum_m']:.1f} | {st['x_sum_m']:.1f}, {st['y_sum_m']:.1f} |"
        f" {th['x_sum_m']:g}, {th['y_sum_m']:g} |",
        f"| along-, cross-track RMS [m] | —, — | {st['along_rms_m']:.2f}, {st['cross_rms_m']:.2f}"
        " | — |",
    ]
    sweep = r.get("sweep") or []
    if sweep:
        lines += [
            "",
            f"Over seeds {sweep[0]['seed']}–{sweep[-1]['seed']} (min / median / max):",
            "",
            "| | lenient | strict |",
            "|---|---|---|",
            *(
                f"| {label} | {_spread([100 * s[f'lenient.{k}'] for s in sweep], 1)} % |"
                f" {_spread([100 * s[f'strict.{k}'] for s in sweep], 1)} % |"
                for label, k in (
                    ("x within ±0.35 m", "x_within_0_35_m_fraction"),
                    ("y within ±0.8 m", "y_within_0_8_m_fraction"),
                )
            ),
            f"| closest approach [m] | {_spread([s['closest_m'] for s in sweep])} | |",
        ]
    return "\n".join(lines)


def ch6_1_sensitivity_table(r: dict[str, Any]) -> str:
    """Which limit holds the path following back: each cell's medians over its seeds."""
    rows = r["sensitivity"]
    n = len(rows[0]["seeds"])
    seeds = rows[0]["seeds"]
    which = f"seeds {seeds[0]}–{seeds[-1]}" if n > 1 else f"seed {seeds[0]}"
    lines = [
        f"Medians over {n} seed{'s' if n > 1 else ''} per cell ({which}); the roll limit is the"
        " one the path's turns are smoothed to (eqs. 75–78) of the Aerosonde's 45°; the closest"
        " approach is the least over the cell's seeds.",
        "",
        "| cell [m] | roll limit [°] | noise | x within ±0.35 m, lenient / strict |"
        " y within ±0.8 m, lenient / strict | peak x, y lenient [m] | closest [m] | goal reached |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for c in rows:
        lines.append(
            f"| {c['cell_m']} | {c['roll_limit_deg']} | {'on' if c['noise'] else 'off'} |"
            f" {_pct(c['lenient.x_within_0_35_m_fraction'])} /"
            f" {_pct(c['strict.x_within_0_35_m_fraction'])} |"
            f" {_pct(c['lenient.y_within_0_8_m_fraction'])} /"
            f" {_pct(c['strict.y_within_0_8_m_fraction'])} |"
            f" {c['lenient.x_peak_m']:.2f}, {c['lenient.y_peak_m']:.2f} | {c['closest_m']:.0f} |"
            f" {c['goal_reached']} of {len(c['seeds'])} |"
        )
    best = max(rows, key=lambda c: c["lenient.x_within_0_35_m_fraction"])
    lines += [
        "",
        f"The best cell (lenient x): {best['cell_m']} m cells, roll {best['roll_limit_deg']}°,"
        f" noise {'on' if best['noise'] else 'off'}:"
        f" {_pct(best['lenient.x_within_0_35_m_fraction'])} in x,"
        f" {_pct(best['lenient.y_within_0_8_m_fraction'])} in y, against the thesis's"
        f" {100 * THESIS_6_1['x_within_0_35_m_fraction']:.0f} % and"
        f" {100 * THESIS_6_1['y_within_0_8_m_fraction']:.0f} %.",
    ]
    return "\n".join(lines)


def ch6_1_followers_table(r: dict[str, Any]) -> str:
    """The path followers beside each other over the same seeds (min / median / max)."""
    rows = r["followers"]
    seeds = rows[0]["seeds"]
    which = f"seeds {seeds[0]}–{seeds[-1]}" if len(seeds) > 1 else f"seed {seeds[0]}"
    lines = [
        f"Over {which} (min / median / max; peaks: the largest over the seeds), the thesis's"
        f" {100 * THESIS_6_1['x_within_0_35_m_fraction']:.0f} % in x and"
        f" {100 * THESIS_6_1['y_within_0_8_m_fraction']:.0f} % in y, peaks"
        f" {THESIS_6_1['x_peak_m']:g} and {THESIS_6_1['y_peak_m']:g} m:",
        "",
        "| follower | x within ±0.35 m, lenient | strict | y within ±0.8 m, lenient | strict |"
        " peak x, y lenient [m] | peak x, y strict [m] |",
        "|---|---|---|---|---|---|---|",
    ]
    for f in rows:

        def pct(key: str, f: dict[str, Any] = f) -> str:
            return f"{_spread([100 * v for v in f[key]], 1)} %"

        lines.append(
            f"| {f['label']} | {pct('lenient.x_within_0_35_m_fraction')} |"
            f" {pct('strict.x_within_0_35_m_fraction')} |"
            f" {pct('lenient.y_within_0_8_m_fraction')} |"
            f" {pct('strict.y_within_0_8_m_fraction')} |"
            f" {max(f['lenient.x_peak_m']):.2f}, {max(f['lenient.y_peak_m']):.2f} |"
            f" {max(f['strict.x_peak_m']):.2f}, {max(f['strict.y_peak_m']):.2f} |"
        )
    return "\n".join(lines)
