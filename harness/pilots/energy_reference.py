"""The energy pilot's references and operating point: its gains, the trim in the model's
conventions, the pitch and altitude limits, and the schedules as one flight reference."""

import math
from collections.abc import Callable
from dataclasses import replace

from harness.control.controller import TrimPoint
from harness.control.gains import EnergyGains
from harness.control.model import AircraftModel, Surfaces, air_density_kgm3
from harness.geometry import wrap_pi
from harness.scenario.energy import EnergyPilotSpec
from harness.scenario.model import TurnDirection
from harness.smooth import (
    AltitudeLimits,
    FlightReference,
    HeadingLimits,
    PitchAuthority,
    PitchLimits,
    ScalarReference,
    altitude_reference,
    heading_reference,
    pitch_reference,
    waypoint_heading,
)
from harness.smooth.basis import Component, Shape
from harness.world.aircraft import Aircraft
from harness.world.limits import AircraftLimits
from harness.world.state import AircraftState


def energy_gains(spec: EnergyPilotSpec) -> EnergyGains:
    """The default gains with the scenario's overrides."""
    return replace(EnergyGains(), **spec.gains.model_dump(exclude_none=True))


def trim_point(aircraft: Aircraft, model: AircraftModel, start: AircraftState) -> TrimPoint:
    """The aircraft's initial trim in the model's conventions."""
    fdm = aircraft.fdm
    c = start.controls
    # Controls report the right aileron: the RCAM's δ_A, minus the Aerosonde's δa.
    aileron = -model.aileron_sign * c.aileron_rad
    return TrimPoint(
        airspeed_mps=start.airspeed_mps,
        density_kgm3=air_density_kgm3(start),
        alpha_rad=start.alpha_rad,
        pitch_rad=start.pitch_rad,
        surfaces=Surfaces(
            c.elevator_rad,
            aileron,
            c.rudder_rad,
            model.throttle_from_norm(aircraft.trim.throttle_norm),
        ),
        command_trim_norm=(
            aircraft.trim.pitch_trim_norm,
            float(fdm["fcs/roll-trim-cmd-norm"]),
            float(fdm["fcs/yaw-trim-cmd-norm"]),
        ),
    )


def pitch_room(
    fraction: float, trim: TrimPoint, authority: PitchAuthority, limits: AircraftLimits
) -> PitchLimits:
    """Pitch-rate and elevator limits scaled by ``fraction`` about the trim."""
    room = replace(
        authority,
        elevator_min_rad=trim.surfaces.elevator_rad
        + fraction * (limits.elevator_min_rad - trim.surfaces.elevator_rad),
        elevator_max_rad=trim.surfaces.elevator_rad
        + fraction * (limits.elevator_max_rad - trim.surfaces.elevator_rad),
    )
    return PitchLimits(
        fraction * limits.pitch_rate_max_rps, limits.pitch_min_rad, limits.pitch_max_rad, room
    )


def altitude_limits(
    fraction: float,
    airspeed_mps: float,
    trim: TrimPoint,
    pitch: PitchLimits,
    limits: AircraftLimits,
) -> AltitudeLimits:
    """Flight-path limits of an altitude reference: the pitch range less the trim α, scaled
    by ``fraction``, with the pitch-rate and elevator limits ``pitch`` (eqs. 44–51)."""
    return AltitudeLimits(
        airspeed_mps,
        fraction * (limits.pitch_min_rad - trim.alpha_rad),
        fraction * (limits.pitch_max_rad - trim.alpha_rad),
        pitch,
    )


def build_reference(
    spec: EnergyPilotSpec,
    start: AircraftState,
    trim: TrimPoint,
    authority: PitchAuthority,
    limits: AircraftLimits,
) -> FlightReference:
    """The scenario's schedules as one reference, within ``limit_fraction`` of the limits."""
    k = spec.limit_fraction
    v = spec.airspeed_mps or start.airspeed_mps
    pitch_limits = pitch_room(k, trim, authority, limits)
    heading_limits = HeadingLimits(v, None, k * limits.roll_max_rad, k * limits.roll_rate_max_rps)
    psi0 = start.heading_rad
    if spec.waypoints:
        heading = waypoint_heading(
            (float(start.pos_enu_m[0]), float(start.pos_enu_m[1])),
            psi0,
            spec.waypoints,
            heading_limits,
        )
    else:
        changes, psi = [], psi0
        for c in spec.heading_changes:
            if c.change_deg is not None:
                delta = math.radians(c.change_deg)
            else:
                assert c.heading_deg is not None
                delta = wrap_pi(math.radians(c.heading_deg) - psi)
                if c.turn_direction == TurnDirection.LEFT and delta > 0.0:
                    delta -= 2.0 * math.pi
                elif c.turn_direction == TurnDirection.RIGHT and delta < 0.0:
                    delta += 2.0 * math.pi
            changes.append((c.at_s, delta))
            psi += delta
        heading = heading_reference(psi0, changes, heading_limits, spec.min_settling_s)
    airspeed = ScalarReference(v, (), "airspeed_mps")
    if spec.pitch_schedule is not None:
        offset = trim.pitch_rad if spec.pitch_relative_to_trim else 0.0
        knots = [(p.t_s, offset + math.radians(p.pitch_deg)) for p in spec.pitch_schedule]
        pitch = pitch_reference(start.pitch_rad, knots, pitch_limits, spec.min_settling_s)
        return FlightReference(airspeed, heading, pitch=pitch)
    if spec.altitude_schedule is not None:
        knots = [(a.t_s, a.altitude_m) for a in spec.altitude_schedule]
        if knots[0][1] != start.alt_msl_m:
            knots.insert(0, (knots[0][0], start.alt_msl_m))
    else:
        knots = [(0.0, start.alt_msl_m)]
    alt_limits = altitude_limits(k, v, trim, pitch_limits, limits)
    altitude = altitude_reference(knots, alt_limits, spec.min_settling_s)
    return FlightReference(airspeed, heading, altitude=altitude)


def rejoined(
    schedule: FlightReference,
    t_s: float,
    heading_now_rad: float,
    pitch_now_rad: float,
    heading_limits: HeadingLimits,
    pitch_limits: PitchLimits,
    min_settling_s: float,
) -> FlightReference:
    """The scenario's schedules again from ``t_s`` [s], reached smoothly from where a plan
    left the references (a planner's rejoin after an avoidance).

    The heading and pitch schedules are taken as they are, offset by the present difference
    ψ* − ψ_s(t) and θ* − θ_s(t), and a step of minus that difference, filtered by eq. (29),
    starts now: the reference is continuous in value and joins the schedule within the
    heading (eqs. 75–78) and pitch-rate limits (eqs. 44–51), no faster than
    ``min_settling_s``.

    Parameters
    ----------
    schedule : FlightReference
        The scenario's reference (heading and pitch schedules).
    t_s : float
        Now [s].
    heading_now_rad, pitch_now_rad : float
        The reference flown now [rad].
    heading_limits : HeadingLimits
        Roll and roll-rate limits of the heading step.
    pitch_limits : PitchLimits
        Pitch-rate and elevator limits of the pitch step.
    min_settling_s : float
        Floor on both steps' settling time [s].

    Returns
    -------
    FlightReference
    """
    assert schedule.pitch is not None

    def joined(
        ref: ScalarReference, now: float, settling: Callable[[float], float]
    ) -> ScalarReference:
        gap = now - ref.at(t_s)[0]
        if ref is schedule.heading:
            gap = wrap_pi(gap)
        if abs(gap) < 1e-9:
            return ref
        ts = max(settling(-gap), min_settling_s, 1e-3)
        comps = sorted((*ref.components, Component(Shape.STEP, t_s, -gap, ts)), key=_start)
        return ScalarReference(ref.initial + gap, tuple(comps), ref.name)

    return FlightReference(
        schedule.airspeed,
        joined(schedule.heading, heading_now_rad, heading_limits.step_settling),
        pitch=joined(schedule.pitch, pitch_now_rad, pitch_limits.step_settling),
    )


def _start(c: Component) -> float:
    return c.t0_s
