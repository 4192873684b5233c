"""Terminal output of a run: the summary table and the pass/fail table (rich)."""

import math

from rich.console import Console
from rich.markup import escape
from rich.table import Table

from harness.metrics.check import Check
from harness.metrics.summary import RunSummary


def add_unit_columns(table: Table, columns: tuple[str, ...]) -> None:
    """Add columns to a rich table: a header with a unit ("… [m]") is numeric and right-
    aligned, the others left-aligned; headers are escaped (rich reads "[m]" as markup)."""
    for col in columns:
        table.add_column(escape(col), justify="right" if "[" in col else "left", overflow="fold")


def summary_tables(summary: RunSummary) -> list[Table]:
    """Tables of separations per pair and pilot tracking per aircraft."""
    title = (
        f"{summary.scenario} (seed {summary.seed}): {summary.stop_reason} — "
        f"{summary.stop_detail}; simulated {summary.t_end_s:.1f} of {summary.duration_s:g} s"
    )
    sep = Table(title=escape(title), title_justify="left")
    add_unit_columns(
        sep,
        (
            "pair",
            "min horiz [m]",
            "at [s]",
            "min vert [m]",
            "at [s]",
            "min 3-D [m]",
            "CPA at [s]",
            "NMAC",
        ),
    )
    for p in summary.pairs:
        sep.add_row(
            escape(f"{p.a} – {p.b}"),
            f"{p.min_horizontal_m:.1f}",
            f"{p.t_min_horizontal_s:.1f}",
            f"{p.min_vertical_m:.1f}",
            f"{p.t_min_vertical_s:.1f}",
            f"{p.min_3d_m:.1f}",
            f"{p.t_min_3d_s:.1f}",
            f"yes at {p.t_nmac_s:.1f} s" if p.nmac and p.t_nmac_s is not None else "no",
        )
    trk = Table(title="pilot hold errors (while a target is steady)", title_justify="left")
    add_unit_columns(trk, ("aircraft", "heading [°]", "altitude [m]", "airspeed [m/s]"))
    for t in summary.tracking:
        trk.add_row(
            escape(t.aircraft),
            _fmt(math.degrees(t.max_heading_error_rad)),
            _fmt(t.max_altitude_error_m),
            _fmt(t.max_airspeed_error_mps),
        )
    tables = [sep, trk]
    if summary.link is not None:
        tables.append(_link_table(summary))
    if summary.detection:
        tables.append(_detection_table(summary))
    if summary.avoidance:
        tables.append(_avoidance_table(summary))
    if summary.path_tracking:
        tables.append(path_tracking_table(summary))
    if summary.goals:
        tables.append(_goal_table(summary))
    if summary.landing is not None:
        tables.append(_landing_table(summary))
    for table in tables:
        # Names stay whole (a narrow terminal wraps the numbers' headers instead).
        table.columns[0].no_wrap = True
    return tables


def _avoidance_table(summary: RunSummary) -> Table:
    """Each sense-and-avoid pilot's planner: its phases in order and its own figures."""
    table = Table(title="sense and avoid: the planner's decisions", title_justify="left")
    for col in ("aircraft", "planner", "plans", "phases [s]", "first turn [°]", "planner's own"):
        table.add_column(
            escape(col),
            justify="right" if col in ("plans", "first turn [°]") else "left",
            overflow="fold",
        )
    for a in summary.avoidance:
        phases = ", ".join(f"{p} {t:.1f}" for p, t in a.phases) or "—"
        details = ", ".join(
            f"{k} {v:.4g}" for k, v in a.details.items() if v is not None
        )  # fmt: skip
        table.add_row(
            escape(a.aircraft),
            escape(a.planner),
            f"{a.plans} (+{a.revisions} re-aimed)" if a.revisions else str(a.plans),
            escape(phases),
            _opt(a.first_turn_deg, 1),
            escape(details or "—"),
        )
    return table


def _landing_table(summary: RunSummary) -> Table:
    rec = summary.landing
    assert rec is not None
    table = Table(title=escape(f"touchdown: {rec.outcome} — {rec.detail}"), title_justify="left")
    add_unit_columns(
        table,
        (
            "aircraft",
            "runway",
            "at [s]",
            "sink rate [m/s]",
            "from aim point [m]",
            "centreline offset [m]",
            "bank [°]",
            "pitch [°]",
            "ground speed [m/s]",
        ),
    )
    table.add_row(
        escape(rec.aircraft),
        escape(rec.runway or "none"),
        f"{rec.t_s:.2f}",
        f"{rec.sink_rate_mps:.2f}",
        _fmt(rec.aim_point_distance_m, "+.0f"),
        _fmt(rec.centreline_offset_m, "+.1f"),
        f"{rec.bank_deg:+.1f}",
        f"{rec.pitch_deg:+.1f}",
        f"{rec.ground_speed_mps:.1f}",
    )
    return table


def _link_table(summary: RunSummary) -> Table:
    link = summary.link
    assert link is not None
    table = Table(title="MAVLink traffic link", title_justify="left")
    for col in (
        "ADS-B sent",
        "received",
        "missing",
        "accepted",
        "rejected (by reason)",
        "to ground station",
    ):
        table.add_column(
            escape(col), justify="left" if col.startswith("rejected") else "right", overflow="fold"
        )
    rejects = {k: v for k, v in link.counts.items() if k != "accepted" and v}
    table.add_row(
        str(link.feed_sent),
        str(link.station_received),
        str(link.missing),
        str(link.counts.get("accepted", 0)),
        ", ".join(f"{k} {v}" for k, v in rejects.items()) or "none",
        str(link.ground_station_sent),
    )
    return table


def _detection_table(summary: RunSummary) -> Table:
    table = Table(
        title="conflict detection against truth (alert: first alert; lead: time from it to"
        " the true CPA; P and pred. miss: eq. 17 and the miss predicted then; ticks:"
        " detection ticks in conflict)",
        title_justify="left",
    )
    for col in (
        "intruder",
        "ICAO",
        "alert [s]",
        "lead [s]",
        "P",
        "pred. miss [m]",
        "min 3-D [m]",
        "CPA [s]",
        "ticks",
    ):
        table.add_column(
            escape(col),
            justify="right" if "[" in col or col in ("P", "ticks") else "left",
            overflow="fold",
        )
    for d in summary.detection:
        table.add_row(
            escape(d.aircraft),
            f"{d.icao:06X}",
            _opt(d.first_alert_s, 1),
            _opt(d.warning_time_s, 1),
            _opt(d.probability_at_first_alert, 3),
            _opt(d.predicted_miss_at_first_alert_m, 0),
            f"{d.actual_min_3d_m:.0f}",
            f"{d.actual_t_cpa_s:.1f}",
            str(d.alert_ticks),
        )
    return table


def _opt(x: float | None, nd: int) -> str:
    return "—" if x is None else f"{x:.{nd}f}"


def checks_table(checks: list[Check], title: str = "expect") -> Table:
    """A pass/fail table of checks with the measured values beside the bounds."""
    table = Table(title=title, title_justify="left")
    for col in ("check", "measured", "bound", "result"):
        table.add_column(escape(col), overflow="fold")
    for c in checks:
        table.add_row(
            escape(c.name),
            escape(c.measured),
            escape(c.bound),
            "PASS" if c.passed else "[bold red]FAIL[/]",
        )
    return table


def verdict(summary: RunSummary) -> str:
    """One line: how the run ended and its closest approach."""
    ended = f"{summary.stop_reason} at {summary.t_end_s:.1f} s"
    if not summary.pairs:
        return f"verdict: {ended}"
    closest = min(summary.pairs, key=lambda p: p.min_3d_m)
    nmacs = [p for p in summary.pairs if p.nmac]
    nmac = f"NMAC between {', '.join(f'{p.a}–{p.b}' for p in nmacs)}" if nmacs else "no NMAC"
    # The definition applied, named so that a reader knows which it was (the manned one,
    # FAA/EUROCONTROL's, the one TCAS and DO-365 evaluations use, unless metrics.nmac).
    nmac += f" ({summary.nmac_definition.describe()})"
    return (
        f"verdict: {ended}; closest approach {closest.min_3d_m:.0f} m "
        f"({closest.a}–{closest.b} at {closest.t_min_3d_s:.1f} s); {nmac}"
    )


def print_summary(console: Console, summary: RunSummary) -> None:
    """Print a heading, the summary tables and the one-line verdict."""
    console.rule(escape(f"{summary.scenario} · seed {summary.seed}"), align="left")
    for table in summary_tables(summary):
        console.print(table)
    console.print(escape(verdict(summary)))


def _fmt(x: float, spec: str = ".2f") -> str:
    return "—" if math.isnan(x) else f"{x:{spec}}"


# The thesis's chapter 6.1 tracking result (§6.1.4), printed beside ours for comparison.
THESIS_PATH_TRACKING = {
    "x_within_fraction": 0.89,
    "x_peak_m": 0.55,
    "x_sum_m": 26.8433,
    "y_within_fraction": 0.85,
    "y_peak_m": 1.3,
    "y_sum_m": 67.0565,
}


def path_tracking_table(summary: RunSummary) -> Table:
    """The flown track against the smoothed desired path, beside the thesis's §6.1.4: the
    lenient reading (the nearest point of each plan's path) and the strict one (the path
    timed at the plan's ground speed, never reset: :mod:`harness.metrics.timed_tracking`)."""
    table = Table(
        title="path following: flown against the smoothed desired path (thesis Figs. 6.5–6.7)",
        title_justify="left",
    )
    for col in ("aircraft", "reading", "axis", "within band", "peak [m]", "RMS [m]", "Σ|e| [m]",
                "∫|e|dt [m·s]", "samples", "thesis: within, peak, Σ"):  # fmt: skip
        table.add_column(col, justify="left" if col in ("aircraft", "reading", "axis") else "right")
    th = THESIS_PATH_TRACKING
    readings = [("lenient", p) for p in summary.path_tracking]
    readings += [("strict", t.xy) for t in summary.path_tracking_strict]
    for reading, p in readings:
        for axis, band, within, peak, rms, total, integral in (
            ("x (east)", p.x_band_m, p.x_within_fraction, p.x_peak_m, p.x_rms_m, p.x_sum_m,
             p.x_integral_m_s),
            ("y (north)", p.y_band_m, p.y_within_fraction, p.y_peak_m, p.y_rms_m, p.y_sum_m,
             p.y_integral_m_s),
        ):  # fmt: skip
            key = axis[0]
            table.add_row(
                escape(p.aircraft),
                reading,
                axis,
                f"{100 * within:.1f} % in ±{band:g} m",
                _fmt(peak),
                _fmt(rms),
                f"{total:.2f}",
                f"{integral:.2f}",
                str(p.samples),
                f"{100 * th[f'{key}_within_fraction']:.0f} %, {th[f'{key}_peak_m']:g} m, "
                f"{th[f'{key}_sum_m']:g} m",
            )
    return table


def _goal_table(summary: RunSummary) -> Table:
    table = Table(title="goal", title_justify="left")
    for col in ("aircraft", "goal (E, N) [m]", "closest [m]", "at [s]", "reached at [s]"):
        table.add_column(col, justify="right" if "[" in col else "left")
    for g in summary.goals:
        table.add_row(
            escape(g.aircraft),
            f"({g.goal_enu_m[0]:.0f}, {g.goal_enu_m[1]:.0f})",
            f"{g.min_distance_m:.1f}",
            _fmt(g.t_min_s, ".1f"),
            "never" if g.reached_s is None else f"{g.reached_s:.1f}",
        )
    return table
