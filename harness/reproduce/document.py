"""The tables of ``results.json`` beside the thesis's: ``docs/results/README.md`` whole, and
the generated blocks of the project README (``<!-- BEGIN results.* -->``).

Everything here is rendered from the results; the thesis's own figures are printed beside
ours for comparison only (Table 4.1, §6.1.4, L1604), never used as measured values.
"""

from typing import Any

from harness.replay.eq84 import eq84_block
from harness.reproduce.ch6_1_tables import (
    ch6_1_followers_table,
    ch6_1_sensitivity_table,
    ch6_1_table,
)
from harness.reproduce.formatting import metres as _m
from harness.reproduce.formatting import pct as _pct
from harness.reproduce.formatting import span as _range
from harness.reproduce.formatting import spread as _spread
from harness.run.table41 import CASES, THESIS_TABLE_4_1_M

CH4_CASES = CASES
D_SAFE_CH4_M = 1852.0  # [m] chapter 4's D_safe

BOX_NEAR_M, BOX_FAR_M = 61.0, 823.0
"""The autoland touchdown box beyond the threshold [m] (FAA AC 120-28D: 200–2700 ft)."""
SINK_MAX_MPS = 1.5  # [m/s] the largest sink rate at touchdown
CENTRELINE_MAX_M = 8.0  # [m] the largest offset from the centreline at touchdown


def ch4_table(r: dict[str, Any]) -> str:
    """Table 4.1 beside the thesis's, and the noise sweep."""
    lines = [
        "| scenario | case | thesis [m] | with S&A [m] | without S&A [m] | ρ | ψ* [°] |",
        "|---|---|---|---|---|---|---|",
    ]
    for n, row in r["table_4_1"].items():
        first, largest = row["first_turn_deg"], row["psi_star_deg"]
        if first is None:
            psi = "—"
        elif largest is None or largest - first < 0.1:
            psi = f"{first:.1f}"
        else:
            psi = f"{first:.1f} → {largest:.1f}"
        rho = "—" if row["rho"] is None else f"{row['rho']:.3f}"
        lines.append(
            f"| {n} | {CH4_CASES[n]} | {THESIS_TABLE_4_1_M[n]:.0f} | {row['with_sa_m']:.0f} |"
            f" {row['without_sa_m']:.0f} | {rho} | {psi} |"
        )
    runs = r["noise"]["runs"]
    seeds = len(next(iter(runs.values()))["seeds"])
    worst = min(min(v["min_3d_m"]) for v in runs.values())
    kept = all(min(v["min_3d_m"]) >= D_SAFE_CH4_M for v in runs.values())
    lines += [
        "",
        f"With ADS-B noise, latency and loss (`scenarios/thesis/sensor_noise.set`), {seeds}"
        f" seed{'s' if seeds > 1 else ''} per scenario: closest approach min / median / max [m]",
        "",
        "| scenario | " + " | ".join(runs) + " |",
        "|---|" + "---|" * len(runs),
        "| with noise | " + " | ".join(_spread(v["min_3d_m"]) for v in runs.values()) + " |",
        "",
        f"Every run {'keeps' if kept else 'does not keep'} D_safe ({D_SAFE_CH4_M:.0f} m):"
        f" the closest is {worst:.0f} m.",
    ]
    return "\n".join(lines)


def ch4_flight_table(r: dict[str, Any]) -> str:
    """How UAV-B flew each avoidance: back on its track, its bank and roll rate, its speed."""
    lines = [
        "| scenario | expect met | off the track at the end [m] | off the heading at the end [°] |"
        " bank max [°] | roll rate max [°/s] | airspeed [m/s] | saturated |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for n, row in r["table_4_1"].items():
        lines.append(
            f"| {n} | {'yes' if row['expect_met'] else 'no'} |"
            f" {abs(row['final_cross_track_m']):.1f} | {abs(row['final_heading_error_deg']):.2f} |"
            f" {row['roll_max_deg']:.1f} | {row['roll_rate_max_dps']:.2f} |"
            f" {_range(row['airspeed_mps'][0], row['airspeed_mps'][1], 2)} |"
            f" {_pct(row['saturated_fraction'])} |"
        )
    return "\n".join(lines)


def ch4_more_table(r: dict[str, Any]) -> str:
    """The two-intruder encounters: closest approaches with and without, the planner's
    phases, and where the ownship ends."""
    lines = [
        "| scenario | closest approach with S&A [m] | without S&A [m] |"
        " first turn, largest ψ* [°] | planner's phases [s] |"
        " at the end: off the track [m], off the heading [°] | expect met |",
        "|---|---|---|---|---|---|---|",
    ]
    for n, m in r.get("more", {}).items():
        closest = ", ".join(f"{k} {v:.0f}" for k, v in m["closest_m"].items())
        without = ", ".join(f"{k} {v:.0f}" for k, v in m["closest_without_sa_m"].items())
        phases = ", ".join(f"{ph} {t:.1f}" for ph, t in m["phases"])
        turn = f"{_m(m['first_turn_deg'], 1)}, {_m(m['psi_star_deg'], 1)}"
        lines.append(
            f"| {n} | {closest} | {without} | {turn} | {phases} |"
            f" {abs(m['final_cross_track_m']):.1f}, {abs(m['final_heading_error_deg']):.2f} |"
            f" {'yes' if m['expect_met'] else 'no'} |"
        )
    return "\n".join(lines)


def ch4_noise_table(r: dict[str, Any]) -> str:
    """The noise sweep per scenario: closest approach and the expect blocks met."""
    lines = [
        "| scenario | runs | closest approach min / median / max [m] | expect met |",
        "|---|---|---|---|",
    ]
    for n, v in r["noise"]["runs"].items():
        met = v.get("expect_met") or []
        lines.append(
            f"| {n} | {len(v['seeds'])} | {_spread(v['min_3d_m'])} | {sum(met)}/{len(met)} |"
        )
    return "\n".join(lines)


def ch5_tracking_table(r: dict[str, Any]) -> str:
    """The energy controller's tracking cases: errors, demands, roll, saturation."""
    lines = [
        "| case | seed | pitch error RMS / max [°] | altitude error RMS / max [m] |"
        " elevator [°] | throttle [°] | airspeed [m/s] | roll max, roll error max [°] |"
        " saturated |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for n, c in r["tracking"].items():
        alt = (
            "—"
            if c["altitude_error_rms_m"] is None
            else f"{c['altitude_error_rms_m']:.2f} / {c['altitude_error_max_m']:.2f}"
        )
        roll = (
            "—"
            if c.get("roll_error_max_deg") is None
            else f"{c['roll_max_deg']:.1f}, {c['roll_error_max_deg']:.2f}"
        )
        lines.append(
            f"| {n} | {c['seed']} | {c['pitch_error_rms_deg']:.3f} /"
            f" {c['pitch_error_max_deg']:.3f} | {alt} |"
            f" {_range(c['elevator_min_deg'], c['elevator_max_deg'], 1)} |"
            f" {_range(c['throttle_min_deg'], c['throttle_max_deg'], 2)} |"
            f" {_range(c['airspeed_min_mps'], c['airspeed_max_mps'], 2)} | {roll} |"
            f" {_pct(c['saturated_fraction'])} |"
        )
    return "\n".join(lines)


def ch5_table(r: dict[str, Any]) -> str:
    """The tracking cases' figures and the BBO landing's."""
    lines = [ch5_tracking_table(r)]
    b = r["bbo_landing"]
    ids = list(b["closest_m"])
    lines += [
        "",
        f"The BBO landing (`ch5_bbo_landing`, seed {b['seed']}, {b['plans']} plans):",
        "",
        "| | " + " | ".join(ids) + " |",
        "|---|" + "---|" * len(ids),
        "| closest approach with the planner [m] (D_safe 200 m) | "
        + " | ".join(f"{b['closest_m'][i]:.0f}" for i in ids)
        + " |",
        "| without the planner [m] | "
        + " | ".join(f"{b['closest_without_planner_m'][i]:.0f}" for i in ids)
        + " |",
        "",
        _touchdown(b["landing"]),
    ]
    return "\n".join(lines)


def _touchdown(d: dict[str, Any] | None) -> str:
    if not d:
        return "It did not touch down."
    aim = d["aim_point_distance_m"]
    return (
        f"Touchdown at {d['t_s']:.0f} s: {d['sink_rate_mps']:.2f} m/s sink,"
        f" {abs(aim):.0f} m {'past' if aim >= 0 else 'before'} the aim point,"
        f" {abs(d['centreline_offset_m']):.1f} m off the centreline."
    )


def ch6_2_table(r: dict[str, Any]) -> str:
    """The separations, the touchdown and the controls."""
    closest = ", ".join(f"{v:.0f}" for v in r["closest_m"].values())
    without = ", ".join(f"{v:.0f}" for v in r["closest_without_planner_m"].values())
    e, t = r["elevator_deg"], r["throttle_deg"]
    return "\n".join(
        [
            f"Seed {r['seed']}, logged at {r['log_hz']} Hz: closest approach to the three"
            f" intruders {closest} m ({without} m without the planner) against the safety"
            f" distance of 300 m. {_touchdown(r['landing'])} Largest roll {r['roll_max_deg']:.1f}°;"
            f" elevator {e[0]:.1f} … {e[1]:.1f}°, aileron up to {r['aileron_max_deg']:.1f}°,"
            f" rudder up to {r['rudder_max_deg']:.1f}°, throttle {t[0]:.2f} … {t[1]:.2f}°;"
            f" saturated {_pct(r['saturated_fraction'])} of the time.",
        ]
    )


def ch6_2_e_tra_table(r: dict[str, Any]) -> str:
    """Eq. (84) every way: the time RMS, as printed at each rate, the axis ratios."""
    return eq84_block(r["e_tra_deg"]).rstrip("\n")


def in_box(aim_point_m: float | None, aim_m: float, sink: float, offset: float) -> bool:
    """The touchdown is inside the autoland box."""
    if aim_point_m is None:
        return False
    beyond = aim_point_m + aim_m
    return (
        BOX_NEAR_M <= beyond <= BOX_FAR_M
        and sink <= SINK_MAX_MPS
        and abs(offset) <= CENTRELINE_MAX_M
    )


def _landing_rows(r: dict[str, Any]) -> list[str]:
    """One table row per scenario: the seeds in the box, and the spread of each figure."""
    out = []
    for n, d in r.items():
        rows = [
            (a, s, c)
            for a, s, c, o in zip(
                d["aim_point_distance_m"], d["sink_rate_mps"], d["centreline_offset_m"],
                d["outcome"], strict=True,
            )
            if o == "landed"
        ]  # fmt: skip
        box = sum(in_box(d["aim_point_m"], a, s, c) for a, s, c in rows)
        out.append(
            f"| {n} | {len(d['seeds'])} | {len(rows)} | {box} |"
            f" {_spread([a for a, _, _ in rows])} | {_spread([s for _, s, _ in rows], 2)} |"
            f" {_spread([abs(c) for _, _, c in rows], 1)} |"
        )
    return out


LANDING_HEADER = (
    "| scenario | seeds | landed | in the box | past the aim point [m] | sink [m/s] |"
    " off the centreline [m] |\n|---|---|---|---|---|---|---|"
)


VARIANT_TITLES = {
    "flare_12m": "flaring from 12 m instead of 15 m",
    "flare_12m_glide_path_aim": "flaring from 12 m, the glide path meeting the runway at the"
    " aim point (`approach.aim: glide_path`): the guidance before both changes but the flare"
    " closed on the aircraft's height",
}


def landings_table(r: dict[str, Any]) -> str:
    """Per scenario: the seeds in the box, and the spread of each figure; the earlier settings
    beside, when flown."""
    scenarios = {k: v for k, v in r.items() if k != "variants"}
    lines = [
        f"The box: touchdown {BOX_NEAR_M:.0f}–{BOX_FAR_M:.0f} m beyond the threshold (FAA AC"
        " 120-28D's 200–2700 ft; with the aim point 300 m beyond the threshold, 239 m before to"
        f" 523 m past it), sink at most {SINK_MAX_MPS} m/s, within {CENTRELINE_MAX_M:.0f} m of"
        " the centreline. As shipped (a 15 m flare closed on the wheels' height, the glide path"
        " aimed short of the aim point by the flare's float):",
        "",
        LANDING_HEADER,
        *_landing_rows(scenarios),
    ]
    for v, flown in (r.get("variants") or {}).items():
        lines += ["", f"The same scenarios {VARIANT_TITLES[v]}:", "", LANDING_HEADER,
                  *_landing_rows(flown)]  # fmt: skip
    lines += ["", "Each figure: min / median / max over the seeds that landed."]
    closest = {n: d["closest_m"] for n, d in scenarios.items() if any(d.get("closest_m") or [])}
    if closest:
        lines += [
            "",
            "Closest approach to each intruder over the seeds, min / median / max [m]:",
            "",
            "| scenario | intruder | closest approach [m] |",
            "|---|---|---|",
        ]
        for n, per_seed in closest.items():
            for who in per_seed[0]:
                lines.append(f"| {n} | {who} | {_spread([c[who] for c in per_seed])} |")
    return "\n".join(lines)


def blocks(results: dict[str, Any]) -> dict[str, str]:
    """The generated blocks of every experiment present, keyed ``results.NAME``."""
    render = {
        "ch4": ch4_table,
        "ch5": ch5_table,
        "ch6_1": ch6_1_table,
        "ch6_2": ch6_2_table,
        "landings": landings_table,
    }
    out = {f"results.{k}": f(results[k]) for k, f in render.items() if k in results}
    if "ch4" in results and "expect_met" in next(iter(results["ch4"]["table_4_1"].values())):
        out["results.ch4_flight"] = ch4_flight_table(results["ch4"])
        out["results.ch4_noise"] = ch4_noise_table(results["ch4"])
    if "more" in results.get("ch4", {}):
        out["results.ch4_more"] = ch4_more_table(results["ch4"])
    if "ch5" in results:
        out["results.ch5_tracking"] = ch5_tracking_table(results["ch5"])
    if "ch6_2" in results:
        out["results.ch6_2_e_tra"] = ch6_2_e_tra_table(results["ch6_2"])
    if "sensitivity" in results.get("ch6_1", {}):
        out["results.ch6_1_sensitivity"] = ch6_1_sensitivity_table(results["ch6_1"])
    if "followers" in results.get("ch6_1", {}):
        out["results.ch6_1_followers"] = ch6_1_followers_table(results["ch6_1"])
    return {k: v.rstrip("\n") + "\n" for k, v in out.items()}  # a block ends its last line


README_BLOCKS = (
    "results.ch4",
    "results.ch5",
    "results.ch6_1",
    "results.ch6_2",
    "results.ch6_2_e_tra",
)
"""The blocks the project README shows (docs/results/README.md shows them all)."""
DOC_BLOCKS = {
    "README.md": README_BLOCKS,
    "docs/planning-mdp2d.md": (
        "results.ch6_1",
        "results.ch6_1_followers",
        "results.ch6_1_sensitivity",
    ),
    "docs/planning-mdp3d.md": ("results.ch6_2", "results.ch6_2_e_tra", "results.landings"),
    "docs/planning-bbo.md": ("results.ch5", "results.landings"),
    "docs/flight-control.md": ("results.ch5_tracking",),
    "docs/sense-and-avoid.md": ("results.ch4_flight", "results.ch4_noise", "results.ch4_more"),
}
"""The project's pages, relative to its root, and the blocks each shows."""
