"""Pass criteria: a scenario's ``expect:`` block checked against a run's summary."""

import math
from dataclasses import dataclass

from harness.run.summary import RunSummary, StopReason
from harness.scenario.model import Expect


@dataclass(frozen=True)
class Check:
    """One criterion, its bound and what was measured.

    Attributes
    ----------
    name : str
        What is checked, e.g. ``min_separation_3d_m[own-intr1]``.
    measured : str
        The measured value, formatted with its unit.
    bound : str
        The bound, formatted with its comparison and unit.
    passed : bool
        Whether the measurement meets the bound.
    """

    name: str
    measured: str
    bound: str
    passed: bool


def check_expectations(summary: RunSummary, expect: Expect) -> list[Check]:
    """Every check the ``expect:`` block asks for, in a stable order."""
    checks: list[Check] = []
    if expect.completes:
        ok = summary.stop_reason == StopReason.COMPLETED
        checks.append(Check("completes", f"{summary.stop_reason}", "completed", ok))
    for p in summary.pairs:
        pair = f"{p.a}-{p.b}"
        if expect.min_separation_3d_m is not None:
            b = expect.min_separation_3d_m
            checks.append(
                Check(
                    f"min_separation_3d_m[{pair}]",
                    f"{p.min_3d_m:.1f} m",
                    f">= {b:g} m",
                    p.min_3d_m >= b,
                )
            )
        if expect.max_min_separation_3d_m is not None:
            b = expect.max_min_separation_3d_m
            checks.append(
                Check(
                    f"max_min_separation_3d_m[{pair}]",
                    f"{p.min_3d_m:.1f} m",
                    f"<= {b:g} m",
                    p.min_3d_m <= b,
                )
            )
        if expect.min_horizontal_separation_m is not None:
            b = expect.min_horizontal_separation_m
            checks.append(
                Check(
                    f"min_horizontal_separation_m[{pair}]",
                    f"{p.min_horizontal_m:.1f} m",
                    f">= {b:g} m",
                    p.min_horizontal_m >= b,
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
    return checks
