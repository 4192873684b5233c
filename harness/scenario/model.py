"""The scenario schema (version 1): validated models that reject unknown keys and wrong types.

Angles are given in degrees in files (fields end in ``_deg``) and converted to radians by the
consumers; every other quantity is SI and its field name carries its unit.
"""

from enum import StrEnum
from typing import Annotated, Literal

from pydantic import (
    BaseModel,
    ConfigDict,
    Discriminator,
    Field,
    Tag,
    field_validator,
    model_validator,
)

from harness.scenario.sense import DetectSpec, LinkSpec


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, strict=False)


class Role(StrEnum):
    """What an aircraft is in the encounter."""

    OWNSHIP = "ownship"
    INTRUDER = "intruder"


class TurnDirection(StrEnum):
    """Which way a commanded turn goes."""

    SHORTEST = "shortest"
    LEFT = "left"
    RIGHT = "right"


class Origin(_Strict):
    """Geodetic origin of the scenario's local ENU frame."""

    lat_deg: Annotated[float, Field(ge=-89.0, le=89.0)]
    lon_deg: Annotated[float, Field(ge=-180.0, le=180.0)]
    alt_m: float = 0.0


class Rates(_Strict):
    """Loop rates [Hz]."""

    fdm_hz: Annotated[float, Field(gt=0.0, le=1000.0)] = 120.0
    pilot_hz: Annotated[float, Field(gt=0.0, le=1000.0)] = 20.0
    log_hz: Annotated[float, Field(gt=0.0, le=1000.0)] = 20.0

    @model_validator(mode="after")
    def _divides(self) -> "Rates":
        for name in ("pilot_hz", "log_hz"):
            rate = getattr(self, name)
            if rate > self.fdm_hz:
                raise ValueError(f"{name} = {rate:g} exceeds fdm_hz = {self.fdm_hz:g}")
        return self


class EnuPosition(_Strict):
    """A position in the scenario's ENU frame [m]: east, north, up (height above the origin)."""

    enu_m: tuple[float, float, float]


class GeodeticPosition(_Strict):
    """A geodetic position: latitude, longitude [deg] and altitude above mean sea level [m]."""

    lat_deg: Annotated[float, Field(ge=-89.0, le=89.0)]
    lon_deg: Annotated[float, Field(ge=-180.0, le=180.0)]
    alt_msl_m: float


def _position_kind(value: object) -> str:
    """Pick the position form by its keys: ``enu_m`` means ENU, anything else geodetic."""
    if isinstance(value, dict):
        return "enu" if "enu_m" in value else "geodetic"
    return "enu" if isinstance(value, EnuPosition) else "geodetic"


Position = Annotated[
    Annotated[EnuPosition, Tag("enu")] | Annotated[GeodeticPosition, Tag("geodetic")],
    Discriminator(_position_kind),
]


class InitialState(_Strict):
    """Initial condition: wings-level flight at a position, heading and airspeed, level or on
    a straight climb or descent of ``flight_path_deg`` (−3 for a glide path)."""

    position: Position
    heading_deg: Annotated[float, Field(ge=0.0, lt=360.0)]
    airspeed_mps: Annotated[float, Field(gt=0.0, le=400.0)]
    flight_path_deg: Annotated[float, Field(ge=-15.0, le=15.0)] = 0.0


class RangeTrigger(_Strict):
    """Fires when the 3-D distance to another aircraft falls below a threshold."""

    aircraft: str
    below_m: Annotated[float, Field(gt=0.0)]


class EventTrigger(_Strict):
    """Fires when another aircraft's pilot reports an event, e.g. the start of an avoidance
    (the thesis's chapter 4 intruder "speeds up when UAV-B starts to avoid")."""

    aircraft: str
    kind: Literal["avoid", "return", "resume", "command", "waypoint"]


class Command(_Strict):
    """A change of the pilot's targets, at a time or on an event.

    Exactly one of ``at_s``, ``when_range`` and ``when_event`` is given; any of the targets
    may be.
    """

    at_s: Annotated[float, Field(ge=0.0)] | None = None
    when_range: RangeTrigger | None = None
    when_event: EventTrigger | None = None
    heading_deg: Annotated[float, Field(ge=0.0, lt=360.0)] | None = None
    turn_rate_dps: Annotated[float, Field(gt=0.0, le=10.0)] = 2.0
    turn_direction: TurnDirection = TurnDirection.SHORTEST
    altitude_m: float | None = None
    climb_rate_mps: Annotated[float, Field(gt=0.0, le=50.0)] = 5.0
    airspeed_mps: Annotated[float, Field(gt=0.0, le=400.0)] | None = None
    accel_mps2: Annotated[float, Field(gt=0.0, le=10.0)] = 0.5

    @model_validator(mode="after")
    def _one_trigger(self) -> "Command":
        triggers = [self.at_s, self.when_range, self.when_event]
        if sum(t is not None for t in triggers) != 1:
            raise ValueError("give exactly one trigger: at_s, when_range or when_event")
        if self.heading_deg is None and self.altitude_m is None and self.airspeed_mps is None:
            raise ValueError("give at least one target: heading_deg, altitude_m or airspeed_mps")
        return self


class Waypoint(_Strict):
    """A point to fly over, in ENU [m] (east, north) or geodetic, with optional targets."""

    enu_m: tuple[float, float] | None = None
    lat_deg: Annotated[float, Field(ge=-89.0, le=89.0)] | None = None
    lon_deg: Annotated[float, Field(ge=-180.0, le=180.0)] | None = None
    altitude_m: float | None = None
    climb_rate_mps: Annotated[float, Field(gt=0.0, le=50.0)] = 3.0
    airspeed_mps: Annotated[float, Field(gt=0.0, le=400.0)] | None = None
    accel_mps2: Annotated[float, Field(gt=0.0, le=10.0)] = 0.5
    turn_rate_dps: Annotated[float, Field(gt=0.0, le=10.0)] = 2.0

    @model_validator(mode="after")
    def _one_position(self) -> "Waypoint":
        geodetic = self.lat_deg is not None or self.lon_deg is not None
        if (self.enu_m is None) == (not geodetic):
            raise ValueError("give either enu_m or both lat_deg and lon_deg")
        if geodetic and (self.lat_deg is None or self.lon_deg is None):
            raise ValueError("give both lat_deg and lon_deg")
        return self


class Gains(_Strict):
    """Optional overrides of the autopilot's gains (see ``AutopilotGains``)."""

    heading_rate_gain_ps: float | None = None
    heading_integral_ps2: float | None = None
    bank_max_deg: Annotated[float, Field(gt=0.0, le=60.0)] | None = None
    roll_rate_ref_dps: Annotated[float, Field(gt=0.0, le=30.0)] | None = None
    bank_gain_per_rad: float | None = None
    roll_rate_gain_per_radps: float | None = None
    bank_integral_per_rad_s: float | None = None
    sideslip_gain_per_rad: float | None = None
    yaw_rate_gain_per_radps: float | None = None
    altitude_gain_ps: float | None = None
    altitude_integral_ps2: float | None = None
    vertical_accel_mps2: float | None = None
    gamma_max_deg: Annotated[float, Field(gt=0.0, le=30.0)] | None = None
    pitch_gain_per_rad: float | None = None
    pitch_rate_gain_per_radps: float | None = None
    pitch_integral_per_rad_s: float | None = None
    speed_gain_per_mps: float | None = None
    speed_integral_per_m: float | None = None
    speed_accel_mps2: float | None = None


class AutopilotSpec(_Strict):
    """The scripted pilot: hold the initial state, then commands, then waypoints."""

    type: Literal["autopilot"] = "autopilot"
    commands: list[Command] = []
    waypoints: list[Waypoint] = []
    waypoint_radius_m: Annotated[float, Field(gt=0.0)] = 500.0
    gains: Gains = Gains()


# The energy pilot's section and the control criteria live in their own modules, which
# build on _Strict above.
from harness.scenario.control_expect import ControlExpect  # noqa: E402
from harness.scenario.energy import EnergyPilotSpec  # noqa: E402
from harness.scenario.runway import RunwaySpec, TouchdownExpect, check_runways  # noqa: E402


class DggSpec(_Strict):
    """Differential geometric guidance (thesis chapter 4.1)."""

    detection_range_m: Annotated[float, Field(gt=0.0)] = 10000.0
    rejoin_tolerance_m: Annotated[float, Field(gt=0.0)] = 50.0
    margin: Annotated[float, Field(gt=0.0, le=5.0)] = 1.0
    lag_correction: bool = True


class SenseAvoidSpec(_Strict):
    """The ownship flown by the sense-and-avoid loop: plan → smooth → control."""

    type: Literal["sense_and_avoid"]
    planner: Literal["dgg"] = "dgg"
    dgg: DggSpec = DggSpec()
    max_heading_rate_dps: Annotated[float, Field(gt=0.0, le=20.0)] = 2.0
    avoid: bool = True
    controller: Literal["autopilot", "energy"] = "autopilot"
    gains: Gains = Gains()
    energy: EnergyPilotSpec | None = None

    @model_validator(mode="after")
    def _inner(self) -> "SenseAvoidSpec":
        e = self.energy
        if e is not None:
            if self.controller != "energy":
                raise ValueError("energy: settings need controller: energy")
            if (
                e.pitch_schedule
                or e.altitude_schedule
                or e.heading_changes
                or e.waypoints
                or e.approach is not None
            ):
                raise ValueError(
                    "energy: the planner makes the heading reference; give gains, noise and "
                    "control_hz only, no schedules"
                )
        return self


def _pilot_kind(value: object) -> str:
    """The pilot section's ``type`` (``autopilot`` when absent)."""
    if isinstance(value, dict):
        return str(value.get("type", "autopilot"))
    return str(getattr(value, "type", "autopilot"))


PilotSpec = Annotated[
    Annotated[AutopilotSpec, Tag("autopilot")]
    | Annotated[SenseAvoidSpec, Tag("sense_and_avoid")]
    | Annotated[EnergyPilotSpec, Tag("energy")],
    Discriminator(_pilot_kind),
]
"""Every pilot type's section; ``type`` picks one (see ``harness/pilots/registry.py``)."""


class AircraftSpec(_Strict):
    """One aircraft of the scenario."""

    id: Annotated[str, Field(pattern=r"^[A-Za-z][A-Za-z0-9_-]{0,31}$")]
    role: Role
    model: Annotated[str, Field(min_length=1)]
    initial: InitialState
    pilot: PilotSpec = AutopilotSpec()
    icao: Annotated[int, Field(ge=0, le=0xFFFFFF)] | None = None

    @field_validator("model", mode="before")
    @classmethod
    def _model_name(cls, value: object) -> object:
        # Unquoted names such as 737 arrive from YAML as integers.
        return str(value) if isinstance(value, int) and not isinstance(value, bool) else value


class Tracking(_Strict):
    """Pass criteria on how well a pilot holds its targets.

    Errors are measured against the pilot's target whenever that target is steady (the
    commanded change is complete), starting ``settle_s`` after the run starts.
    """

    max_heading_error_deg: Annotated[float, Field(gt=0.0)] | None = None
    max_altitude_error_m: Annotated[float, Field(gt=0.0)] | None = None
    max_airspeed_error_mps: Annotated[float, Field(gt=0.0)] | None = None
    settle_s: Annotated[float, Field(ge=0.0)] = 5.0


class DetectionExpect(_Strict):
    """Pass criteria on the sensing side (scenarios with a ``link:`` section)."""

    all_conflicts_alerted: bool | None = None
    min_warning_time_s: Annotated[float, Field(ge=0.0)] | None = None
    no_false_alerts: bool | None = None
    no_link_loss: bool | None = None


class RouteExpect(_Strict):
    """Pass criteria on the ownship's return to the line it started on (chapter 4)."""

    max_final_cross_track_m: Annotated[float, Field(gt=0.0)] | None = None
    max_final_heading_error_deg: Annotated[float, Field(gt=0.0)] | None = None


class Expect(_Strict):
    """Pass criteria checked by ``harness run --check`` and ``harness regress``."""

    min_separation_3d_m: Annotated[float, Field(ge=0.0)] | None = None
    min_horizontal_separation_m: Annotated[float, Field(ge=0.0)] | None = None
    max_min_separation_3d_m: Annotated[float, Field(ge=0.0)] | None = None
    no_nmac: bool | None = None
    max_loss_of_separation_s: Annotated[float, Field(ge=0.0)] | None = None
    completes: bool = True
    tracking: dict[str, Tracking] = {}
    control: dict[str, ControlExpect] = {}
    detection: DetectionExpect | None = None
    route: RouteExpect | None = None
    landed: bool | None = None
    touchdown: TouchdownExpect | None = None


class Scenario(_Strict):
    """A complete scenario (schema version 1)."""

    schema_version: Literal[1]
    name: Annotated[str, Field(pattern=r"^[A-Za-z0-9][A-Za-z0-9_.-]{0,63}$")]
    description: str = ""
    seed: Annotated[int, Field(ge=0, lt=2**63)] = 0
    duration_s: Annotated[float, Field(gt=0.0, le=36000.0)]
    rates: Rates = Rates()
    origin: Origin
    aircraft: Annotated[list[AircraftSpec], Field(min_length=1)]
    link: LinkSpec | None = None
    detect: DetectSpec = DetectSpec()
    runways: list[RunwaySpec] = []
    expect: Expect | None = None

    @model_validator(mode="after")
    def _references(self) -> "Scenario":
        ids = [a.id for a in self.aircraft]
        dupes = sorted({i for i in ids if ids.count(i) > 1})
        if dupes:
            raise ValueError(f"aircraft ids must be unique, repeated: {', '.join(dupes)}")
        if sum(a.role == Role.OWNSHIP for a in self.aircraft) > 1:
            raise ValueError("at most one aircraft may have role ownship")
        icaos = [a.icao for a in self.aircraft if a.icao is not None]
        if len(icaos) != len(set(icaos)):
            raise ValueError("icao addresses must be unique")
        if self.link is not None and not any(a.role == Role.OWNSHIP for a in self.aircraft):
            raise ValueError("a link: section needs an aircraft with role ownship")
        for a in self.aircraft:
            if isinstance(a.pilot, SenseAvoidSpec):
                if a.role != Role.OWNSHIP:
                    raise ValueError(f"aircraft {a.id!r}: only the ownship flies sense_and_avoid")
                if self.link is None:
                    raise ValueError(
                        f"aircraft {a.id!r}: a sense_and_avoid pilot needs a link: section "
                        "(it sees the traffic only through it)"
                    )
        for a in self.aircraft:
            commands = a.pilot.commands if isinstance(a.pilot, AutopilotSpec) else []
            for c in commands:
                for trig, name in ((c.when_range, "when_range"), (c.when_event, "when_event")):
                    if trig is not None and trig.aircraft not in ids:
                        raise ValueError(
                            f"aircraft {a.id!r}: {name} names unknown aircraft "
                            f"{trig.aircraft!r}, expected one of {', '.join(ids)}"
                        )
        if self.expect is not None and self.expect.detection is not None and self.link is None:
            raise ValueError("expect.detection needs a link: section")
        approaches = {
            a.id: a.pilot.approach.runway
            for a in self.aircraft
            if isinstance(a.pilot, EnergyPilotSpec) and a.pilot.approach is not None
        }
        check_runways(self.runways, self.origin.alt_m, approaches)
        if self.expect is not None and (self.expect.landed or self.expect.touchdown):
            if not self.runways:
                raise ValueError("expect.landed and expect.touchdown need a runways: section")
            if not any(a.role == Role.OWNSHIP for a in self.aircraft):
                raise ValueError("expect.landed and expect.touchdown judge the ownship: add one")
            rwy = self.expect.touchdown.runway if self.expect.touchdown else None
            if rwy is not None and rwy not in [r.id for r in self.runways]:
                raise ValueError(
                    f"expect.touchdown.runway {rwy!r} is not in runways: (expected one of "
                    f"{', '.join(r.id for r in self.runways)})"
                )
        if self.expect is not None:
            for key in self.expect.tracking:
                if key not in ids:
                    raise ValueError(
                        f"expect.tracking names unknown aircraft {key!r}, "
                        f"expected one of {', '.join(ids)}"
                    )
        return self


def without_avoidance(scenario: Scenario) -> Scenario:
    """The same scenario with every sense-and-avoid pilot flying its original plan (the
    baseline of ``harness run --no-avoid``); it still senses, tracks and detects."""
    aircraft = [
        a.model_copy(update={"pilot": a.pilot.model_copy(update={"avoid": False})})
        if isinstance(a.pilot, SenseAvoidSpec)
        else a
        for a in scenario.aircraft
    ]
    return scenario.model_copy(update={"aircraft": aircraft})
