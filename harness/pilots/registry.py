"""Pilot types by name: the scenario's ``pilot.type`` picks the builder."""

from collections.abc import Callable

from harness.errors import ScenarioError
from harness.pilots.base import Pilot
from harness.pilots.scripted import ScriptedPilot
from harness.scenario.model import AircraftSpec
from harness.world.aircraft import Aircraft
from harness.world.frames import EnuFrame
from harness.world.state import AircraftState

PilotBuilder = Callable[[AircraftSpec, Aircraft, AircraftState, EnuFrame], Pilot]


def _autopilot(
    spec: AircraftSpec, aircraft: Aircraft, start: AircraftState, frame: EnuFrame
) -> Pilot:
    return ScriptedPilot(spec.id, spec.pilot, aircraft.trim, start, frame)


PILOTS: dict[str, PilotBuilder] = {"autopilot": _autopilot}


def build_pilot(
    spec: AircraftSpec, aircraft: Aircraft, start: AircraftState, frame: EnuFrame
) -> Pilot:
    """The pilot the scenario asks for this aircraft.

    Raises
    ------
    ScenarioError
        For a pilot type with no builder; the message lists the known ones.
    """
    kind = spec.pilot.type
    try:
        builder = PILOTS[kind]
    except KeyError:
        raise ScenarioError(
            f"aircraft {spec.id!r}: unknown pilot type {kind!r}, expected one of "
            f"{', '.join(sorted(PILOTS))}"
        ) from None
    return builder(spec, aircraft, start, frame)
