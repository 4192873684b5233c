"""What every pilot offers the loop: controls for this tick, its targets, its events."""

from collections.abc import Mapping
from typing import Protocol

from harness.pilots.events import PilotEvent, PilotTargets
from harness.plan.base import Perception
from harness.world.aircraft import ControlCommand
from harness.world.state import AircraftState


class Pilot(Protocol):
    """A pilot flies one aircraft.

    Attributes
    ----------
    id : str
        The aircraft it flies.
    events : list[PilotEvent]
        What it did so far (appended to; the loop logs new ones).
    """

    id: str
    events: list[PilotEvent]

    def update(self, own: AircraftState, traffic: Mapping[str, AircraftState]) -> ControlCommand:
        """The controls for this tick, from the aircraft's state (and, for scripted triggers,
        the traffic's true states; a sense-and-avoid pilot must not read them)."""
        ...

    def targets(self) -> PilotTargets:
        """Current targets and references (logged with the controls)."""
        ...

    def perceive(self, own: AircraftState, perception: Perception) -> None:
        """The sense-and-avoid station's view after one of its ticks (ownship pilots)."""
        ...

    def observe(self, events: list[PilotEvent]) -> None:
        """Other pilots' new events (a scripted intruder may react to an avoidance)."""
        ...

    def reference(self) -> dict[str, float] | None:
        """A flight controller's full reference now (SI; e.g. ``pitch_rad``, ``altitude_m``),
        logged on ``/aircraft/<id>/reference``; None for pilots without one."""
        ...
