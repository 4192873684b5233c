"""Pilot types by name: the scenario's ``pilot.type`` picks the builder."""

import math
from collections.abc import Callable, Sequence
from dataclasses import replace

import numpy as np

from harness.errors import ScenarioError
from harness.pilots.autopilot import Autopilot
from harness.pilots.base import Pilot
from harness.pilots.energy import EnergyPilot
from harness.pilots.follower import PlanFollower
from harness.pilots.inner import AutopilotLoop, EnergyLoop, InnerLoop
from harness.pilots.path_tracker import PathTracker, TrackGains
from harness.pilots.scripted import ScriptedPilot, autopilot_gains
from harness.pilots.sense_avoid import SenseAvoidPilot
from harness.plan.base import PlannerContext
from harness.plan.registry import build_planner
from harness.plan.route import FlightRoute
from harness.scenario.energy import EnergyPilotSpec
from harness.scenario.model import AircraftSpec, AutopilotSpec, RouteWaypoint, SenseAvoidSpec
from harness.scenario.planners import method_entry, method_name
from harness.world.aircraft import Aircraft
from harness.world.frames import EnuFrame
from harness.world.limits import load_limits
from harness.world.runway import Runway
from harness.world.state import AircraftState

PilotBuilder = Callable[
    [AircraftSpec, Aircraft, AircraftState, EnuFrame, np.random.Generator, Sequence[Runway]],
    Pilot,
]
"""Builds a pilot from its aircraft's spec, the trimmed aircraft, its initial state, the
scenario frame, the pilot's own random stream (for its sensor noise) and the scenario's
runways (for an approach)."""


def _autopilot(
    spec: AircraftSpec,
    aircraft: Aircraft,
    start: AircraftState,
    frame: EnuFrame,
    rng: np.random.Generator,
    runways: Sequence[Runway],
) -> Pilot:
    assert isinstance(spec.pilot, AutopilotSpec)
    return ScriptedPilot(spec.id, spec.pilot, aircraft.trim, start, frame)


def _sense_and_avoid(
    spec: AircraftSpec,
    aircraft: Aircraft,
    start: AircraftState,
    frame: EnuFrame,
    rng: np.random.Generator,
    runways: Sequence[Runway],
) -> Pilot:
    pilot = spec.pilot
    assert isinstance(pilot, SenseAvoidSpec)
    limits = load_limits(aircraft.model)
    inner: InnerLoop
    energy = pilot.energy or EnergyPilotSpec(type="energy")
    approach = None
    climb = None
    if pilot.controller == "energy":
        energy_pilot = EnergyPilot(spec.id, energy, aircraft, start, rng)
        approach = _fly_approach(spec.id, energy_pilot, runways)
        if approach is not None and pilot.waypoints:
            raise ScenarioError(
                f"aircraft {spec.id!r}: pilot.waypoints: a pilot that flies an approach to a "
                "runway takes no waypoints (the approach is its route)"
            )
        inner = EnergyLoop(energy_pilot)
        climb = energy_pilot.scheduled_climb_mps
    else:
        autopilot = Autopilot(aircraft.trim, start, autopilot_gains(pilot.gains))
        inner = AutopilotLoop(autopilot, limits)
    k = pilot.path_limit_fraction
    path_limits = replace(
        limits,
        roll_max_rad=k * limits.roll_max_rad,
        roll_rate_max_rps=k * limits.roll_rate_max_rps,
    )
    follower = PlanFollower(
        inner,
        path_limits,
        start,
        frame,
        reach_m=pilot.path_reach_m,
        aim_tolerance_rad=math.radians(pilot.path_aim_tolerance_deg),
        lookahead_s=pilot.path_lookahead_s,
        min_settling_s=energy.min_settling_s,
        settle_tolerance_rad=None
        if pilot.path_settle_tolerance_deg is None
        else math.radians(pilot.path_settle_tolerance_deg),
        tracker=_tracker(pilot) if pilot.path_following == "track" else None,
    )
    route = _flight_route(pilot.waypoints, start, frame) if pilot.waypoints else None
    context = PlannerContext(
        aircraft_id=spec.id,
        start=start,
        max_heading_rate_radps=math.radians(pilot.max_heading_rate_dps),
        predictor=follower,
        approach=approach,
        # The planner's stream: spawned from the pilot's, so independent of its noise draws
        # and, like every stream of the run, fixed by the scenario seed and the aircraft id.
        rng=rng.spawn(1)[0],
        reference_climb=climb,
        frame=frame,
        limits=path_limits,
        route=route,
    )
    planner = build_planner(pilot.planner, context)
    return SenseAvoidPilot(
        spec.id,
        planner,
        follower,
        inner,
        start,
        pilot.avoid,
        method=method_name(pilot.planner),
        entry=method_entry(pilot.planner),
        route=pilot.commands,
        waypoints=route,
    )


def _tracker(pilot: SenseAvoidSpec) -> PathTracker:
    """The path tracker of ``path_following: track``, from its ``path_track`` section."""
    t = pilot.path_track
    return PathTracker(
        TrackGains(
            cross_track_per_s=t.cross_track_per_s,
            cross_track_integral_per_s2=t.cross_track_integral_per_s2,
            along_track_per_s=t.along_track_per_s,
            along_track_integral_per_s2=t.along_track_integral_per_s2,
            max_correction_rad=math.radians(t.max_correction_deg),
            max_speed_change_mps=t.max_speed_change_mps,
            filter_radps=t.filter_rad_per_s,
        )
    )


def _flight_route(
    waypoints: Sequence[RouteWaypoint], start: AircraftState, frame: EnuFrame
) -> FlightRoute:
    """The pilot's waypoints as legs from the start (ENU east–north [m], altitudes MSL [m]:
    a waypoint without one keeps the previous)."""
    points = [np.array(start.pos_enu_m[:2], dtype=float)]
    altitudes = [start.alt_msl_m]
    for w in waypoints:
        if w.enu_m is not None:
            points.append(np.array(w.enu_m, dtype=float))
        else:
            assert w.lat_deg is not None and w.lon_deg is not None
            points.append(np.asarray(frame.to_enu(w.lat_deg, w.lon_deg, frame.alt0_m))[:2])
        altitudes.append(altitudes[-1] if w.altitude_m is None else w.altitude_m)
    return FlightRoute(np.array(points), np.array(altitudes))


def _energy(
    spec: AircraftSpec,
    aircraft: Aircraft,
    start: AircraftState,
    frame: EnuFrame,
    rng: np.random.Generator,
    runways: Sequence[Runway],
) -> Pilot:
    assert isinstance(spec.pilot, EnergyPilotSpec)
    pilot = EnergyPilot(spec.id, spec.pilot, aircraft, start, rng)
    _fly_approach(spec.id, pilot, runways)
    return pilot


def _fly_approach(aircraft_id: str, pilot: EnergyPilot, runways: Sequence[Runway]) -> Runway | None:
    """Start the energy pilot's ``approach:`` to its runway, if it has one; the runway."""
    if pilot.spec.approach is None:
        return None
    by_id = {r.id: r for r in runways}
    name = pilot.spec.approach.runway
    if name not in by_id:
        raise ScenarioError(
            f"aircraft {aircraft_id!r}: approach runway {name!r} is not one of the scenario's "
            f"runways ({', '.join(by_id) or 'none'})"
        )
    if pilot.spec.approach.start_s is not None:
        pilot.schedule_approach(by_id[name])  # the schedules until approach.start_s
    else:
        pilot.fly_approach(by_id[name])
    return by_id[name]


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

    An energy pilot with an ``approach:`` section flies it to its runway, one of ``runways``;
    so does a sense-and-avoid pilot whose ``energy:`` section has one, until its planner's
    first plan takes over (or asks for a go-around).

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
    return builder(spec, aircraft, start, frame, rng, runways)
