"""Pilot types by name: the scenario's ``pilot.type`` picks the builder."""

from collections.abc import Callable

import numpy as np

from harness.errors import ScenarioError
from harness.pilots.base import Pilot
from harness.pilots.energy import EnergyPilot
from harness.pilots.scripted import ScriptedPilot
from harness.scenario.energy import EnergyPilotSpec
from harness.scenario.model import AircraftSpec, AutopilotSpec
from harness.world.aircraft import Aircraft
from harness.world.frames import EnuFrame
from harness.world.state import AircraftState

PilotBuilder = Callable[
    [AircraftSpec, Aircraft, AircraftState, EnuFrame, np.random.Generator], Pilot
]
"""Builds a pilot from its aircraft's spec, the trimmed aircraft, its initial state, the
scenario frame and the pilot's own random stream (for its sensor noise)."""


def _autopilot(
    spec: AircraftSpec,
    aircraft: Aircraft,
    start: AircraftState,
    frame: EnuFrame,
    rng: np.random.Generator,
) -> Pilot:
    assert isinstance(spec.pilot, AutopilotSpec)
    return ScriptedPilot(spec.id, spec.pilot, aircraft.trim, start, frame)


def _energy(
    spec: AircraftSpec,
    aircraft: Aircraft,
    start: AircraftState,
    frame: EnuFrame,
    rng: np.random.Generator,
) -> Pilot:
    assert isinstance(spec.pilot, EnergyPilotSpec)
    return EnergyPilot(spec.id, spec.pilot, aircraft, start, rng)


PILOTS: dict[str, PilotBuilder] = {"autopilot": _autopilot, "energy": _energy}


def build_pilot(
    spec: AircraftSpec,
    aircraft: Aircraft,
    start: AircraftState,
    frame: EnuFrame,
    rng: np.random.Generator,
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
    return builder(spec, aircraft, start, frame, rng)
