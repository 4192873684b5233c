"""Encounters built backward from their closest approach.

Given the ownship (model, speed V_o, heading ψ_o, altitude h) and the intruder (model,
speed V_i, heading ψ_o + Δψ), the horizontal miss m (signed: positive when the intruder
passes on the ownship's right), the vertical miss Δh and the time T to the closest approach:
the ownship is at the CPA at the origin at T, the intruder at m·n, where n is the horizontal
unit vector normal to the relative velocity v_r = v_i − v_o on the ownship's right
(n·right ≥ 0; ahead when v_r is along the ownship's lateral axis). Since m·n ⊥ v_r, that
is the closest approach of the straight-line encounter, and the start is each position
less its velocity times T. Both fly straight and level at constant speed, so the geometry
holds until the ownship avoids or the intruder changes its speed.

The speeds and headings are over ground (ground speed and course). In a steady wind w (the
``atmosphere`` part, blowing from ``wind_from_deg``), a heading-holding aircraft's ground
velocity is its velocity through the air plus w, so each starts with the heading and true
airspeed of its ground velocity less w — as ``harness import daa`` does — and the ground
tracks are the designed ones: the ownship at the origin at T, the intruder at m·n. With
``atmosphere.velocities: air`` the speeds and headings are through the air instead (the
flight condition stays the one asked for, whatever the wind); the wind cancels in the
relative velocity, so n and the miss are the same, and each start is its CPA position less
its ground velocity (air + w) times T: the closest approach is again at the origin at T.
"""

import math
from typing import Any

import numpy as np

from harness.campaign.text import scenario_text
from harness.campaign.values import Params
from harness.geometry import wrap_pi
from harness.plan.dgg import DggSpec

OWN_ID, INTRUDER_ID = "ownship", "intruder"
OWN_ICAO, INTRUDER_ICAO = 0xC0FFEE, 0xA0000A
ORIGIN = {"lat_deg": 45.5, "lon_deg": -73.6, "alt_m": 0.0}


def _unit(heading_deg: float) -> np.ndarray:
    h = math.radians(heading_deg)
    return np.array([math.sin(h), math.cos(h)])


def wind_en_mps(p: Params) -> np.ndarray:
    """The steady wind of ``p`` (``atmosphere.wind_from_deg``, ``atmosphere.wind_speed_mps``)
    as a velocity, the direction the air moves to, (east, north) [m/s], shape (2,); zero
    without one.

    Raises
    ------
    ValueError
        A negative speed (a draw of a distribution below zero).
    """
    speed = p.get("atmosphere.wind_speed_mps")
    if speed is None:
        return np.zeros(2)
    if float(speed) < 0.0:
        raise ValueError(f"a wind speed below zero: {float(speed):g} m/s")
    return -float(speed) * _unit(float(p["atmosphere.wind_from_deg"]))


def _air_data(ground_en_mps: np.ndarray, wind: np.ndarray) -> tuple[float, float]:
    """Heading [deg, 0…360) and true airspeed [m/s] of a ground velocity in a wind."""
    air = ground_en_mps - wind
    speed = float(np.hypot(air[0], air[1]))
    if speed < 1.0:
        raise ValueError(f"a ground velocity within 1 m/s of the wind ({speed:.3g} m/s of air)")
    return math.degrees(math.atan2(air[0], air[1])) % 360.0, speed


def _course_deg(v_en: np.ndarray) -> float:
    return math.degrees(math.atan2(v_en[0], v_en[1])) % 360.0


def encounter_geometry(p: Params) -> dict[str, Any]:
    """Start positions [m] (ENU), courses and headings [deg], ground and air speeds [m/s] and
    the derived geometry of ``p``. In ``p``'s steady wind the speeds and headings of ``p`` are
    over ground (the default: the headings and airspeeds written are the air data that fly
    those ground tracks) or, with ``atmosphere.velocities: air``, through the air (the starts
    move upwind by w·T so that the closest approach stays at the origin at T).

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
    wind = wind_en_mps(p)
    over_air = p.get("atmosphere.velocities") == "air" and bool(wind.any())
    # Ground velocities: the parameters' (over ground), or the parameters' through the air
    # plus the wind; the wind cancels in v_r, so n and the miss are the same either way.
    go, gi = (vo + wind, vi + wind) if over_air else (vo, vi)
    own0 = -go * t_cpa
    intr0 = miss * n - gi * t_cpa
    rel0 = intr0 - own0
    bearing = math.degrees(wrap_pi(math.atan2(rel0[0], rel0[1]) - math.radians(psi_o)))
    if wind.any() and not over_air:
        (own_heading, own_air), (intr_heading, intr_air) = _air_data(vo, wind), _air_data(vi, wind)
    else:  # calm or over the air: exactly the parameters (calm: the scenarios of before)
        (own_heading, own_air), (intr_heading, intr_air) = (psi_o, v_o), (psi_i, v_i)
    return {
        "own_start_m": own0,
        "intruder_start_m": intr0,
        "own_course_deg": _course_deg(go) if over_air else psi_o,
        "intruder_course_deg": _course_deg(gi) if over_air else psi_i,
        "own_ground_speed_mps": float(np.hypot(*go)),
        "intruder_ground_speed_mps": float(np.hypot(*gi)),
        "own_heading_deg": own_heading,
        "intruder_heading_deg": intr_heading,
        "own_airspeed_mps": own_air,
        "intruder_airspeed_mps": intr_air,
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
    v_i = float(g["intruder_airspeed_mps"])  # through the air, horizontally
    vs = float(p.get("intruder.vertical_speed_mps", 0.0))
    # A climbing or descending intruder: the flight path γ whose vertical speed is vs at
    # this horizontal speed, its airspeed along that path, started vs·T below (above) the
    # closest approach's altitude so that it passes it at T.
    gamma = math.atan2(vs, v_i)
    v_path = math.hypot(v_i, vs)
    intruder_alt = alt + float(p["vertical_miss_m"]) - vs * t_cpa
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
            "position": {"enu_m": [*map(float, g["intruder_start_m"]), intruder_alt]},
            "heading_deg": round(g["intruder_heading_deg"], 9) % 360.0,
            "airspeed_mps": v_path if vs != 0.0 else v_i,
        },
    }
    commands: list[dict[str, Any]] = []
    if vs != 0.0:
        intruder["initial"]["flight_path_deg"] = round(math.degrees(gamma), 9)
        end_alt = alt + float(p["vertical_miss_m"]) + vs * float(p["after_cpa_s"])
        commands.append({"at_s": 0.0, "altitude_m": end_alt, "climb_rate_mps": abs(vs)})
    dv = float(p["intruder.speed_change_mps"])
    if dv != 0.0:
        commands.append(
            {
                "when_range": {
                    "aircraft": OWN_ID,
                    "below_m": float(p["intruder.speed_change_range_m"]),
                },
                "airspeed_mps": (v_path if vs != 0.0 else v_i) + dv,
                "accel_mps2": float(p["intruder.speed_change_accel_mps2"]),
            }
        )
    if commands:
        intruder["pilot"] = {"commands": commands}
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
                    "heading_deg": round(g["own_heading_deg"], 9) % 360.0,
                    "airspeed_mps": float(g["own_airspeed_mps"]),
                },
                "pilot": pilot,
            },
            intruder,
        ],
        "link": p.get("link", {}),
        "detect": p.get("detect", {}),
    }
    atmosphere = _atmosphere(p)
    if atmosphere:
        scenario["atmosphere"] = atmosphere
    return scenario_text(scenario)


def _atmosphere(p: Params) -> dict[str, Any]:
    """The scenario's ``atmosphere:`` section from ``p``'s ``atmosphere.*`` (empty: calm)."""
    out: dict[str, Any] = {}
    if "atmosphere.wind_speed_mps" in p:
        out["wind"] = {
            "from_deg": round(float(p["atmosphere.wind_from_deg"]) % 360.0, 9) % 360.0,
            "speed_mps": float(p["atmosphere.wind_speed_mps"]),
        }
    severity = p.get("atmosphere.turbulence")
    if severity is not None and severity != "none":
        out["turbulence"] = {"model": "milspec", "severity": str(severity)}
    return out
