"""Pass criteria: a scenario's ``expect:`` block checked against a run's summary."""

import math

from harness.metrics.check import Check
from harness.metrics.control import check_control
from harness.metrics.summary import RunSummary, StopReason
from harness.scenario.judging import DetectionExpect, Expect, RouteExpect
from harness.scenario.runway import TouchdownExpect


def check_expectations(summary: RunSummary, expect: Expect, d_safe_m: float) -> list[Check]:
    """Every check the ``expect:`` block asks for, in a stable order.

    ``d_safe_m`` [m] is the scenario's detection separation (``detect.d_safe_m``): an intruder
    whose true closest approach is inside it is a conflict that should have been alerted.
    """
    checks: list[Check] = []
    if expect.completes:
        good = [StopReason.COMPLETED]
        if expect.landed:
            good.append(StopReason.LANDED)  # a landing is a good end too
        ok = summary.stop_reason in good
        checks.append(Check("completes", f"{summary.stop_reason}", " or ".join(good), ok))
    if expect.landed is not None:
        checks.append(_landed_check(summary, expect.landed))
    if expect.touchdown is not None:
        checks.extend(_touchdown_checks(summary, expect.touchdown))
    for p in summary.pairs:
        pair = f"{p.a}-{p.b}"
        for name, value, bound, at_least in (
            ("min_separation_3d_m", p.min_3d_m, expect.min_separation_3d_m, True),
            ("max_min_separation_3d_m", p.min_3d_m, expect.max_min_separation_3d_m, False),
            (
                "min_horizontal_separation_m",
                p.min_horizontal_m,
                expect.min_horizontal_separation_m,
                True,
            ),
        ):
            if bound is not None:
                checks.append(_bounded(f"{name}[{pair}]", value, bound, at_least, " m", ".1f"))
        if expect.max_loss_of_separation_s is not None:
            b = expect.max_loss_of_separation_s
            checks.append(
                Check(
                    f"max_loss_of_separation_s[{pair}]",
                    f"{p.time_lost_s:.1f} s within {p.loss_threshold_m:g} m",
                    f"<= {b:g} s",
                    p.time_lost_s <= b,
                )
            )
        if expect.no_nmac is not None:
            checks.append(
                Check(
                    f"no_nmac[{pair}]",
                    "NMAC" if p.nmac else "no NMAC",
                    "no NMAC" if expect.no_nmac else "NMAC",
                    p.nmac != expect.no_nmac,
                )
            )
    if expect.detection is not None:
        checks.extend(_detection_checks(summary, expect.detection, d_safe_m))
    if expect.route is not None:
        checks.extend(_route_checks(summary, expect.route))
    by_id = {t.aircraft: t for t in summary.tracking}
    for aid, spec in expect.tracking.items():
        t = by_id[aid]
        for label, measured, bound, unit in (
            (
                "max_heading_error_deg",
                math.degrees(t.max_heading_error_rad),
                spec.max_heading_error_deg,
                "°",
            ),
            ("max_altitude_error_m", t.max_altitude_error_m, spec.max_altitude_error_m, " m"),
            (
                "max_airspeed_error_mps",
                t.max_airspeed_error_mps,
                spec.max_airspeed_error_mps,
                " m/s",
            ),
        ):
            if bound is None:
                continue
            ok = not math.isnan(measured) and measured <= bound
            shown = "never steady" if math.isnan(measured) else f"{measured:.2f}{unit}"
            checks.append(Check(f"{label}[{aid}]", shown, f"<= {bound:g}{unit}", ok))
    if expect.goal is not None:
        checks.append(_goal_check(summary, expect.goal.aircraft))
    checks.extend(check_control(summary.control, expect.control))
    return checks


def _goal_check(summary: RunSummary, aircraft: str) -> Check:
    """Whether ``aircraft`` came within the goal's distance (``expect.goal``)."""
    g = next((x for x in summary.goals if x.aircraft == aircraft), None)
    if g is None:
        return Check(f"goal[{aircraft}]", "not monitored", "reached", False)
    shown = f"closest {g.min_distance_m:.1f} m at {g.t_min_s:.1f} s"
    return Check(f"goal[{aircraft}]", shown, f"<= {g.within_m:g} m", g.reached_s is not None)


def _bounded(name: str, value: float, bound: float, at_least: bool, unit: str, fmt: str) -> Check:
    """A check that ``value`` is at least (or at most) ``bound``, both in ``unit``."""
    ok = value >= bound if at_least else value <= bound
    return Check(name, f"{value:{fmt}}{unit}", f"{'>=' if at_least else '<='} {bound:g}{unit}", ok)


def _landed_check(summary: RunSummary, landed: bool) -> Check:
    """Whether the run ended in a landing, as ``expect.landed`` asks."""
    rec = summary.landing
    if rec is None:
        measured = "no touchdown"
    else:
        where = f"runway {rec.runway}" if rec.runway else "off every runway"
        measured = f"{rec.outcome} ({where}) at {rec.t_s:.1f} s"
    did = summary.stop_reason == StopReason.LANDED
    return Check("landed", measured, "landed" if landed else "not landed", did == landed)


def _touchdown_checks(summary: RunSummary, spec: TouchdownExpect) -> list[Check]:
    """``expect.touchdown``'s bounds on the touchdown record; all fail without a landing."""
    rec = summary.landing
    bounds = (
        ("sink_rate_mps", spec.max_sink_rate_mps, " m/s"),
        ("aim_point_distance_m", spec.max_aim_point_distance_m, " m"),
        ("centreline_offset_m", spec.max_centreline_offset_m, " m"),
        ("bank_deg", spec.max_bank_deg, "°"),
    )
    checks: list[Check] = []
    if spec.runway is not None:
        got = rec.runway if rec is not None else None
        checks.append(
            Check("touchdown.runway", str(got or "none"), spec.runway, got == spec.runway)
        )
    for name, bound, unit in bounds:
        if bound is None:
            continue
        if rec is None or rec.runway is None:
            shown = "no touchdown" if rec is None else "off every runway"
            checks.append(Check(f"touchdown.{name}", shown, f"<= {bound:g}{unit}", False))
            continue
        v = abs(float(getattr(rec, name)))
        ok = not math.isnan(v) and v <= bound
        checks.append(Check(f"touchdown.{name}", f"{v:.2f}{unit}", f"<= {bound:g}{unit}", ok))
    if spec.beyond_threshold_m is not None:
        near, far = spec.beyond_threshold_m
        x = math.nan if rec is None else float(rec.threshold_distance_m)
        shown = "no touchdown" if rec is None or math.isnan(x) else f"{x:.1f} m"
        ok = not math.isnan(x) and near <= x <= far
        checks.append(Check("touchdown.beyond_threshold", shown, f"{near:g}…{far:g} m", ok))
    return checks


def _detection_checks(summary: RunSummary, spec: DetectionExpect, d_safe_m: float) -> list[Check]:
    checks: list[Check] = []
    for d in summary.detection:
        conflict = d.actual_min_3d_m < d_safe_m
        alerted = d.first_alert_s is not None
        if spec.all_conflicts_alerted and conflict:
            checks.append(
                Check(
                    f"alerted[{d.aircraft}]", "alerted" if alerted else "missed", "alerted", alerted
                )
            )
        if spec.no_false_alerts and not conflict:
            checks.append(
                Check(
                    f"no_false_alert[{d.aircraft}]",
                    f"{d.alert_ticks} alert ticks",
                    "0 alert ticks",
                    d.alert_ticks == 0,
                )
            )
        if spec.min_warning_time_s is not None and conflict:
            w = d.warning_time_s
            checks.append(
                Check(
                    f"min_warning_time_s[{d.aircraft}]",
                    "no alert" if w is None else f"{w:.1f} s",
                    f">= {spec.min_warning_time_s:g} s",
                    w is not None and w >= spec.min_warning_time_s,
                )
            )
    if spec.no_link_loss and summary.link is not None:
        link = summary.link
        ok = link.missing == 0 and link.counts.get("accepted", 0) >= link.feed_sent
        checks.append(
            Check(
                "no_link_loss",
                f"{link.counts.get('accepted', 0)}/{link.feed_sent} accepted, "
                f"{link.missing} missing",
                "all accepted",
                ok,
            )
        )
    return checks


def _route_checks(summary: RunSummary, spec: RouteExpect) -> list[Check]:
    checks: list[Check] = []
    for r in summary.route:
        if spec.max_final_cross_track_m is not None:
            b = spec.max_final_cross_track_m
            checks.append(
                Check(
                    f"final_cross_track_m[{r.aircraft}]",
                    f"{r.final_cross_track_m:.1f} m",
                    f"|x| <= {b:g} m",
                    abs(r.final_cross_track_m) <= b,
                )
            )
        if spec.max_final_heading_error_deg is not None:
            b = spec.max_final_heading_error_deg
            e = math.degrees(r.final_heading_error_rad)
            checks.append(
                Check(
                    f"final_heading_error_deg[{r.aircraft}]",
                    f"{e:.2f}°",
                    f"|x| <= {b:g}°",
                    abs(e) <= b,
                )
            )
    return checks
