"""Chapter 4 by the printed method, beside the tuned planner, and how both depend on their two
settings (``scripts/ch4_study_doc.py`` → ``docs/results/ch4_study.json`` →
``docs/sense-and-avoid.md``).

The four scenarios (``scenarios/thesis/ch4_s*.yaml``) are flown with sense and avoid:

- **tuned**: as shipped (the smoothed turn's closest approach predicted and the smallest turn
  whose miss reaches D_safe × ``margin`` = 1.05 taken, R = 14 km);
- **printed**: eqs. (25)–(26) as printed — ψ* = ρ·2·atan(D_safe/R), no turn-lag correction,
  no margin — at the thesis's implied R = 10.5 km (a collision 105 s ahead at the 300 m/s of
  closure, from the avoidance beginning at about 70 s);
- **sensitivity**: the tuned planner over margin 1.00–1.20 × R 10.5–16 km.

Per run: the closest approach [m] and the largest turn ψ* [deg]; per setting: whether every
scenario keeps D_safe, whether the thesis's order holds (scenario 3 farthest, scenario 4
closest), and the turn of scenarios 2–4 less scenario 1's beside the thesis's.
"""

from pathlib import Path
from typing import Any

from harness.errors import HarnessError
from harness.run.batch import Job, run_jobs
from harness.run.table41 import THESIS_TABLE_4_1_M

SCENARIOS = ("ch4_s1", "ch4_s2", "ch4_s3", "ch4_s4")
D_SAFE_M = 1852.0  # [m] the scenarios' D_safe
PRINTED_RANGE_M = 10500.0  # [m] the thesis's implied detection range (module docstring)
MARGINS = (1.00, 1.05, 1.10, 1.15, 1.20)
RANGES_M = (10500.0, 12000.0, 14000.0, 16000.0)

THESIS_TURN_VS_S1_DEG = {"ch4_s2": 1.0, "ch4_s3": 3.0, "ch4_s4": -4.0}
"""The thesis's largest heading change of scenarios 2–4 less scenario 1's [deg], as it states
them (L798: "1° bigger", L806: "3° bigger", L812: "4° smaller"); printed beside ours only."""


def _planner(margin: float, range_m: float, lag_correction: bool) -> tuple[str, ...]:
    p = "aircraft.0.pilot.planner"
    return (
        f"{p}.margin={margin:g}",
        f"{p}.detection_range_m={range_m:g}",
        f"{p}.lag_correction={'true' if lag_correction else 'false'}",
    )


def _setting(results: dict[str, dict[str, Any]]) -> dict[str, Any]:
    """One setting's verdicts over the four scenarios."""
    d = {n: r["min_3d_m"] for n, r in results.items()}
    turn = {n: r["psi_star_deg"] for n, r in results.items()}
    base = turn["ch4_s1"]
    return {
        "runs": results,
        "keeps_d_safe": all(v >= D_SAFE_M for v in d.values()),
        "worst_m": min(d.values()),
        "thesis_order": max(d, key=d.__getitem__) == "ch4_s3"
        and min(d, key=d.__getitem__) == "ch4_s4",
        "turn_vs_s1_deg": {
            n: (None if turn[n] is None or base is None else turn[n] - base)
            for n in THESIS_TURN_VS_S1_DEG
        },
    }


def ch4_study(folder: Path, workers: int | None = None) -> dict[str, Any]:
    """Fly every setting of the study (module docstring); its figures, JSON-able."""
    settings: dict[str, tuple[str, ...]] = {
        "tuned": (),
        "printed": _planner(1.0, PRINTED_RANGE_M, False),
    }
    for m in MARGINS:
        for r in RANGES_M:
            settings[f"margin {m:.2f}, R {r / 1000:g} km"] = _planner(m, r, True)
    jobs = [
        Job(str(folder / f"{n}.yaml"), None, over) for over in settings.values() for n in SCENARIOS
    ]
    results = iter(run_jobs(jobs, workers))
    out: dict[str, Any] = {
        "d_safe_m": D_SAFE_M,
        "thesis": {"min_3d_m": dict(THESIS_TABLE_4_1_M), "turn_vs_s1_deg": THESIS_TURN_VS_S1_DEG},
        "margins": list(MARGINS),
        "ranges_m": list(RANGES_M),
        "settings": {},
    }
    for name in settings:
        runs: dict[str, dict[str, Any]] = {}
        for n in SCENARIOS:
            res = next(results)
            if res.summary is None or res.error is not None:
                raise HarnessError(f"{n} ({name}): {res.error}")
            avoid = res.summary["avoidance"][0] if res.summary["avoidance"] else {}
            details = avoid.get("details") or {}
            runs[n] = {"min_3d_m": res.summary["pairs"][0]["min_3d_m"],
                       "psi_star_deg": details.get("psi_star_deg")}  # fmt: skip
        out["settings"][name] = _setting(runs)
    return out


def _deg(v: float | None) -> str:
    return "—" if v is None else f"{v:+.1f}°"


def printed_block(data: dict[str, Any]) -> str:
    """The printed method beside the tuned planner and the thesis, per scenario."""
    thesis = data["thesis"]
    tuned, printed = data["settings"]["tuned"], data["settings"]["printed"]
    rows = [
        "| scenario | thesis [m] | printed method [m] | tuned planner [m] | ψ* printed | ψ* tuned "
        "| thesis: ψ* less S1's | printed: less S1's | tuned: less S1's |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for n in SCENARIOS:
        p, t = printed["runs"][n], tuned["runs"][n]
        th = thesis["turn_vs_s1_deg"].get(n)
        rows.append(
            f"| {n} | {thesis['min_3d_m'][n]:.0f} | {p['min_3d_m']:.0f} | {t['min_3d_m']:.0f} "
            f"| {_deg(p['psi_star_deg']).lstrip('+')} | {_deg(t['psi_star_deg']).lstrip('+')} "
            f"| {'—' if th is None else f'{th:+.0f}°'} "
            f"| {_deg(printed['turn_vs_s1_deg'].get(n)) if n != 'ch4_s1' else '—'} "
            f"| {_deg(tuned['turn_vs_s1_deg'].get(n)) if n != 'ch4_s1' else '—'} |"
        )
    verdict = []
    for name, s in (("printed method", printed), ("tuned planner", tuned)):
        keeps = (
            "keeps D_safe in every scenario"
            if s["keeps_d_safe"]
            else (f"loses D_safe (closest {s['worst_m']:.0f} m)")
        )
        order = "holds" if s["thesis_order"] else "does not hold"
        verdict.append(f"The {name} {keeps}; the thesis's order (S3 farthest, S4 closest) {order}.")
    return "\n".join(rows) + "\n\n" + " ".join(verdict) + "\n"


def sensitivity_block(data: dict[str, Any]) -> str:
    """The tuned planner's closest approach, worst of the four, over margin × R."""
    ranges = data["ranges_m"]
    rows = [
        "| margin | " + " | ".join(f"R {r / 1000:g} km" for r in ranges) + " |",
        "|---|" + "---|" * len(ranges),
    ]
    for m in data["margins"]:
        cells = []
        for r in ranges:
            s = data["settings"][f"margin {m:.2f}, R {r / 1000:g} km"]
            mark = "" if s["keeps_d_safe"] else " ✗"
            order = " (order)" if s["thesis_order"] else ""
            cells.append(f"{s['worst_m']:.0f}{mark}{order}")
        rows.append(f"| {m:.2f} | " + " | ".join(cells) + " |")
    note = (
        "Each cell: the closest approach of the worst of the four scenarios [m]; ✗ when one "
        "comes inside D_safe; (order) when the thesis's order (S3 farthest, S4 closest) holds."
    )
    return note + "\n\n" + "\n".join(rows) + "\n"


__all__ = [
    "MARGINS",
    "PRINTED_RANGE_M",
    "RANGES_M",
    "SCENARIOS",
    "THESIS_TURN_VS_S1_DEG",
    "ch4_study",
    "printed_block",
    "sensitivity_block",
]
