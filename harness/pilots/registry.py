"""Pilot types by name: the scenario's ``pilot.type`` picks the builder."""

import math
from collections.abc import Callable, Sequence

import numpy as np

from harness.errors import ScenarioError
from harness.pilots.autopilot import Autopilot
from harness.pilots.base import Pilot
from harness.pilots.energy import EnergyPilot
from harness.pilots.follower import PlanFollower
from harness.pilots.inner import AutopilotLoop, EnergyLoop, InnerLoop
from harness.pilots.scripted import ScriptedPilot, autopilot_gains
from harness.pilots.sense_avoid import SenseAvoidPilot
from harness.plan.registry import PlannerContext, build_planner
from harness.scenario.energy import EnergyPilotSpec
from harness.scenario.model import AircraftSpec, AutopilotSpec, SenseAvoidSpec
from harness.world.aircraft import Aircraft
from harness.world.frames import EnuFrame
from harness.world.limits import load_limits
from harness.world.runway import Runway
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


def _sense_and_avoid(
    spec: AircraftSpec,
    aircraft: Aircraft,
    start: AircraftState,
    frame: EnuFrame,
    rng: np.random.Generator,
) -> Pilot:
    pilot = spec.pilot
    assert isinstance(pilot, SenseAvoidSpec)
    limits = load_limits(aircraft.model)
    inner: InnerLoop
    energy = pilot.energy or EnergyPilotSpec(type="energy")
    if pilot.controller == "energy":
        inner = EnergyLoop(EnergyPilot(spec.id, energy, aircraft, start, rng))
    else:
        autopilot = Autopilot(aircraft.trim, start, autopilot_gains(pilot.gains))
        inner = AutopilotLoop(autopilot, limits)
    follower = PlanFollower(inner, limits, start, frame, min_settling_s=energy.min_settling_s)
    context = PlannerContext(
        aircraft_id=spec.id,
        start=start,
        max_heading_rate_radps=math.radians(pilot.max_heading_rate_dps),
        predictor=follower,
    )
    planner = build_planner(pilot.planner, context)
    return SenseAvoidPilot(spec.id, planner, follower, inner, start, pilot.avoid)


def _energy(
    spec: AircraftSpec,
    aircraft: Aircraft,
    start: AircraftState,
    frame: EnuFrame,
    rng: np.random.Generator,
) -> Pilot:
    assert isinstance(spec.pilot, EnergyPilotSpec)
    return EnergyPilot(spec.id, spec.pilot, aircraft, start, rng)


PILOTS: dict[str, PilotBuilder] = {
    "autopilot": _autopilot,
    "sense_and_avoid": _sense_and_avoid,
    "energy": _energy,
}


def build_pilot(
    spec: AircraftSpec,
    aircraft: Aircraft,
    start: AircraftState,
    frame: EnuFrame,
    rng: np.random.Generator,
    runways: Sequence[Runway] = (),
) -> Pilot:
    """The pilot the scenario asks for this aircraft.

    An energy pilot with an ``approach:`` section flies it to its runway, one of ``runways``.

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
    pilot = builder(spec, aircraft, start, frame, rng)
    if isinstance(pilot, EnergyPilot) and pilot.spec.approach is not None:
        by_id = {r.id: r for r in runways}
        name = pilot.spec.approach.runway
        if name not in by_id:
            raise ScenarioError(
                f"aircraft {spec.id!r}: approach runway {name!r} is not one of the scenario's "
                f"runways ({', '.join(by_id) or 'none'})"
            )
        pilot.fly_approach(by_id[name])
    return pilot
