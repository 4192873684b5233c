"""The scenario schema (version 1): validated models that reject unknown keys and wrong types.

Angles are given in degrees in files (fields end in ``_deg``) and converted to radians by the
consumers; every other quantity is SI and its field name carries its unit.
"""

from enum import StrEnum
from typing import Annotated, Literal

from pydantic import (
    Discriminator,
    Field,
    Tag,
    field_validator,
    model_validator,
)

from harness.catalog import resolve_model
from harness.errors import ModelError
from harness.scenario.atmosphere import AtmosphereSpec
from harness.scenario.base import StrictModel as _Strict
from harness.scenario.base import TurnDirection
from harness.scenario.energy import EnergyPilotSpec
from harness.scenario.judging import (
    Expect,
    MetricsSpec,
)
from harness.scenario.mismatch import MismatchSpec
from harness.scenario.planners import PlannerSpec, validate_planner
from harness.scenario.position import Position
from harness.scenario.rules import (
    FieldError,
    assign_icaos,
    check_divides,
    check_expect_ids,
    check_rates,
)
from harness.scenario.runway import RunwaySpec, check_runways
from harness.scenario.sense import DetectSpec, LinkSpec


class Role(StrEnum):
    """What an aircraft is in the encounter."""

    OWNSHIP = "ownship"
    INTRUDER = "intruder"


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
        for name, what in (("pilot_hz", "pilots tick"), ("log_hz", "the log records")):
            rate = getattr(self, name)
            check_divides(
                (name,), f"rates.{name}", rate, "rates.fdm_hz", self.fdm_hz, f"{what} on FDM steps"
            )
        return self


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
    kind: Annotated[str, Field(pattern=r"^[a-z][a-z0-9_]{0,31}$")]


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


class _Point(_Strict):
    """A horizontal position, in ENU [m] (east, north) or geodetic: exactly one of the two."""

    enu_m: tuple[float, float] | None = None
    lat_deg: Annotated[float, Field(ge=-89.0, le=89.0)] | None = None
    lon_deg: Annotated[float, Field(ge=-180.0, le=180.0)] | None = None

    @model_validator(mode="after")
    def _one_position(self) -> "_Point":
        geodetic = self.lat_deg is not None or self.lon_deg is not None
        if (self.enu_m is None) == (not geodetic):
            raise ValueError("give either enu_m or both lat_deg and lon_deg")
        if geodetic and (self.lat_deg is None or self.lon_deg is None):
            raise ValueError("give both lat_deg and lon_deg")
        return self


class Waypoint(_Point):
    """A point to fly over, in ENU [m] (east, north) or geodetic, with optional targets."""

    altitude_m: float | None = None
    climb_rate_mps: Annotated[float, Field(gt=0.0, le=50.0)] = 3.0
    airspeed_mps: Annotated[float, Field(gt=0.0, le=400.0)] | None = None
    accel_mps2: Annotated[float, Field(gt=0.0, le=10.0)] = 0.5
    turn_rate_dps: Annotated[float, Field(gt=0.0, le=10.0)] = 2.0


class RouteWaypoint(_Point):
    """A waypoint of a sense-and-avoid pilot's route, in ENU [m] (east, north) or geodetic,
    with an optional altitude MSL [m] (None: the previous waypoint's, or the start's)."""

    altitude_m: Annotated[float, Field(ge=-500.0, le=20000.0)] | None = None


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
    commands: list[Command] = Field(default=[])
    waypoints: list[Waypoint] = Field(default=[])
    waypoint_radius_m: Annotated[float, Field(gt=0.0)] = 500.0
    gains: Gains = Gains()


class PathTrackSpec(_Strict):
    """The path tracker's gains and limits (``path_following: track``;
    harness.pilots.path_tracker): the cross- and along-track errors decay at these rates."""

    cross_track_per_s: Annotated[float, Field(gt=0.0, le=10.0)] = 2.0
    cross_track_integral_per_s2: Annotated[float, Field(ge=0.0, le=1.0)] = 0.02
    along_track_per_s: Annotated[float, Field(ge=0.0, le=10.0)] = 1.0
    along_track_integral_per_s2: Annotated[float, Field(ge=0.0, le=1.0)] = 0.0
    max_correction_deg: Annotated[float, Field(gt=0.0, le=60.0)] = 20.0
    max_speed_change_mps: Annotated[float, Field(ge=0.0, le=20.0)] = 3.0
    filter_rad_per_s: Annotated[float, Field(gt=0.0, le=20.0)] = 4.0


class SenseAvoidSpec(_Strict):
    """The ownship flown by the sense-and-avoid loop: plan → smooth → control."""

    type: Literal["sense_and_avoid"]
    planner: PlannerSpec = Field(default_factory=lambda: validate_planner("dgg"))
    max_heading_rate_dps: Annotated[float, Field(gt=0.0, le=20.0)] = 2.0
    avoid: bool = True
    controller: Literal["autopilot", "energy"] = "autopilot"
    gains: Gains = Gains()
    energy: EnergyPilotSpec | None = None
    # The plan follower's path keeping (harness.pilots.follower): a carrot this far ahead on
    # the leg, in time of flight [s], steered to when the heading target is this far off its
    # bearing [deg] ...
    path_lookahead_s: Annotated[float, Field(gt=0.0, le=600.0)] = 20.0
    path_aim_tolerance_deg: Annotated[float, Field(gt=0.0, le=30.0)] = 1.0
    # ... once the heading reference is this close to its target [deg] (None: the same) ...
    path_settle_tolerance_deg: Annotated[float, Field(gt=0.0, le=90.0)] | None = None
    # ... and a path's last waypoint counts as reached this close [m]. Its heading steps are
    # smoothed within this fraction of the roll and roll-rate limits (eqs. 75-78), leaving
    # the rest for the controller's tracking error and the measurement noise.
    path_reach_m: Annotated[float, Field(gt=0.0, le=10000.0)] = 50.0
    path_limit_fraction: Annotated[float, Field(gt=0.0, le=1.0)] = 1.0
    # How a path is flown: ``fly_by``, heading steps at the sense-and-avoid ticks (the
    # carrot above); ``track``, its course as one timed reference, corrected across and
    # along track at every control tick (controller: energy; harness.pilots.path_tracker).
    path_following: Literal["fly_by", "track"] = "fly_by"
    path_track: PathTrackSpec = PathTrackSpec()
    # The ownship's own route as timed commands (``at_s`` triggers, the scripted pilot's
    # format; controller autopilot), flown until its planner's first plan: from then on
    # the planner flies it, and hands back to the track it had then.
    commands: list[Command] = Field(default=[])
    # ... or as waypoints, flown as a path from the start: an avoidance leaves and returns
    # to the leg it began on, and after each hand-back the pilot flies on from the leg
    # reached (harness.pilots.sense_avoid).
    waypoints: list[RouteWaypoint] = Field(default=[])

    @field_validator("energy", mode="before")
    @classmethod
    def _energy_type(cls, value: object) -> object:
        # The inner controller's section: its type is implied.
        if isinstance(value, dict) and "type" not in value:
            return {"type": "energy", **value}
        return value

    @model_validator(mode="after")
    def _inner(self) -> "SenseAvoidSpec":
        if self.commands and self.waypoints:
            raise ValueError("waypoints: give the route as commands or as waypoints, not both")
        if self.commands:
            if self.controller != "autopilot":
                raise ValueError("commands: the route's commands need controller: autopilot")
            if any(c.at_s is None for c in self.commands):
                raise ValueError("commands: a sense_and_avoid route's commands are timed (at_s)")
        if self.path_following == "track" and self.controller != "energy":
            raise ValueError("path_following: track needs controller: energy")
        e = self.energy
        if e is not None:
            if self.controller != "energy":
                raise ValueError("energy: settings need controller: energy")
            # Schedules are the landing references: a plan takes over from them and a
            # planner's rejoin (harness.plan.base.Rejoin) returns to them.
            if e.altitude_schedule or e.waypoints:
                raise ValueError(
                    "energy: a planner flies from a pitch_schedule and heading_changes only; "
                    "give no altitude_schedule or waypoints"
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
    mismatch: MismatchSpec | None = None

    @field_validator("model", mode="before")
    @classmethod
    def _model_name(cls, value: object) -> object:
        # Unquoted names such as 737 arrive from YAML as integers.
        return str(value) if isinstance(value, int) and not isinstance(value, bool) else value

    @field_validator("model")
    @classmethod
    def _model_exists(cls, value: str) -> str:
        try:
            resolve_model(value)
        except ModelError as exc:
            raise ValueError(str(exc)) from None
        return value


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
    runways: list[RunwaySpec] = Field(default=[])
    atmosphere: AtmosphereSpec = AtmosphereSpec()
    metrics: MetricsSpec = MetricsSpec()
    expect: Expect | None = None

    @model_validator(mode="after")
    def _references(self) -> "Scenario":
        ids = [a.id for a in self.aircraft]
        for j, aid in enumerate(ids):
            if aid in ids[:j]:
                raise FieldError(
                    ("aircraft", j, "id"),
                    f"aircraft id {aid!r} is repeated; expected unique aircraft ids",
                )
        owners = [j for j, a in enumerate(self.aircraft) if a.role == Role.OWNSHIP]
        if len(owners) > 1:
            raise FieldError(
                ("aircraft", owners[1], "role"),
                f"a second aircraft with role ownship ({ids[owners[1]]!r}, after "
                f"{ids[owners[0]]!r}); expected at most one",
            )
        if self.link is not None and not owners:
            raise FieldError(("link",), "a link: section needs an aircraft with role ownship")
        for j, a in enumerate(self.aircraft):
            if isinstance(a.pilot, SenseAvoidSpec):
                if a.role != Role.OWNSHIP:
                    raise FieldError(
                        ("aircraft", j, "pilot", "type"),
                        f"aircraft {a.id!r} is an {a.role}: only the ownship flies sense_and_avoid",
                    )
                if self.link is None:
                    raise FieldError(
                        ("aircraft", j, "pilot", "type"),
                        f"aircraft {a.id!r}: a sense_and_avoid pilot needs a link: section "
                        "(it sees the traffic only through it)",
                    )
        goal = self.expect.goal if self.expect is not None else None
        if goal is not None and goal.aircraft not in ids:
            raise FieldError(
                ("expect", "goal", "aircraft"),
                f"expect.goal names unknown aircraft {goal.aircraft!r}, expected one of "
                f"{', '.join(ids)}",
            )
        for j, a in enumerate(self.aircraft):
            commands = a.pilot.commands if isinstance(a.pilot, AutopilotSpec) else []
            for n, c in enumerate(commands):
                for trig, name in ((c.when_range, "when_range"), (c.when_event, "when_event")):
                    if trig is not None and trig.aircraft not in ids:
                        raise FieldError(
                            ("aircraft", j, "pilot", "commands", n, name, "aircraft"),
                            f"aircraft {a.id!r}: {name} names unknown aircraft "
                            f"{trig.aircraft!r}, expected one of {', '.join(ids)}",
                        )
        if self.expect is not None and self.expect.detection is not None and self.link is None:
            raise FieldError(("expect", "detection"), "expect.detection needs a link: section")
        approaches = {
            a.id: energy.approach.runway
            for a in self.aircraft
            if (energy := _energy_section(a.pilot)) is not None and energy.approach is not None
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
        check_expect_ids(self)
        check_rates(self)
        # Every intruder's address is fixed here, so the validated scenario carries the
        # addresses the link will use and no two aircraft share one.
        object.__setattr__(self, "aircraft", assign_icaos(self.aircraft))
        return self


def _energy_section(pilot: object) -> EnergyPilotSpec | None:
    """The energy controller's section of a pilot: its own, or a sense-and-avoid pilot's."""
    if isinstance(pilot, EnergyPilotSpec):
        return pilot
    if isinstance(pilot, SenseAvoidSpec):
        return pilot.energy
    return None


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
