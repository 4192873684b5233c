"""The energy pilot: flatness-smoothed references flown by the energy-based controller.

The pipeline's smoothing and flight-control stages for one aircraft: the scenario's
schedules become a :class:`~harness.smooth.flight.FlightReference` (built once, within the
aircraft's limits scaled by ``limit_fraction``), which the
:class:`~harness.control.controller.EnergyController` tracks at ``control_hz`` from a
measurement of the true state with optional white noise (chapter 5: 0.01 rad on angles,
1.5 m/s on velocities), drawn from the pilot's own random stream.
"""

import math
from dataclasses import replace

import numpy as np

from harness.control.controller import ControlOutput, EnergyController
from harness.control.disturbance import RollRateMargin
from harness.control.model import FlightCondition
from harness.control.models import model_for
from harness.errors import ScenarioError
from harness.metrics.control import ControlMonitor, ControlSummary
from harness.pilots.approach import ApproachGuidance, GuidanceLimits
from harness.pilots.energy_measure import ControllerSensors
from harness.pilots.energy_reference import (
    altitude_limits,
    build_reference,
    energy_gains,
    pitch_room,
    rejoined,
    trim_point,
)
from harness.pilots.energy_report import (
    guided_targets,
    logged_reference,
    record_tick,
    schedule_targets,
)
from harness.pilots.events import PilotEvent, PilotTargets
from harness.pilots.path_tracker import PathGuidance
from harness.scenario.energy import EnergyPilotSpec
from harness.smooth import (
    AltitudeLimits,
    FlightReference,
    FlightSample,
    HeadingLimits,
    ScalarReference,
)
from harness.smooth.basis import Component, Shape
from harness.smooth.flight import flight_sample
from harness.smooth.superpose import truncated
from harness.world.aircraft import Aircraft, ControlCommand
from harness.world.limits import load_limits
from harness.world.runway import Runway
from harness.world.state import AircraftState

_HANDOVER_LEAD_S = 1.0  # [s] a continued slope starts this long before the handover


def _continuing(value: float, rate: float, t_s: float, name: str) -> ScalarReference:
    """A reference through ``value`` at ``t_s`` [s] with slope ``rate`` [unit/s] and no
    acceleration: a slope begun ``_HANDOVER_LEAD_S`` earlier, already settled at ``t_s``."""
    start = value - rate * _HANDOVER_LEAD_S
    slope = Component(Shape.SLOPE, t_s - _HANDOVER_LEAD_S, rate, 1e-3)
    return ScalarReference(start, (slope,), name)


class EnergyPilot:
    """Flies one aircraft with the energy-based controller (implements ``Pilot``).

    Parameters
    ----------
    aircraft_id : str
        The aircraft flown.
    spec : EnergyPilotSpec
        Its scenario section.
    aircraft : Aircraft
        The trimmed aircraft (its model and trim).
    start : AircraftState
        The state at the start.
    rng : numpy.random.Generator
        The pilot's random stream (measurement noise).
    """

    def __init__(
        self,
        aircraft_id: str,
        spec: EnergyPilotSpec,
        aircraft: Aircraft,
        start: AircraftState,
        rng: np.random.Generator,
    ) -> None:
        self.id = aircraft_id
        self.events: list[PilotEvent] = []
        self.spec = spec
        self.model = model_for(aircraft.model)
        self.limits = load_limits(aircraft.model)
        self.trim = trim_point(aircraft, self.model, start)
        cond = FlightCondition(
            start.airspeed_mps, start.alpha_rad, 0.0, (0.0, 0.0, 0.0), self.trim.density_kgm3
        )
        authority = self.model.pitch_authority(cond, self.trim.surfaces.elevator_rad, self.limits)
        self.authority = authority
        self.gear_height_m = aircraft.gear_height_m
        self.guidance: ApproachGuidance | None = None
        # A path tracker correcting the course and airspeed references at each tick.
        self.path_guidance: PathGuidance | None = None
        self._released: ApproachGuidance | None = None  # paused while a planner's plan flies
        try:
            self.flight = build_reference(spec, start, self.trim, authority, self.limits)
        except ValueError as exc:
            raise ScenarioError(f"aircraft {aircraft_id!r}: energy pilot: {exc}") from None
        self.controller = EnergyController(self.model, self.limits, energy_gains(spec), self.trim)
        self._sensors = ControllerSensors(spec.noise, rng, self.controller.gains.speed_gust_tau_s)
        self._roll_margin = RollRateMargin()
        self.monitor = ControlMonitor(aircraft_id, aircraft.model, spec.control_hz)
        self._period_s = 1.0 / spec.control_hz
        self._next_s = start.t_s
        self._last_tick_s: float | None = None
        self._command = self.controller.command(self.trim.surfaces)
        self._sample: FlightSample = self.flight.at(start.t_s)
        self._output: ControlOutput | None = None
        self._own = start
        comps = self.flight.heading.components
        self._heading_last_start_s = comps[-1].t0_s if comps else start.t_s
        self._schedule = self.flight  # the scenario's references, for a planner's rejoin
        self._pending: Runway | None = None  # an approach that starts at approach.start_s
        self._planned = False  # a planner's plan holds the references

    def replace_heading(self, heading: ScalarReference) -> None:
        """Fly a new heading reference from now on (a planner's smoothed plan); it must agree
        with the present one up to now, as a reference with steps added at the present
        time does."""
        self.flight = replace(self.flight, heading=heading)
        comps = heading.components
        self._heading_last_start_s = comps[-1].t0_s if comps else self._heading_last_start_s

    def release_guidance(self, t_s: float) -> bool:
        """Stop the approach guidance: from now on hold the heading and airspeed of its last
        reference (their rates restart from zero) and continue its altitude at its present
        climb rate (a plan's altitude profile turns from that slope; dropping it would step
        the flight-path reference, a pitch-rate spike). False when none was guiding."""
        if self.guidance is None:
            return self._release_schedule(t_s)
        ref = self._sample
        self._released, self.guidance = self.guidance, None
        self.flight = FlightReference(
            ScalarReference(ref.airspeed_mps, (), "airspeed_mps"),
            ScalarReference(ref.heading_rad, (), "heading_rad"),
            altitude=_continuing(ref.altitude_m, ref.altitude_rate_mps, t_s, "altitude_m"),
        )
        self._heading_last_start_s = t_s
        return True

    def _release_schedule(self, t_s: float) -> bool:
        """A plan takes over from a pitch schedule: from now on the heading reference as it
        is (no later schedule change) and an altitude reference through the present altitude
        at the present climb rate (a plan's altitude profile turns from that slope). False
        when no pitch schedule was flown (the plan's components superpose on the present
        references)."""
        self._planned = True
        if self.flight.pitch is None:
            return False
        own = self._own
        self.flight = FlightReference(
            self.flight.airspeed,
            truncated(self.flight.heading, t_s),
            altitude=_continuing(own.alt_msl_m, own.vertical_speed_mps, t_s, "altitude_m"),
        )
        return True

    def rejoin(self, t_s: float) -> bool:
        """Fly the landing references again after a planner's plan: the approach guidance it
        took over from, the approach if its start time has come, or else the scenario's
        schedules, joined smoothly from the present references (:func:`rejoined`). False
        when there is nothing to rejoin."""
        self._planned = False
        if self._released is not None:
            self.guidance, self._released = self._released, None
            self.guidance.resume_from(self.flight.at(t_s))
            return True
        if self._pending is not None and self._approach_due(t_s):
            return True
        if self._schedule.pitch is None or self.guidance is not None:
            return False
        k = self.spec.limit_fraction
        lim = self.limits
        v = max(self._own.airspeed_mps, 1.0)
        pitch_now = (
            self._output.pitch.pitch_rad if self._output is not None else self._own.pitch_rad
        )
        self.flight = rejoined(
            self._schedule,
            t_s,
            self.flight.heading.at(t_s)[0],
            pitch_now,
            HeadingLimits(v, None, k * lim.roll_max_rad, k * lim.roll_rate_max_rps),
            pitch_room(k, self.trim, self.authority, lim),
            self.spec.min_settling_s,
        )
        self._heading_last_start_s = t_s
        return True

    def scheduled_climb_mps(self, t_s: float) -> float:
        """The climb rate the scenario's schedules fly at ``t_s`` [s] [m/s]: V sin(θ_s − α)
        with the trim's α under a pitch schedule, the altitude schedule's rate otherwise."""
        ref = self._schedule
        if ref.pitch is not None:
            v = ref.airspeed.at(t_s)[0]
            return float(v * math.sin(ref.pitch.at(t_s)[0] - self.trim.alpha_rad))
        return float(ref.altitude.at(t_s)[1]) if ref.altitude is not None else 0.0

    def schedule_approach(self, runway: Runway) -> None:
        """Fly the approach to ``runway`` from ``approach.start_s`` on (the schedules until
        then; while a plan holds the references, from its rejoin)."""
        self._pending = runway

    def _approach_due(self, t_s: float) -> bool:
        """Start the pending approach when its time has come and no plan holds the
        references; True if it started."""
        spec = self.spec.approach
        if self._pending is None or self._planned or spec is None:
            return False
        if spec.start_s is not None and t_s + 1e-9 < spec.start_s:
            return False
        runway, self._pending = self._pending, None
        self.fly_approach(runway)
        return True

    def altitude_reference(self) -> ScalarReference:
        """The altitude reference MSL [m] a plan builds on: the one flown, or, under a pitch
        schedule, one through the present altitude at the present climb rate."""
        if self.flight.altitude is not None:
            return self.flight.altitude
        own = self._own
        return _continuing(own.alt_msl_m, own.vertical_speed_mps, own.t_s, "altitude_m")

    def go_around(self, t_s: float, reason: str) -> bool:
        """Go around on the approach being flown, or on the one a planner's plan took over
        from (its guidance takes over again, from the present reference). False when the
        pilot flies no approach."""
        if self.guidance is None and self._released is not None:
            self.guidance, self._released = self._released, None
            self.guidance.resume_from(self.flight.at(t_s))
        if self.guidance is None:
            return False
        self.guidance.go_around(t_s, reason)
        return True

    def replace_altitude(self, altitude: ScalarReference) -> None:
        """Fly a new altitude reference MSL [m] from now on (agreeing with the present one up
        to now, as a reference with components added at the present time does)."""
        if self.flight.altitude is None:
            raise ScenarioError(f"aircraft {self.id!r}: a pitch schedule has no altitude reference")
        self.flight = replace(self.flight, altitude=altitude)

    def replace_airspeed(self, airspeed: ScalarReference) -> None:
        """Fly a new airspeed reference [m/s] from now on."""
        self.flight = replace(self.flight, airspeed=airspeed)

    def altitude_limits(self, own: AircraftState) -> AltitudeLimits:
        """The limits a new altitude reference must keep at the present airspeed."""
        k = self.spec.limit_fraction
        pitch = pitch_room(k, self.trim, self.authority, self.limits)
        return altitude_limits(k, max(own.airspeed_mps, 1.0), self.trim, pitch, self.limits)

    def fly_approach(self, runway: Runway) -> ApproachGuidance:
        """Fly the ``approach:`` section's approach to ``runway`` from now on: the guidance's
        references replace the schedules (heading, altitude and airspeed). Returns the
        guidance, whose :meth:`~ApproachGuidance.go_around` any caller may invoke."""
        spec = self.spec.approach
        if spec is None:
            raise ScenarioError(f"aircraft {self.id!r}: the energy pilot has no approach: section")
        k, lim, a = self.spec.limit_fraction, self.limits, self.authority
        room = min(
            lim.elevator_max_rad - a.elevator_trim_rad, a.elevator_trim_rad - lim.elevator_min_rad
        )
        limits = GuidanceLimits(
            roll_max_rad=k * lim.roll_max_rad,
            roll_rate_max_rps=k * lim.roll_rate_max_rps,
            pitch_rate_max_rps=k * lim.pitch_rate_max_rps,
            pitch_accel_max_rps2=k
            * max(room, 0.0)
            * abs(a.elevator_power_nm_per_rad)
            / a.inertia_kgm2,  # eq. (47) at θ̇ = 0
            gamma_min_rad=k * (lim.pitch_min_rad - self.trim.alpha_rad),
            gamma_max_rad=k * (lim.pitch_max_rad - self.trim.alpha_rad),
            gear_height_m=self.gear_height_m,
        )
        self.guidance = ApproachGuidance(
            self.id, spec, runway, limits, self._own, self.events.append
        )
        return self.guidance

    def update(self, own: AircraftState) -> ControlCommand:
        """A new command at each control tick; the held one in between."""
        self._own = own
        if self._last_tick_s is not None:
            gap = own.t_s - self._last_tick_s
            if gap > 1.5 * self._period_s:
                raise ScenarioError(
                    f"aircraft {self.id!r}: the energy pilot's control_hz = "
                    f"{self.spec.control_hz:g} needs rates.pilot_hz >= {self.spec.control_hz:g} "
                    f"(the pilot ticks every {gap:.4f} s)"
                )
        self._last_tick_s = own.t_s
        if own.t_s + 1e-9 < self._next_s:
            return self._command
        self._next_s += self._period_s
        if self._pending is not None:
            self._approach_due(own.t_s)
        if self.guidance is not None:
            self._sample = ref = self.guidance.sample(own)
        elif self.path_guidance is not None:
            self._sample = ref = self._guided(own, self.path_guidance)
        else:
            self._sample = ref = self.flight.at(own.t_s)
        if self.controller.compiled is not None:  # no Measurement built: its values
            values = self._sensors.measure_values(own, self._period_s)
            out = self.controller.update_values(values, ref, self._period_s)
        else:
            out = self.controller.update(self._sensors.measure(own, self._period_s), ref,
                                         self._period_s)  # fmt: skip
        self._output = out
        self._command = self.controller.command(out.surfaces)
        self._record(own, ref, out)
        return self._command

    def _guided(self, own: AircraftState, tracker: PathGuidance) -> FlightSample:
        """The reference with the tracker's heading and airspeed (the path's course and the
        airspeed reference, corrected)."""
        f, t = self.flight, own.t_s
        heading, airspeed = tracker.guide(own, f.heading.at(t), f.airspeed.at(t))
        pitch = f.pitch.at(t) if f.pitch is not None else None
        altitude = f.altitude.at(t) if f.altitude is not None else None
        return flight_sample(t, airspeed, heading, pitch, altitude, f.g_mps2)

    def set_path_guidance(self, tracker: PathGuidance | None, t_s: float) -> None:
        """Fly the references through a path tracker from now on; None ends it: the heading
        then continues from the last guided one (value and rate) and the airspeed holds the
        last guided one (the caller ramps it back)."""
        if tracker is None and self.path_guidance is not None:
            ref = self._sample
            self.flight = replace(
                self.flight,
                heading=_continuing(ref.heading_rad, ref.heading_rate_radps, t_s, "heading_rad"),
                airspeed=ScalarReference(ref.airspeed_mps, (), "airspeed_mps"),
            )
            self._heading_last_start_s = t_s
        self.path_guidance = tracker

    def _record(self, s: AircraftState, ref: FlightSample, out: ControlOutput) -> None:
        heading_target = (
            ref.heading_rad if self.guidance is not None else self.flight.heading.target
        )
        roll_rate = record_tick(
            self.monitor,
            s,
            ref,
            out,
            heading_target,
            self._heading_last_start_s,
            self.limits.throttle_min_rad is not None,
            self.model,
        )
        self._roll_margin.update(
            s.t_s, roll_rate - ref.roll_rate_radps, ref.roll_rate_radps, self._period_s
        )

    def perceive(self, own: AircraftState, perception: object) -> None:
        """The energy pilot flies its schedules; it does not use the sensing station's view."""

    def observe(self, events: list[PilotEvent]) -> None:
        """The energy pilot does not react to other pilots' events."""

    def targets(self) -> PilotTargets:
        """Heading, altitude and airspeed: the schedule's target and the smoothed reference."""
        if self.guidance is not None:  # closed-loop guidance: no schedule, never steady
            return guided_targets(self._sample)
        return schedule_targets(self.flight, self._sample, self._own)

    def reference(self) -> dict[str, float] | None:
        """The controller's reference at the last control tick (SI keys)."""
        return logged_reference(self._sample, self._output, self.trim.pitch_rad)

    def control_summary(self) -> ControlSummary:
        """The controller's statistics so far (true state against the reference)."""
        return self.monitor.summary()

    def roll_rate_margin_rps(self) -> float:
        """The roll rate a turn must leave for the disturbances measured so far
        (:class:`~harness.control.disturbance.RollRateMargin`) [rad/s]."""
        return self._roll_margin.margin_rps


__all__ = [
    "EnergyPilot",
    "altitude_limits",
    "build_reference",
    "energy_gains",
    "pitch_room",
    "trim_point",
]
