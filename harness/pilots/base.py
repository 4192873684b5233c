"""What every pilot offers the loop: controls for this tick, its targets, its events."""

from collections.abc import Mapping
from typing import Protocol, runtime_checkable

from harness.pilots.events import PilotEvent, PilotTargets
from harness.plan.base import Perception, PlanRecordMessage
from harness.world.aircraft import ControlCommand
from harness.world.state import AircraftState


class Pilot(Protocol):
    """A pilot flies one aircraft from its own state.

    No pilot is handed the other aircraft's true states through this interface: a scripted
    pilot that needs them for its triggers has :class:`TruthFedPilot`'s own method; the
    sense-and-avoid pilot sees the traffic only as the station's :class:`Perception`.

    Attributes
    ----------
    id : str
        The aircraft it flies.
    events : list[PilotEvent]
        What it did so far (appended to; the loop logs new ones).
    """

    id: str
    events: list[PilotEvent]

    def update(self, own: AircraftState) -> ControlCommand:
        """The controls for this tick, from the aircraft's own state."""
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


@runtime_checkable
class TruthFedPilot(Protocol):
    """A scripted pilot whose triggers read the true states of the other aircraft."""

    def see_truth(self, traffic: Mapping[str, AircraftState]) -> None:
        """Every aircraft's true state now, before this tick's :meth:`Pilot.update`."""
        ...


@runtime_checkable
class PlanRecordingPilot(Protocol):
    """A pilot whose planner may keep a record of each plan (a
    :class:`harness.plan.base.RecordingPlanner`); the loop logs them on ``/planner``."""

    def records_plans(self) -> bool:
        """True when its planner keeps plan records (the loop then opens ``/planner``)."""
        ...

    def drain_plan_records(self) -> list[PlanRecordMessage]:
        """The records of the plans made since the last call, each with ``t_s`` [s],
        ``aircraft``, ``planner`` (the registry name) and the planner's own fields."""
        ...
