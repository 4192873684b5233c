"""Encounters built backward from their closest approach.

Given the ownship (model, speed V_o, heading ψ_o, altitude h) and the intruder (model,
speed V_i, heading ψ_o + Δψ), the horizontal miss m (signed: positive when the intruder
passes on the ownship's right), the vertical miss Δh and the time T to the closest approach:
the ownship is at the CPA at the origin at T, the intruder at m·n, where n is the horizontal
unit vector normal to the relative velocity v_r = v_i − v_o on the ownship's right
(n·right ≥ 0; ahead when v_r is along the ownship's lateral axis). Since m·n ⊥ v_r, that
is the closest approach of the straight-line encounter, and the start is each position
less its velocity times T. Both fly straight and level at constant speed (no wind), so the
geometry holds until the ownship avoids or the intruder changes its speed.
"""

import math
from typing import Any

import numpy as np

from harness.campaign.text import scenario_text
from harness.campaign.values import Params
from harness.geometry import wrap_pi
from harness.scenario.planners import DggSpec

OWN_ID, INTRUDER_ID = "ownship", "intruder"
OWN_ICAO, INTRUDER_ICAO = 0xC0FFEE, 0xA0000A
ORIGIN = {"lat_deg": 45.5, "lon_deg": -73.6, "alt_m": 0.0}


def _unit(heading_deg: float) -> np.ndarray:
    h = math.radians(heading_deg)
    return np.array([math.sin(h), math.cos(h)])


def encounter_geometry(p: Params) -> dict[str, Any]:
    """Start positions [m] (ENU), headings [deg] and the derived geometry of ``p``.

    Raises
    ------
    ValueError
        A relative velocity of zero (the same course and speed never meet).
    """
    v_o, v_i = float(p["ownship.speed_mps"]), float(p["intruder.speed_mps"])
    psi_o = float(p["ownship.heading_deg"]) % 360.0
    psi_i = (psi_o + float(p["relative_heading_deg"])) % 360.0
    vo, vi = v_o * _unit(psi_o), v_i * _unit(psi_i)
    vr = vi - vo
    speed_r = float(np.hypot(*vr))
    if speed_r < 1e-6:
        raise ValueError("the ownship and the intruder fly the same velocity: no encounter")
    n = np.array([vr[1], -vr[0]]) / speed_r
    right = np.array([math.cos(math.radians(psi_o)), -math.sin(math.radians(psi_o))])
    side = float(n @ right)
    if abs(side) < 1e-9:
        side = float(n @ _unit(psi_o))
    n = n if side >= 0.0 else -n
    t_cpa = float(p["time_to_cpa_s"])
    miss = float(p["horizontal_miss_m"])
    own0 = -vo * t_cpa
    intr0 = miss * n - vi * t_cpa
    rel0 = intr0 - own0
    bearing = math.degrees(wrap_pi(math.atan2(rel0[0], rel0[1]) - math.radians(psi_o)))
    return {
        "own_start_m": own0,
        "intruder_start_m": intr0,
        "own_heading_deg": psi_o,
        "intruder_heading_deg": psi_i,
        "relative_bearing_deg": bearing,
        "initial_range_m": float(np.hypot(*rel0)),
        "closing_speed_mps": speed_r,
    }


def build_scenario(p: Params, name: str, planner: dict[str, Any] | None = None) -> str:
    """The scenario YAML text of one generated encounter.

    Parameters
    ----------
    p : dict
        The encounter's parameters (dotted names of :class:`GeneratorSource`'s fields).
    name : str
        The scenario's name.
    planner : dict | None
        The ownship's planner section (None: DGG's defaults; a method replaces it per run).
    """
    g = encounter_geometry(p)
    alt = float(p["ownship.altitude_m"])
    t_cpa = float(p["time_to_cpa_s"])
    v_i = float(p["intruder.speed_mps"])
    pilot = {
        "type": "sense_and_avoid",
        **dict(p.get("ownship.pilot", {})),
        "planner": planner or DggSpec(type="dgg").model_dump(),
    }
    intruder: dict[str, Any] = {
        "id": INTRUDER_ID,
        "role": "intruder",
        "model": str(p["intruder.model"]),
        "icao": INTRUDER_ICAO,
        "initial": {
            "position": {
                "enu_m": [*map(float, g["intruder_start_m"]), alt + float(p["vertical_miss_m"])]
            },
            "heading_deg": round(g["intruder_heading_deg"], 9),
            "airspeed_mps": v_i,
        },
    }
    dv = float(p["intruder.speed_change_mps"])
    if dv != 0.0:
        intruder["pilot"] = {
            "commands": [
                {
                    "when_range": {
                        "aircraft": OWN_ID,
                        "below_m": float(p["intruder.speed_change_range_m"]),
                    },
                    "airspeed_mps": v_i + dv,
                    "accel_mps2": float(p["intruder.speed_change_accel_mps2"]),
                }
            ]
        }
    scenario = {
        "schema_version": 1,
        "name": name,
        "description": "generated encounter: "
        + ", ".join(f"{k}={v}" for k, v in sorted(p.items()) if k != "ownship.pilot"),
        "seed": 1,
        "duration_s": round(t_cpa + float(p["after_cpa_s"]), 6),
        "rates": p.get("rates", {}),
        "origin": ORIGIN,
        "aircraft": [
            {
                "id": OWN_ID,
                "role": "ownship",
                "model": str(p["ownship.model"]),
                "icao": OWN_ICAO,
                "initial": {
                    "position": {"enu_m": [*map(float, g["own_start_m"]), alt]},
                    "heading_deg": round(g["own_heading_deg"], 9),
                    "airspeed_mps": float(p["ownship.speed_mps"]),
                },
                "pilot": pilot,
            },
            intruder,
        ],
        "link": p.get("link", {}),
        "detect": p.get("detect", {}),
    }
    return scenario_text(scenario)
