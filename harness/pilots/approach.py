"""Approach and landing guidance: centreline, glide path, flare, go-around and circuit.

From the aircraft's navigation state and a runway, :class:`ApproachGuidance` makes the
reference the energy controller tracks (a :class:`~harness.smooth.flight.FlightSample` per
control tick), built from three flat outputs kept as filtered states:

- heading ψ*: a command ψ_c = χ − sat(atan(y/L)) that steers onto the present leg's line
  (course χ, cross-track y [m] positive right, look-ahead L = V·T_L), followed by a critically
  damped second-order filter whose rate and acceleration stay inside the turn-rate and
  roll-rate limits (ψ̇ ≤ g tan φ_max/V, ψ̈ ≤ g φ̇_max/V);
- altitude h*: a climb-rate command ḣ_c (hold, glide path, flare or climb), followed by a
  critically damped second-order filter on ḣ* whose ḧ* and h⃛* stay inside the pitch-rate and
  elevator limits (γ̇ ≤ θ̇_max, γ̈ ≤ θ̈_max from the elevator authority, eqs. 44–51) and whose
  ḣ* stays inside the flight-path range;
- airspeed V*: a first-order approach to the phase's target at a bounded acceleration.

Vertically, with h the wheels' height above the runway and d the distance to the aim point:
on the glide path of angle γ_gs, h_gs = d tan γ_gs and ḣ_c = −V_g tan γ_gs + (h_gs − h*)/τ_h;
from the flare height h_f down, ḣ_c = −(h + h₀)/τ with τ = h_f/(V_g tan γ_gs − ḣ_td) and
h₀ = ḣ_td τ, so the flare starts at the glide path's sink rate and ends at ``ḣ_td``. In the
flare h is the aircraft's own wheel height, not the reference's, and the height reference is
the aircraft's: the flare is a sink-rate law closed on the measured height (as an autoland's
on its radio altitude). Closed on the reference's own curve instead, the altitude loop chased
a height error through the flare, overshot in pitch, ballooned and sank onto the runway at
up to 1.6 m/s.

Where the glide path meets the runway: the flare's reference reaches the ground
t_f = τ ln((h_f + h₀)/h₀) after it starts, V t_f along the runway, while the glide path would
have met the ground h_f / tan γ_gs after the flare's start; the difference is how far the
flare floats beyond the glide path's touchdown (:func:`flare_float_m`, about 400 m at
80 m/s, 3° and a 15 m flare to 0.5 m/s). With ``aim: touchdown`` the glide path meets the
runway that far short of the aim point, so the reference touches down on it; with
``aim: glide_path`` at the aim point itself.
"""

import math
from collections.abc import Callable
from dataclasses import dataclass
from enum import StrEnum

from harness.geometry import wrap_pi
from harness.pilots.events import EventKind, PilotEvent
from harness.scenario.energy import ApproachSpec
from harness.smooth import FlightSample
from harness.smooth.flight import flight_sample
from harness.units import G_MPS2
from harness.world.runway import Runway, RunwayPosition
from harness.world.state import AircraftState

LOOKAHEAD_S = 20.0  # [s] T_L: the line is joined with a time constant of about T_L
HOLD_TAU_S = 10.0  # [s] τ_h: altitude errors are removed with this time constant
HEADING_OMEGA_RPS = 0.3  # [rad/s] heading filter's natural frequency
CLIMB_OMEGA_RPS = 0.6  # [rad/s] climb-rate filter's natural frequency
FLARE_OMEGA_TAU = 3.0  # in the flare the climb-rate filter's frequency is this over τ [-]
SPEED_GAIN_PS = 0.1  # [1/s] airspeed reference approaches its target at this rate
ACCEL_MAX_MPS2 = 0.5  # [m/s²] airspeed reference's acceleration bound
CLIMB_RATE_MPS = 5.0  # [m/s] go-around climb rate (less if the flight-path range is smaller)
CAPTURE_BAND_M = 5.0  # [m] the glide path is joined when it is this close above the aircraft
DRIFT_TAU_S = 5.0  # [s] low-pass of the heading-to-course difference
CIRCUIT_BANK_FRACTION = 0.7  # circuit turns are sized for this fraction of the bank limit


class Phase(StrEnum):
    """What the guidance is flying."""

    APPROACH = "approach"  # onto the centreline; level until the glide path, then down it
    FLARE = "flare"  # the exponential flare to touchdown
    GO_AROUND = "go_around"  # climbing to the pattern altitude on the circuit


@dataclass(frozen=True)
class GuidanceLimits:
    """The limits the guidance keeps its references inside (SI, already scaled).

    Attributes
    ----------
    roll_max_rad, roll_rate_max_rps : float
        Bank and roll-rate bounds [rad, rad/s].
    pitch_rate_max_rps : float
        Pitch-rate bound, which bounds γ̇* [rad/s].
    pitch_accel_max_rps2 : float
        Pitch acceleration the elevator room gives (eq. 47 at trim), which bounds γ̈* [rad/s²].
    gamma_min_rad, gamma_max_rad : float
        Flight-path range [rad] (pitch limits less the trim α).
    gear_height_m : float
        Height of the CG above the wheels [m].
    """

    roll_max_rad: float
    roll_rate_max_rps: float
    pitch_rate_max_rps: float
    pitch_accel_max_rps2: float
    gamma_min_rad: float
    gamma_max_rad: float
    gear_height_m: float


@dataclass(frozen=True)
class _Leg:
    """A straight line to fly: through ``origin`` (runway frame) on ``course_rad``, until the
    runway-frame coordinate ``axis`` passes ``until`` in the direction ``sign``."""

    name: str
    origin_along_m: float
    origin_cross_m: float
    course_rad: float
    axis: str
    until: float
    sign: float

    def done(self, p: RunwayPosition) -> bool:
        return self.sign * (float(getattr(p, self.axis)) - self.until) >= 0.0


def flare_float_m(
    speed_mps: float, tan_gs: float, flare_height_m: float, sink_td_mps: float
) -> float:
    """How far beyond the glide path's own touchdown the flare's reference touches down [m],
    flown at ``speed_mps`` [m/s] (module docstring)."""
    sink_gs = speed_mps * tan_gs
    sink_td = min(sink_td_mps, 0.9 * sink_gs)
    tau = flare_height_m / (sink_gs - sink_td)
    h0 = sink_td * tau
    return speed_mps * tau * math.log((flare_height_m + h0) / h0) - flare_height_m / tan_gs


def _clip(x: float, bound: float) -> float:
    return max(-bound, min(bound, x))


class ApproachGuidance:
    """The approach-and-landing reference for one aircraft and one runway.

    Parameters
    ----------
    aircraft_id : str
        The aircraft (named in its events).
    spec : ApproachSpec
        The scenario's ``approach:`` section.
    runway : Runway
        The runway to land on.
    limits : GuidanceLimits
        Flyability limits.
    start : AircraftState
        The state at the start (the filters start from it).
    emit : callable
        Called with each :class:`PilotEvent` (approach, flare, go-around, circuit legs).
    """

    def __init__(
        self,
        aircraft_id: str,
        spec: ApproachSpec,
        runway: Runway,
        limits: GuidanceLimits,
        start: AircraftState,
        emit: Callable[[PilotEvent], None],
    ) -> None:
        self.id = aircraft_id
        self.spec = spec
        self.runway = runway
        self.limits = limits
        self._emit = emit
        self.tan_gs = math.tan(math.radians(spec.glide_slope_deg))
        self.v_app = spec.approach_airspeed_mps or start.airspeed_mps
        self.v_td = spec.touchdown_airspeed_mps or self.v_app
        # Where the glide path meets the runway, along it from the threshold [m].
        self.glide_origin_m = runway.aim_point_m
        if spec.aim == "touchdown":
            self.glide_origin_m -= flare_float_m(
                self.v_app, self.tan_gs, spec.flare_height_m, spec.touchdown_sink_rate_mps
            )
        self.phase = Phase.APPROACH
        self.approach_number = 1
        self.captured = False  # on the glide path (else holding altitude until it is met)
        self.hold_altitude_m = start.alt_msl_m
        self._legs: list[_Leg] = [self._final()]
        self._t_s = start.t_s
        self._psi = (start.heading_rad, 0.0, 0.0)
        climb = start.vertical_speed_mps
        self._h = (start.alt_msl_m, climb, 0.0)
        self._v = (start.airspeed_mps, 0.0)
        self._flare: tuple[float, float] = (1.0, 0.0)  # τ [s], h₀ [m]
        self._drift_rad = 0.0  # heading less the ENU course over ground, low-passed
        self._event(
            start.t_s, EventKind.APPROACH, f"approach {self.approach_number} to {runway.id}"
        )

    # -- public -------------------------------------------------------------------------------

    def resume_from(self, sample: FlightSample) -> None:
        """Take over again from another reference (a planner's plan flown meanwhile): the
        filters restart from its heading, altitude and airspeed and their rates."""
        self._t_s = sample.t_s
        self._psi = (sample.heading_rad, sample.heading_rate_radps, 0.0)
        self._h = (sample.altitude_m, sample.altitude_rate_mps, 0.0)
        self._v = (sample.airspeed_mps, sample.airspeed_rate_mps2)

    def go_around(self, t_s: float, reason: str) -> None:
        """Abandon the approach now: climb to the pattern altitude, fly a circuit and approach
        again. Without a ``go_around:`` section the pattern altitude is the initial altitude
        and the circuit is left-hand.

        Parameters
        ----------
        t_s : float
            Simulation time [s].
        reason : str
            Why (logged with the event).
        """
        if self.phase == Phase.GO_AROUND:
            return
        ga = self.spec.go_around
        self.phase = Phase.GO_AROUND
        self.captured = False
        if ga is not None:
            self.hold_altitude_m = ga.pattern_altitude_m
        side = -1.0 if ga is None or ga.circuit == "left" else 1.0
        self._legs = self._circuit(side)
        self._event(t_s, EventKind.GO_AROUND, f"go-around: {reason}")

    def sample(self, own: AircraftState) -> FlightSample:
        """The reference now, from the aircraft's navigation state (one call per control tick)."""
        dt = max(0.0, own.t_s - self._t_s)
        self._t_s = own.t_s
        p = self.runway.locate(own.pos_enu_m, own.alt_msl_m)
        ground_speed = math.hypot(float(own.vel_enu_mps[0]), float(own.vel_enu_mps[1]))
        self._advance_legs(own.t_s, p)
        wheels_m = p.height_m - self.limits.gear_height_m
        self._phase_changes(own.t_s, p, wheels_m, ground_speed)
        self._step_heading(own, dt)
        self._step_altitude(p, ground_speed, dt)
        self._step_speed(dt)
        psi, psi_d, psi_dd = self._psi
        h, h_d, h_dd = self._h
        v, v_d = self._v
        return flight_sample(
            own.t_s, (v, v_d, 0.0, 0.0), (psi, psi_d, psi_dd, 0.0), None, (h, h_d, h_dd, 0.0)
        )

    # -- phases and legs ----------------------------------------------------------------------

    def _event(self, t_s: float, kind: EventKind, detail: str) -> None:
        self._emit(PilotEvent(t_s, self.id, kind, self.approach_number - 1, detail))

    def _final(self) -> _Leg:
        return _Leg("final", 0.0, 0.0, self.runway.heading_rad, "along_m", math.inf, 1.0)

    def _circuit(self, side: float) -> list[_Leg]:
        """Upwind, crosswind, downwind, base and final, turns to the ``side`` (−1 left)."""
        rwy = self.runway
        bank = CIRCUIT_BANK_FRACTION * self.limits.roll_max_rad
        radius = self.v_app**2 / (G_MPS2 * math.tan(bank))
        width = 2.5 * radius
        height = self.hold_altitude_m - rwy.elevation_m - self.limits.gear_height_m
        final_m = max(height, 0.0) / self.tan_gs + 2.0 * radius + self.glide_origin_m
        turn_out = rwy.length_m + 2.0 * radius
        psi = rwy.heading_rad
        quarter = side * 0.5 * math.pi
        return [
            _Leg("upwind", 0.0, 0.0, psi, "along_m", turn_out - radius, 1.0),
            _Leg(
                "crosswind", turn_out, 0.0, psi + quarter, "cross_m", side * (width - radius), side
            ),
            _Leg("downwind", 0.0, side * width, psi + math.pi, "along_m", -final_m + radius, -1.0),
            _Leg("base", -final_m, 0.0, psi - quarter, "cross_m", side * radius, -side),
            self._final(),
        ]

    def _advance_legs(self, t_s: float, p: RunwayPosition) -> None:
        while len(self._legs) > 1 and self._legs[0].done(p):
            self._legs.pop(0)
            leg = self._legs[0]
            if leg.name == "final":
                self.phase = Phase.APPROACH
                self.approach_number += 1
                self._event(
                    t_s, EventKind.APPROACH, f"approach {self.approach_number} to {self.runway.id}"
                )
            else:
                self._event(t_s, EventKind.CIRCUIT, leg.name)

    def _phase_changes(self, t_s: float, p: RunwayPosition, wheels_m: float, vg: float) -> None:
        if self.phase != Phase.APPROACH or self._legs[0].name != "final":
            return
        ga = self.spec.go_around
        if (
            ga is not None
            and ga.at_height_m is not None
            and self.approach_number == 1
            and wheels_m <= ga.at_height_m
        ):
            self.go_around(t_s, f"scripted at {ga.at_height_m:g} m above the runway")
            return
        # Joined once the path comes down to the aircraft (or at once when it is above it).
        near = self._glide_height_m(p) - wheels_m <= CAPTURE_BAND_M
        if not self.captured and near and p.along_m < self.glide_origin_m:
            self.captured = True
            self._event(t_s, EventKind.APPROACH, f"glide path captured at {wheels_m:.0f} m")
        if self.captured and wheels_m <= self.spec.flare_height_m:
            sink_gs = vg * self.tan_gs
            sink_td = min(self.spec.touchdown_sink_rate_mps, 0.9 * sink_gs)
            tau = self.spec.flare_height_m / (sink_gs - sink_td)
            self._flare = (tau, sink_td * tau)
            self.phase = Phase.FLARE
            self._event(t_s, EventKind.FLARE, f"flare at {wheels_m:.1f} m, τ = {tau:.2f} s")

    def _glide_height_m(self, p: RunwayPosition) -> float:
        """The glide path's wheel height above the runway at this point [m]."""
        return (self.glide_origin_m - p.along_m) * self.tan_gs

    # -- the three filtered references --------------------------------------------------------

    def _step_heading(self, own: AircraftState, dt: float) -> None:
        leg = self._legs[0]
        e0, n0 = self.runway.to_enu(leg.origin_along_m, leg.origin_cross_m)
        de, dn = float(own.pos_enu_m[0]) - e0, float(own.pos_enu_m[1]) - n0
        cross = de * math.cos(leg.course_rad) - dn * math.sin(leg.course_rad)
        v = max(self._v[0], 1.0)
        lookahead = v * LOOKAHEAD_S
        intercept = math.radians(self.spec.intercept_angle_deg)
        if leg.name != "final":
            intercept = max(intercept, math.radians(45.0))
        psi, rate, _ = self._psi
        # The controller holds the true heading at the aircraft, the legs are courses in the
        # scenario's ENU frame: the difference (meridian convergence, sideslip, wind drift)
        # is added to the command.
        ve, vn = float(own.vel_enu_mps[0]), float(own.vel_enu_mps[1])
        if math.hypot(ve, vn) > 1.0:
            drift = wrap_pi(own.heading_rad - math.atan2(ve, vn))
            self._drift_rad += min(1.0, dt / DRIFT_TAU_S) * (drift - self._drift_rad)
        command = leg.course_rad + self._drift_rad
        command -= _clip(math.atan(cross / lookahead), intercept)
        command = psi + wrap_pi(command - psi)
        lim = self.limits
        rate_max = G_MPS2 * math.tan(lim.roll_max_rad) / v
        accel_max = G_MPS2 * lim.roll_rate_max_rps / v
        w = HEADING_OMEGA_RPS
        accel = _clip(w * w * (command - psi) - 2.0 * w * rate, accel_max)
        if abs(rate) >= rate_max and accel * rate > 0.0:
            accel = 0.0
        rate = _clip(rate + accel * dt, rate_max)
        self._psi = (psi + rate * dt, rate, accel)

    def _climb_command(self, p: RunwayPosition, vg: float) -> tuple[float, float]:
        """The climb-rate command ḣ_c [m/s] and its rate of change [m/s²] (feed-forward)."""
        h_ref = self._h[0] - self.runway.elevation_m - self.limits.gear_height_m
        if self.phase == Phase.FLARE:
            tau, h0 = self._flare
            # Closed on the aircraft's own wheel height: a balloon asks for more sink, a
            # low flare for less, instead of a height error against an open-loop curve.
            wheels = p.height_m - self.limits.gear_height_m
            rate = -(max(wheels, 0.0) + h0) / tau
            return rate, (-self._h[1] / tau if wheels > 0.0 else 0.0)
        if self.phase == Phase.APPROACH and self.captured:
            # The correction towards the path is at most the path's own sink rate.
            gs = -vg * self.tan_gs
            fix = _clip((self._glide_height_m(p) - h_ref) / HOLD_TAU_S, -gs)
            return gs + fix, 0.0
        climb = (self.hold_altitude_m - self._h[0]) / HOLD_TAU_S
        return _clip(climb, CLIMB_RATE_MPS), 0.0

    def _step_altitude(self, p: RunwayPosition, vg: float, dt: float) -> None:
        lim = self.limits
        v = max(self._v[0], 1.0)
        lo, hi = v * math.sin(lim.gamma_min_rad), v * math.sin(lim.gamma_max_rad)
        command, command_rate = self._climb_command(p, vg)
        command = max(lo, min(hi, command))
        h, rate, accel = self._h
        if self.phase == Phase.FLARE:
            # The flare flies a sink rate: the height reference is the aircraft's own.
            h = p.height_m + self.runway.elevation_m
        # A second-order filter on ḣ* with the command's own rate fed forward: no lag on the
        # flare's exponential, which it must follow closely (faster in the flare).
        w = CLIMB_OMEGA_RPS
        if self.phase == Phase.FLARE:
            w = max(w, FLARE_OMEGA_TAU / self._flare[0])
        jerk_max = v * lim.pitch_accel_max_rps2
        accel_max = v * lim.pitch_rate_max_rps
        jerk = _clip(w * w * (command - rate) + 2.0 * w * (command_rate - accel), jerk_max)
        accel = _clip(accel + jerk * dt, accel_max)
        rate += accel * dt
        self._h = (h + rate * dt, rate, accel)

    def _step_speed(self, dt: float) -> None:
        target = self.v_td if self.phase == Phase.FLARE else self.v_app
        v, _ = self._v
        rate = _clip(SPEED_GAIN_PS * (target - v), ACCEL_MAX_MPS2)
        self._v = (v + rate * dt, rate)
