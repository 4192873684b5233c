"""``harness campaign report DIR``: a self-contained HTML page (figures embedded as base64
PNG) and a Markdown summary (figures beside it) of a campaign's dataset."""

import base64
import html
import json
import math
import re
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from harness.campaign import report_notes, report_tables
from harness.campaign import report_plots as plots
from harness.campaign.dataset import LOST, read_rows
from harness.campaign.stats import (
    CostStats,
    MethodStats,
    method_costs,
    method_stats,
    paired_runs,
)
from harness.errors import HarnessError
from harness.metrics.separation import SMALL_UAS_HORIZONTAL_M as SUAS_M
from harness.metrics.wellclear import DMOD_M

NMAC_M = 152.4  # [m] 500 ft, the NMAC horizontal radius (harness.metrics.pair_summary)
COST_NOTE = (
    "Mean / largest per run, over the runs flown to their end without error (not those that "
    "departed controlled flight or hit the ground), from the original track "
    "(the straight line the ownship started on): extra path = the horizontal path flown less "
    "the distance made good along that track; heading and altitude change = the largest "
    "departure from the original heading and altitude; time off route = time beyond 100 m of "
    "the track or 30 m of its altitude; plans = the plans the planner made (plan changes); "
    "compute per plan = wall time of the planner update that made a plan. LoWC (small UAS): "
    "2000 ft horizontal and 250 ft vertical at once (Weinert et al. 2018, ASTM F3442), with "
    "its ratio against none on the same encounters and seeds, over every run flown without "
    "error."
)


def _f(x: float, digits: int = 3) -> str:
    return "—" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.{digits}f}"


def _ci(ci: tuple[float, float]) -> str:
    return f"[{ci[0]:.3f}, {ci[1]:.3f}]"


def _ratio(r: tuple[float, float, float]) -> str:
    if math.isnan(r[0]):
        return "— (no baseline event)"
    return f"{r[0]:.3f} [{r[1]:.3f}, {r[2]:.3f}]"


def _table(stats: list[MethodStats]) -> list[list[str]]:
    head = ["method", "runs", "errors", "NMAC", "P(NMAC) [95% CI]", "LoWC (DO-365)",
            "P(LoWC, DO-365) [95% CI]",
            "risk ratio [95% CI]", "LoWC ratio [95% CI]", "induced NMAC / LoWC",
            "resolved NMAC / LoWC", "mean LoWC time [s]", "median min sep. [m]",
            "time per plan mean / max [ms]"]  # fmt: skip
    out = [head]
    for s in stats:
        out.append([
            s.method, str(s.runs), str(s.errors), str(s.nmac),
            f"{_f(s.nmac_rate)} {_ci(s.nmac_ci)}", str(s.lowc),
            f"{_f(s.lowc_rate)} {_ci(s.lowc_ci)}",
            "1 (baseline)" if s.method == "none" else _ratio(s.risk_ratio),
            "1 (baseline)" if s.method == "none" else _ratio(s.lowc_ratio),
            "—" if s.method == "none" else f"{s.induced_nmac} / {s.induced_lowc}",
            "—" if s.method == "none" else f"{s.resolved_nmac} / {s.resolved_lowc}",
            _f(s.mean_lowc_s, 2), _f(s.median_min_3d_m, 0),
            f"{_f(1e3 * s.plan_compute_mean_s, 2)} / {_f(1e3 * s.plan_compute_max_s, 2)}",
        ])  # fmt: skip
    return out


def _cost_table(costs: list[CostStats]) -> list[list[str]]:
    """The operational cost of each method: mean / largest per run."""
    head = ["method", "runs", "extra path [m]", "heading change [°]", "altitude change [m]",
            "time off route [s]", "plans per run", "compute per plan [ms]",
            "LoWC (small UAS)", "P(LoWC, small UAS) [95% CI]",
            "small-UAS LoWC ratio [95% CI]"]  # fmt: skip
    out = [head]
    for c in costs:
        rate = c.lowc_small_uas_p
        out.append([
            c.method, str(c.runs),
            *(f"{_f(a, 0 if i < 4 else 1)} / {_f(b, 0 if i < 4 else 1)}" for i, (a, b) in
              enumerate((c.extra_path_m, c.heading_change_deg, c.altitude_change_m,
                         c.time_off_route_s, c.plans, c.plan_compute_ms))),
            str(c.lowc_small_uas), f"{_f(rate)} {_ci(c.lowc_small_uas_ci)}",
            "1 (baseline)" if c.method == "none" else _ratio(c.lowc_small_uas_ratio),
        ])  # fmt: skip
    return out


def _versions(rows: list[dict[str, Any]]) -> str:
    """The intro's sentence when the rows were flown by more than one code version."""
    codes = sorted({r.get("code") or "(unrecorded)" for r in rows})
    if len(codes) < 2:
        return ""
    listed = ", ".join(codes)
    return f" The rows were flown by {len(codes)} code versions ({listed}): a resumed campaign."


def _weighting(stats: list[MethodStats]) -> str:
    """The intro's sentence on weights, when the encounters carry unequal ones."""
    weighted = [s for s in stats if s.weighted]
    if not weighted:
        return ""
    n_eff = min(s.effective_runs for s in weighted)
    return (
        " Encounters are weighted (importance-sampled pairs): every rate and ratio is the"
        " weighted one, p = Σwx / Σw, its interval at Kish's effective sample size"
        f" (Σw)²/Σw² = {n_eff:.1f} runs (the fewest of any method); counts are runs."
    )


def _json_safe(value: Any) -> Any:
    """NaN to None, tuples to lists, recursively (``report.json``)."""
    if isinstance(value, float):
        return None if math.isnan(value) else value
    if isinstance(value, list | tuple):
        return [_json_safe(v) for v in value]
    if isinstance(value, dict):
        return {k: _json_safe(v) for k, v in value.items()}
    return value


def _induced(rows: list[dict[str, Any]], method: str) -> list[dict[str, Any]]:
    return [
        {
            "encounter": m["encounter_id"],
            "seed": m["seed"],
            "none_min_3d_m": b["min_3d_m"],
            "method_min_3d_m": m["min_3d_m"],
            "nmac": bool(m["nmac"] and not b["nmac"]),
            "params": m["params_json"],
        }
        for b, m in paired_runs(rows, method)
        if (m["lowc"] and not b["lowc"]) or (m["nmac"] and not b["nmac"])
    ]


def write_report(out_dir: Path, report_dir: Path) -> tuple[Path, Path]:
    """Write ``report.md`` (with its PNGs), ``report.html`` and ``report.json`` (every number
    of the tables: per method its ``stats`` and ``costs``, NaN as null) for the dataset in
        ``out_dir``.

        Raises
        ------
        HarnessError
            No rows in ``out_dir``.
    """
    rows = read_rows(out_dir).to_pylist()
    if not rows:
        raise HarnessError(f"{out_dir}: no campaign rows (expected runs/part-*.parquet)")
    meta_path = out_dir / "campaign.json"
    meta = json.loads(meta_path.read_text(encoding="utf-8")) if meta_path.is_file() else {}
    order = meta.get("methods") or sorted({r["method"] for r in rows})
    methods = [m for m in order if any(r["method"] == m for r in rows)]
    stats = [method_stats(rows, m) for m in methods]
    name = meta.get("name", rows[0]["campaign"])
    figures: dict[str, tuple[str, bytes]] = {
        "separation_cdf": ("CDF of the minimum separation",
                           plots.separation_cdf(rows, methods, {"NMAC 500 ft": NMAC_M,
                                                                "small UAS 2000 ft": SUAS_M,
                                                                "DMOD 4000 ft": DMOD_M})),
    }  # fmt: skip
    for m in methods:
        figures[f"geometry_{m}"] = (f"outcomes by geometry: {m}", plots.losses_by_geometry(rows, m))
    for m in methods:
        if m != "none":
            figures[f"equipped_{m}"] = (f"{m} against no avoidance",
                                        plots.equipped_vs_unequipped(rows, m))  # fmt: skip
    if any(r.get("plan_compute_mean_s") is not None for r in rows):
        figures["compute"] = ("compute time per plan", plots.compute_time(rows, methods))
    report_dir.mkdir(parents=True, exist_ok=True)
    fig_dir = report_dir / "report_files"
    fig_dir.mkdir(exist_ok=True)
    for key, (_, png) in figures.items():
        (fig_dir / f"{key}.png").write_bytes(png)
    table = _table(stats)
    cost_stats = [method_costs(rows, m) for m in methods]
    costs = _cost_table(cost_stats)
    groups = report_tables.group_tables(rows, methods)
    encounters = len({r["encounter_id"] for r in rows})
    lost = [r for r in rows if r["status"] == LOST]
    intro = (
        f"{len(rows)} runs: {encounters} encounters × {len(methods)} methods"
        f" ({', '.join(methods)}) × seeds {sorted({r['seed'] for r in rows})}"
        + (
            f", of {meta['runs']} in the campaign"
            if meta.get("runs", len(rows)) != len(rows)
            else ""
        )
        + f". Wall time per run: mean {sum(r['wall_s'] or 0 for r in rows) / len(rows):.1f} s."
        + (f" {len(lost)} lost with their worker: not in any rate." if lost else "")
        + _weighting(stats)
        + _versions(rows)
    )
    definitions = (
        report_notes.nmac_definitions(rows) + " LoWC (DO-365, DAIDALUS "
        "WCV_TAUMOD): |Δh| ≤ 450 ft and (range ≤ DMOD 4000 ft, or HMD ≤ 4000 ft with 0 ≤ τ_mod "
        "≤ 35 s). Intervals: Wilson 95 %; ratios against `none` on the same encounters and "
        "seeds, Katz log 95 % interval. Induced: a loss with the method where `none` had none."
    )
    induced = {m: _induced(rows, m) for m in methods if m != "none"}
    errors = [r for r in rows if r["status"] == "error"]
    lost = [r for r in rows if r["status"] == LOST]
    set_note = report_notes.encounter_set_note(meta)
    endings = report_notes.endings_table(rows, methods)
    early = report_notes.any_early_end(rows)
    md = [f"# Campaign report: {name}", "", intro, "", definitions, ""]
    if set_note:
        md += [set_note, ""]
    md += ["| " + " | ".join(table[0]) + " |", "|" + "---|" * len(table[0])]
    md += ["| " + " | ".join(r) + " |" for r in table[1:]]
    md += ["", "## What each avoidance costs", "", COST_NOTE, "",
           "| " + " | ".join(costs[0]) + " |", "|" + "---|" * len(costs[0])]  # fmt: skip
    md += ["| " + " | ".join(r) + " |" for r in costs[1:]]
    if early:
        md += ["", "## How the flights ended", "", report_notes.ENDINGS_NOTE, ""]
        md += report_tables.markdown(endings)
    md += ["", "## Outcomes by geometry and by intruder", "", report_tables.CELL_NOTE, ""]
    md += [*report_tables.markdown(groups["by_geometry"]), ""]
    md += report_tables.markdown(groups["by_intruder"])
    for m, items in induced.items():
        md += ["", f"## Induced losses with {m}: {len(items)}", ""]
        md += [f"- {i['encounter']} (seed {i['seed']}): {_f(i['none_min_3d_m'], 0)} m → "
               f"{_f(i['method_min_3d_m'], 0)} m{' NMAC' if i['nmac'] else ''}; {i['params']}"
               for i in items[:50]]  # fmt: skip
    if lost:
        md += ["", f"## Runs lost with their worker: {len(lost)}", "",
               "Not results (the worker process flying them died): kept out of every rate "
               "above; `harness campaign run` again flies them.", ""]  # fmt: skip
        md += [f"- {r['encounter_id']} {r['method']} seed {r['seed']}" for r in lost[:50]]
    if errors:
        md += ["", f"## Runs that failed: {len(errors)}", ""]
        md += [f"- {r['encounter_id']} {r['method']} seed {r['seed']}: {r['error']}"
               for r in errors[:50]]  # fmt: skip
    md += [""]
    for key, (title, _) in figures.items():
        md += [f"![{title}](report_files/{key}.png)", ""]
    results = {
        "campaign": name,
        "runs": len(rows),
        "encounters": encounters,
        "methods": methods,
        "seeds": sorted({r["seed"] for r in rows}),
        "mean_wall_s": sum(r["wall_s"] or 0 for r in rows) / len(rows),
        "stats": {s.method: _json_safe(asdict(s)) for s in stats},
        "costs": {c.method: _json_safe(asdict(c)) for c in cost_stats},
        "errors": [{k: r[k] for k in ("encounter_id", "method", "seed", "error")} for r in errors],
        "induced": {m: len(items) for m, items in induced.items()},
        "tables": {
            "outcomes": table,
            "costs": costs,
            **groups,
            **({"endings": endings} if early else {}),
        },
        "encounter_set": set_note,
    }
    (report_dir / "report.json").write_text(
        json.dumps(results, indent=1, sort_keys=True) + "\n", encoding="utf-8"
    )
    md_path = report_dir / "report.md"
    md_path.write_text("\n".join(md), encoding="utf-8")
    html_path = report_dir / "report.html"
    extra = _Extra(set_note, endings if early else None)
    html_path.write_text(_html(name, intro, definitions, table, induced, errors, figures, costs,
                               groups, extra), encoding="utf-8")  # fmt: skip
    return md_path, html_path


@dataclass(frozen=True)
class _Extra:
    """The report's optional parts: an encounter model's note, the flights' endings."""

    set_note: str | None
    endings: list[list[str]] | None


def _html(
    name: str,
    intro: str,
    definitions: str,
    table: list[list[str]],
    induced: dict[str, list[dict[str, Any]]],
    errors: list[dict[str, Any]],
    figures: dict[str, tuple[str, bytes]],
    costs: list[list[str]],
    groups: dict[str, list[list[str]]],
    extra: "_Extra | None" = None,
) -> str:
    def e(text: str) -> str:
        """Escaped, with the Markdown code spans (`name`) of the shared texts as <code>."""
        return re.sub(r"`([^`]+)`", r"<code>\1</code>", html.escape(text))

    def cells(t: list[list[str]]) -> str:
        return "".join(
            "<tr>" + "".join(f"<{'th' if i == 0 else 'td'}>{e(c)}</{'th' if i == 0 else 'td'}>"
                             for c in r) + "</tr>"
            for i, r in enumerate(t)
        )  # fmt: skip

    rows = cells(table)
    parts = [
        "<!doctype html><html><head><meta charset='utf-8'>",
        f"<title>Campaign report: {e(name)}</title><style>",
        "body{font-family:sans-serif;max-width:1100px;margin:2em auto;line-height:1.4}",
        "table{border-collapse:collapse;font-size:0.85em}td,th{border:1px solid #bbb;",
        "padding:3px 6px;text-align:right}tr:first-child th{background:#eee}",
        ".induced{color:#b00}img{max-width:100%}</style></head><body>",
        f"<h1>Campaign report: {e(name)}</h1><p>{e(intro)}</p><p>{e(definitions)}</p>",
        f"<p>{e(extra.set_note)}</p>" if extra is not None and extra.set_note else "",
        f"<table>{rows}</table>",
        f"<h2>What each avoidance costs</h2><p>{e(COST_NOTE)}</p><table>{cells(costs)}</table>",
    ]
    if extra is not None and extra.endings is not None:
        parts += [f"<h2>How the flights ended</h2><p>{e(report_notes.ENDINGS_NOTE)}</p>",
                  f"<table>{cells(extra.endings)}</table>"]  # fmt: skip
    parts += [
        "<h2>Outcomes by geometry and by intruder</h2>",
        f"<p>{e(report_tables.CELL_NOTE)}</p><table>{cells(groups['by_geometry'])}</table>",
        f"<p></p><table>{cells(groups['by_intruder'])}</table>",
    ]
    for m, items in induced.items():
        flag = " class='induced'" if items else ""  # red only when there are some
        parts.append(f"<h2{flag}>Induced losses with {e(m)}: {len(items)}</h2><ul>")
        parts += [f"<li>{e(i['encounter'])} (seed {i['seed']}): {_f(i['none_min_3d_m'], 0)} m"
                  f" → {_f(i['method_min_3d_m'], 0)} m{' NMAC' if i['nmac'] else ''};"
                  f" {e(i['params'])}</li>" for i in items[:50]]  # fmt: skip
        parts.append("</ul>")
    if errors:
        parts.append(f"<h2>Runs that failed: {len(errors)}</h2><ul>")
        parts += [f"<li>{e(r['encounter_id'])} {e(r['method'])} seed {r['seed']}: "
                  f"{e(r['error'] or '')}</li>" for r in errors[:50]]  # fmt: skip
        parts.append("</ul>")
    for title, png in figures.values():
        b64 = base64.b64encode(png).decode("ascii")
        parts.append(f"<h2>{e(title)}</h2><img alt='{e(title)}' src='data:image/png;base64,{b64}'>")
    parts.append("</body></html>")
    return "\n".join(parts)
