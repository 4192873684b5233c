"""Typed records a pilot reports: its events and its current targets."""

from dataclasses import dataclass
from enum import StrEnum

from harness.values import fast_init


class EventKind(StrEnum):
    """What happened."""

    COMMAND = "command"  # a scripted command fired
    WAYPOINT = "waypoint"  # a waypoint was reached
    ROUTE = "route"  # a sense-and-avoid pilot flies its waypoints (from the start, a hand-back)
    APPROACH = "approach"  # an approach started: glide path captured
    FLARE = "flare"  # the flare started
    GO_AROUND = "go_around"  # the approach was abandoned: climb and fly a circuit
    CIRCUIT = "circuit"  # a leg of the circuit after a go-around started
    TOUCHDOWN = "touchdown"  # the first ground contact (logged by the run loop)


@dataclass(frozen=True)
class PilotEvent:
    """Something the pilot did that a log reader wants to see.

    Attributes
    ----------
    t_s : float
        Simulation time [s].
    aircraft : str
        Aircraft id.
    kind : str
        What happened: an :class:`EventKind` of a scripted pilot, or the name of the
        planner phase a sense-and-avoid pilot's plan begins (e.g. DGG's ``avoid``,
        ``return``, ``resume``).
    index : int
        Index of the command or waypoint in the scenario.
    detail : str
        Human-readable description.
    """

    t_s: float
    aircraft: str
    kind: str
    index: int
    detail: str


@fast_init
@dataclass(frozen=True)
class PilotTargets:
    """The pilot's targets and smoothed references now (SI).

    Attributes
    ----------
    heading_target_rad, heading_ref_rad : float
        Target heading and the reference the autopilot tracks [rad].
    altitude_target_m, altitude_ref_m : float
        Target and reference altitude MSL [m].
    airspeed_target_mps, airspeed_ref_mps : float
        Target and reference true airspeed [m/s].
    heading_steady, altitude_steady, airspeed_steady : bool
        True when the reference sits on its target.
    """

    heading_target_rad: float
    heading_ref_rad: float
    altitude_target_m: float
    altitude_ref_m: float
    airspeed_target_mps: float
    airspeed_ref_mps: float
    heading_steady: bool
    altitude_steady: bool
    airspeed_steady: bool
