"""What a planner is given and what it returns; planners plug in by name."""

from dataclasses import dataclass
from enum import StrEnum
from typing import Protocol

import numpy as np

from harness.detect.conflicts import ConflictSet
from harness.tracks.track import Track
from harness.world.state import AircraftState


class Phase(StrEnum):
    """Where an avoidance manoeuvre stands."""

    CRUISE = "cruise"  # on the original plan, no conflict acted on
    AVOID = "avoid"  # first turn away from the intruder
    RETURN = "return"  # heading back towards the original track
    RESUME = "resume"  # back on the original track and heading


@dataclass(frozen=True)
class Perception:
    """What the sense-and-avoid side knows of the traffic at one instant.

    Attributes
    ----------
    t_s : float
        Time [s].
    tracks : tuple[Track, ...]
        Perceived intruders.
    conflicts : ConflictSet
        Predicted conflicts among them (the thesis's Col set).
    d_safe_m : float
        The separation the conflicts are judged against [m].
    """

    t_s: float
    tracks: tuple[Track, ...]
    conflicts: ConflictSet
    d_safe_m: float


@dataclass(frozen=True)
class Plan:
    """A planner's output: the reference the ownship should now fly.

    Attributes
    ----------
    t_s : float
        When it was made [s].
    phase : Phase
        The manoeuvre's phase.
    heading_rad : float
        Commanded heading [rad].
    heading_rate_radps : float
        Largest heading rate to reach it with [rad/s] (the smoother's bound, eq. 37).
    altitude_m : float | None
        Commanded altitude MSL [m], None to keep the present one.
    airspeed_mps : float | None
        Commanded airspeed [m/s], None to keep the present one.
    waypoints_enu_m : numpy.ndarray | None
        A path to follow instead of a heading, shape (K, 3) [m] (for path planners).
    note : str
        Why, for the log.
    """

    t_s: float
    phase: Phase
    heading_rad: float
    heading_rate_radps: float
    altitude_m: float | None = None
    airspeed_mps: float | None = None
    waypoints_enu_m: np.ndarray | None = None
    note: str = ""


class Planner(Protocol):
    """A collision-avoidance planner.

    ``update`` is called at every sense-and-avoid tick with the ownship's own navigation
    state and the perception (never intruder truth); it returns a new plan when the plan
    changes and None otherwise.
    """

    phase: Phase

    def update(self, own: AircraftState, perception: Perception) -> Plan | None:
        """A new plan, or None to keep the current one."""
        ...
