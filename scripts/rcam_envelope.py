"""Straight-and-level trim envelope of the JSBSim RCAM over airspeed × altitude.

Trims ``aircraft/rcam`` with JSBSim's own trim at every grid point (equator, heading north,
wings level) and writes ``docs/rcam-envelope.md``: a feasibility matrix, the trim α, δ_T and
δ_th of every point, and which altitudes allow the thesis's 80 m/s and 150 m/s. Where JSBSim
cannot trim, the independent reference implementation of the test suite
(``tests/aircraft/rcam_reference.py``) is solved without control limits to say which limit is
in the way.

Run from the repository root: ``python scripts/rcam_envelope.py [--out docs/rcam-envelope.md]``.
"""

import argparse
import math
import sys
from dataclasses import dataclass
from pathlib import Path

import jsbsim

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests" / "aircraft"))

import rcam_reference as ref  # noqa: E402

from harness.units import FT_TO_M, M_TO_FT, SLUG_TO_KG  # noqa: E402
from harness.world.limits import load_limits  # noqa: E402
from harness.world.models import new_fdm, resolve_model  # noqa: E402

AIRSPEEDS_MPS = (70.0, 80.0, 90.0, 100.0, 110.0, 120.0, 130.0, 140.0, 150.0, 160.0)
ALTITUDES_M = (0.0, 500.0, 1000.0, 1500.0, 2000.0, 3000.0, 4000.0, 6000.0, 8000.0, 10000.0)
OMEGA_EARTH_RPS = 7.292115e-5  # [rad/s]
R_EQUATOR_M = 6378137.0  # [m]
RHO_SLUGFT3_TO_KGM3 = SLUG_TO_KG / FT_TO_M**3


@dataclass(frozen=True)
class Point:
    """One grid point: JSBSim's trim, or the reason there is none.

    Attributes
    ----------
    airspeed_mps, altitude_m : float
        True airspeed [m/s] and altitude above sea level [m].
    feasible : bool
        JSBSim trimmed inside the tailplane and throttle limits.
    alpha_rad, tail_rad, throttle_rad : float or None
        Trim α, δ_T and δ_th per engine [rad]: JSBSim's when feasible, else the unconstrained
        reference solution (None when that has none either).
    note : str
        Why a point is infeasible, or a remark.
    turn_throttle_rad : float or None
        δ_th of a sustained level turn at the bank limit (25°), from the reference model with
        the load factor 1/cos φ on gravity (rate terms neglected) [rad]; None without a trim.
    """

    airspeed_mps: float
    altitude_m: float
    feasible: bool
    alpha_rad: float | None
    tail_rad: float | None
    throttle_rad: float | None
    note: str
    turn_throttle_rad: float | None


def trim_point(airspeed_mps: float, altitude_m: float) -> Point:
    """Trim the RCAM straight and level at one airspeed [m/s] and altitude [m]."""
    lim = load_limits("rcam")
    fdm = new_fdm(resolve_model("rcam"), 1.0 / 120.0)
    fdm["ic/h-sl-ft"] = altitude_m * M_TO_FT
    fdm["ic/vt-fps"] = airspeed_mps * M_TO_FT
    fdm["ic/lat-geod-deg"] = 0.0
    fdm["ic/psi-true-deg"] = 0.0
    fdm.run_ic()
    rho = float(fdm["atmosphere/rho-slugs_ft3"]) * RHO_SLUGFT3_TO_KGM3
    r_m = R_EQUATOR_M + altitude_m
    g_eff = float(fdm["accelerations/gravity-ft_sec2"]) * FT_TO_M - OMEGA_EARTH_RPS**2 * r_m
    try:
        turn = ref.trim_level(airspeed_mps, rho, g_eff / math.cos(lim.roll_max_rad))
        turn_dth: float | None = (
            turn.throttle_rad if turn.alpha_rad <= ref.ALPHA_SWITCH_RAD else None
        )
    except RuntimeError:
        turn_dth = None
    try:
        fdm["simulation/do_simple_trim"] = 1
        alpha = float(fdm["aero/alpha-rad"])
        tail = float(fdm["fcs/elevator-pos-rad"])
        dth = float(fdm["fcs/throttle-pos-rad[0]"])
        inside = (
            lim.elevator_min_rad <= tail <= lim.elevator_max_rad
            and lim.throttle_min_rad is not None
            and lim.throttle_max_rad is not None
            and lim.throttle_min_rad <= dth <= lim.throttle_max_rad
        )
        note = "stall branch (α > 14.5°)" if alpha > ref.ALPHA_SWITCH_RAD else ""
        return Point(airspeed_mps, altitude_m, inside, alpha, tail, dth, note, turn_dth)
    except jsbsim.TrimFailureError:
        pass
    try:
        sol = ref.trim_level(airspeed_mps, rho, g_eff)
    except RuntimeError:
        note = "beyond C_L,max: no trim α exists"
        return Point(airspeed_mps, altitude_m, False, None, None, None, note, None)
    reasons = []
    if lim.throttle_max_rad is not None and sol.throttle_rad > lim.throttle_max_rad:
        reasons.append(f"needs δ_th {math.degrees(sol.throttle_rad):.1f}° > 10°")
    if lim.throttle_min_rad is not None and sol.throttle_rad < lim.throttle_min_rad:
        reasons.append(f"needs δ_th {math.degrees(sol.throttle_rad):.2f}° < 0.5°")
    if sol.tail_rad < lim.elevator_min_rad or sol.tail_rad > lim.elevator_max_rad:
        reasons.append(f"needs δ_T {math.degrees(sol.tail_rad):.1f}°")
    if sol.alpha_rad > ref.ALPHA_SWITCH_RAD:
        reasons.append(f"α {math.degrees(sol.alpha_rad):.1f}° past the stall break")
    note = "; ".join(reasons) or "JSBSim trim failed"
    return Point(
        airspeed_mps,
        altitude_m,
        False,
        sol.alpha_rad,
        sol.tail_rad,
        sol.throttle_rad,
        note,
        turn_dth,
    )


def _deg(x: float | None, digits: int = 2) -> str:
    return "–" if x is None else f"{math.degrees(x):.{digits}f}"


def _band(points: list[Point], airspeed_mps: float, attached: bool = False) -> list[float]:
    return [
        p.altitude_m
        for p in points
        if p.airspeed_mps == airspeed_mps
        and p.feasible
        and (not attached or (p.alpha_rad is not None and p.alpha_rad <= ref.ALPHA_SWITCH_RAD))
    ]


def _span(band: list[float]) -> str:
    return f"{band[0]:.0f} m to {band[-1]:.0f} m" if band else "no altitude of the grid"


def _at(points: list[Point], airspeed_mps: float, altitude_m: float) -> Point:
    return next(q for q in points if q.airspeed_mps == airspeed_mps and q.altitude_m == altitude_m)


TURN_MARGIN = 0.9  # sustained 25° turn with at most 90 % of the maximum δ_th


def recommended_altitude(points: list[Point], airspeed_mps: float) -> Point | None:
    """Lowest feasible grid altitude where a 25° turn needs at most 90 % of the throttle."""
    for h in ALTITUDES_M:
        p = _at(points, airspeed_mps, h)
        if (
            p.feasible
            and p.turn_throttle_rad is not None
            and p.turn_throttle_rad <= TURN_MARGIN * ref.THROTTLE_MAX_RAD
        ):
            return p
    return None


def render(points: list[Point]) -> str:
    """The Markdown report."""
    lines = [
        "# RCAM straight-and-level trim envelope",
        "",
        "Generated by `scripts/rcam_envelope.py` from the JSBSim model `aircraft/rcam` (JSBSim "
        f"{jsbsim.__version__}, standard atmosphere, equator, heading north). A point is feasible "
        "when JSBSim's full trim succeeds with the tailplane inside −25°…+10° and each throttle "
        "inside 0.5°…10° (δ_th; thrust δ_th·m·g per engine). Infeasible points show the "
        "reference model's unconstrained trim and the limit it breaks. The last column is the "
        "δ_th a sustained level turn at the 25° bank limit would need (reference model, load "
        "factor 1/cos 25° = 1.10, rate terms neglected).",
        "",
        "## Feasibility (✓ trims, ~ trims only past the 14.5° stall break, ✗ does not)",
        "",
        "| V [m/s] \\ h [m] | " + " | ".join(f"{h:.0f}" for h in ALTITUDES_M) + " |",
        "|---|" + "---|" * len(ALTITUDES_M),
    ]
    for v in AIRSPEEDS_MPS:
        cells = []
        for h in ALTITUDES_M:
            p = _at(points, v, h)
            stalled = p.alpha_rad is not None and p.alpha_rad > ref.ALPHA_SWITCH_RAD
            cells.append(("~" if stalled else "✓") if p.feasible else "✗")
        lines.append(f"| {v:.0f} | " + " | ".join(cells) + " |")
    lines += [
        "",
        "## Trim values",
        "",
        "| V [m/s] | h [m] | feasible | α [°] | δ_T [°] | δ_th [°] | note | 25° turn δ_th [°] |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for p in points:
        lines.append(
            f"| {p.airspeed_mps:.0f} | {p.altitude_m:.0f} | {'yes' if p.feasible else 'no'} | "
            f"{_deg(p.alpha_rad)} | {_deg(p.tail_rad)} | {_deg(p.throttle_rad)} | {p.note} | "
            f"{_deg(p.turn_throttle_rad)} |"
        )
    band80, band80a = _band(points, 80.0), _band(points, 80.0, attached=True)
    band150 = _band(points, 150.0)
    at80 = _at(points, 80.0, 1000.0)
    best = recommended_altitude(points, 150.0)
    lines += [
        "",
        "## The thesis's flight conditions",
        "",
        f"At **80 m/s** the RCAM trims from {_span(band80)} on this grid, with α below the "
        f"stall break from {_span(band80a)}. Chapters 5 and 6.2 fly it near 1000 m, well inside: "
        f"there α = {_deg(at80.alpha_rad, 2)}°, δ_T = {_deg(at80.tail_rad, 2)}°, "
        f"δ_th = {_deg(at80.throttle_rad, 2)}° of 10°. At **150 m/s** it trims from "
        f"{_span(band150)}: lower down, the drag at 150 m/s (at least 0.13·q̄·S) exceeds the "
        "two engines' 2·0.1745·m·g, and the unconstrained trim needs more than 10° of δ_th.",
        "",
    ]
    if best is not None:
        below = [h for h in band150 if h < best.altitude_m]
        tight = (
            f"from {below[0]:.0f} m to {below[-1]:.0f} m the throttle is nearly saturated and an "
            "avoidance turn bleeds speed."
            if below
            else "it is the lower edge of the band."
        )
        lines.append(
            "**Recommendation for the chapter-4 head-on scenarios (two aircraft at 150 m/s):** "
            f"fly them at **{best.altitude_m:.0f} m**, the lowest grid altitude where the RCAM "
            f"not only trims at 150 m/s (α {_deg(best.alpha_rad, 1)}°, "
            f"δ_T {_deg(best.tail_rad, 1)}°, δ_th {_deg(best.throttle_rad, 1)}°) but can also "
            "hold a level 25° banked avoidance turn with throttle to spare (δ_th ≈ "
            f"{_deg(best.turn_throttle_rad, 1)}° of 10°, at most {TURN_MARGIN:.0%} of it). "
            "Higher altitudes leave more thrust margin, but the thesis's controller constants "
            "assume the report's ρ = 1.225 kg/m³ (its 1051.05 is 0.5·ρ·S·c̄), so the lowest "
            "workable altitude keeps the simulated dynamic pressure closest to what that "
            f"controller was designed for; {tight}"
        )
    return "\n".join(lines) + "\n"


def main() -> None:
    """Trim the grid and write the report."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=ROOT / "docs" / "rcam-envelope.md")
    args = parser.parse_args()
    points = [trim_point(v, h) for v in AIRSPEEDS_MPS for h in ALTITUDES_M]
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(render(points), encoding="utf-8")
    print(f"wrote {args.out}: {sum(p.feasible for p in points)} of {len(points)} points trim")


if __name__ == "__main__":
    main()
