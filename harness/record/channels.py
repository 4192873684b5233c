"""The log's JSON channels: topic names and JSON Schemas (a public contract, docs/log-format.md)."""

from typing import Any

_NUM = {"type": "number"}
_VEC3 = {"type": "array", "items": _NUM, "minItems": 3, "maxItems": 3}


def _described(schema: dict[str, Any], description: str) -> dict[str, Any]:
    return {**schema, "description": description}


STATE_SCHEMA: dict[str, Any] = {
    "title": "harness.AircraftState",
    "type": "object",
    "properties": {
        "t_s": _described(_NUM, "simulation time [s]"),
        "pos_enu_m": _described(_VEC3, "position [east, north, up], the scenario's ENU frame [m]"),
        "vel_enu_mps": _described(_VEC3, "inertial velocity [east, north, up], ENU [m/s]"),
        "lat_deg": _described(_NUM, "geodetic latitude, WGS-84 [deg]"),
        "lon_deg": _described(_NUM, "geodetic longitude, WGS-84 [deg]"),
        "alt_msl_m": _described(_NUM, "altitude above mean sea level [m]"),
        "roll_rad": _described(_NUM, "Euler roll angle [rad]"),
        "pitch_rad": _described(_NUM, "Euler pitch angle [rad]"),
        "heading_rad": _described(_NUM, "true heading, clockwise from north, in [0, 2pi) [rad]"),
        "rates_radps": _described(_VEC3, "body rates [p, q, r] [rad/s]"),
        "airspeed_mps": _described(_NUM, "true airspeed [m/s]"),
        "alpha_rad": _described(_NUM, "angle of attack [rad]"),
        "beta_rad": _described(_NUM, "sideslip angle [rad]"),
        "wind_enu_mps": _described(
            _VEC3,
            "velocity of the air mass at the aircraft (steady wind, gusts and turbulence, the"
            " direction it blows to) [east, north, up] in the scenario's ENU frame [m/s];"
            " absent when the state had no air data",
        ),
        "density_kgm3": _described(
            _NUM, "air density at the aircraft [kg/m^3]; absent when the state had no air data"
        ),
    },
    "required": [
        "t_s",
        "pos_enu_m",
        "vel_enu_mps",
        "lat_deg",
        "lon_deg",
        "alt_msl_m",
        "roll_rad",
        "pitch_rad",
        "heading_rad",
        "rates_radps",
        "airspeed_mps",
        "alpha_rad",
        "beta_rad",
    ],
}

PILOT_SCHEMA: dict[str, Any] = {
    "title": "harness.PilotTargets",
    "type": "object",
    "properties": {
        "t_s": _NUM,
        "heading_target_rad": _NUM,
        "heading_ref_rad": _NUM,
        "altitude_target_m": _NUM,
        "altitude_ref_m": _NUM,
        "airspeed_target_mps": _NUM,
        "airspeed_ref_mps": _NUM,
        "heading_steady": {"type": "boolean"},
        "altitude_steady": {"type": "boolean"},
        "airspeed_steady": {"type": "boolean"},
    },
}

CONTROLS_SCHEMA: dict[str, Any] = {
    "title": "harness.Controls",
    "type": "object",
    "properties": {
        "t_s": _NUM,
        "aileron_rad": _NUM,
        "elevator_rad": _NUM,
        "rudder_rad": _NUM,
        "throttle_norm": {"type": "array", "items": _NUM},
        "cmd_aileron_norm": _NUM,
        "cmd_elevator_norm": _NUM,
        "cmd_rudder_norm": _NUM,
        "cmd_throttle_norm": _NUM,
        "pilot": {"$ref": "#/$defs/pilot"},
    },
    "$defs": {"pilot": PILOT_SCHEMA},
    "required": ["t_s", "aileron_rad", "elevator_rad", "rudder_rad", "throttle_norm"],
}

EVENT_SCHEMA: dict[str, Any] = {
    "title": "harness.Event",
    "type": "object",
    "properties": {
        "t_s": _NUM,
        "aircraft": {"type": "string"},
        "kind": {"type": "string"},
        "index": {"type": "integer"},
        "detail": {"type": "string"},
    },
}

REFERENCE_SCHEMA: dict[str, Any] = {
    "title": "harness.Reference",
    "type": "object",
    "properties": {"t_s": _NUM},
    "additionalProperties": _NUM,
}

PLANNER_SCHEMA: dict[str, Any] = {
    "title": "harness.PlanRecord",
    "type": "object",
    "properties": {
        "t_s": _NUM,
        "aircraft": {"type": "string"},
        "planner": {"type": "string"},
        "index": {"type": "integer"},
        "kind": {"type": "string"},
    },
    "required": ["t_s", "aircraft", "planner"],
    "additionalProperties": True,
}
"""One plan's record; beside the required fields, the planner's own (docs/log-format.md)."""

SUMMARY_SCHEMA: dict[str, Any] = {
    "title": "harness.RunSummary",
    "type": "object",
    "properties": {
        "scenario": {"type": "string"},
        "seed": {"type": "integer"},
        "duration_s": _NUM,
        "t_end_s": _NUM,
        "stop_reason": {"type": "string"},
        "stop_detail": {"type": "string"},
        "pairs": {"type": "array"},
        "tracking": {"type": "array"},
    },
}


def state_topic(aircraft_id: str) -> str:
    """Topic of an aircraft's state."""
    return f"/aircraft/{aircraft_id}/state"


def controls_topic(aircraft_id: str) -> str:
    """Topic of an aircraft's control positions and commands."""
    return f"/aircraft/{aircraft_id}/controls"


def reference_topic(aircraft_id: str) -> str:
    """Topic of a flight controller's reference (only for pilots that have one)."""
    return f"/aircraft/{aircraft_id}/reference"


def location_topic(aircraft_id: str) -> str:
    """Topic of an aircraft's Foxglove LocationFix (map panel)."""
    return f"/aircraft/{aircraft_id}/location"


TF_TOPIC = "/tf"
SCENE_TOPIC = "/scene"
EVENTS_TOPIC = "/events"
SUMMARY_TOPIC = "/summary"
PLANNER_TOPIC = "/planner"
ENU_FRAME_ID = "enu"
LOG_EPOCH_NS = 1_577_836_800 * 1_000_000_000  # 2020-01-01T00:00:00Z: log time = epoch + sim time
