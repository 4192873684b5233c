"""A cascaded autopilot that holds heading, altitude and airspeed on any JSBSim aircraft.

Lateral: heading reference → bank command (coordinated-turn feed-forward plus heading
feedback) → aileron (bank and roll-rate feedback); rudder damps sideslip.
Longitudinal: altitude reference → vertical-speed → flight-path angle → pitch command →
elevator (pitch and pitch-rate feedback, gains scaled with dynamic pressure).
Speed: airspeed reference → throttle (PI around the trimmed throttle).
"""

import math
from array import array
from dataclasses import dataclass, field

from harness.compiled import extension
from harness.control.measure import plain_rates
from harness.geometry import wrap_2pi, wrap_pi
from harness.pilots.events import PilotTargets
from harness.pilots.reference import RampedReference
from harness.units import G_MPS2
from harness.world.aircraft import ControlCommand, TrimResult
from harness.world.state import AircraftState

_CLIMBING_MPS = 0.1  # [m/s] a start climbs or descends at least this fast
AUTOPILOT_STEP = "harness.pilots._autopilot_step"  # the compiled law (harness.compiled)


@dataclass(frozen=True)
class AutopilotGains:
    """Autopilot gains and limits; the defaults fly airliners, business jets and light aircraft.

    Attributes
    ----------
    heading_rate_gain_ps : float
        Extra turn rate per heading error [1/s].
    heading_integral_ps2 : float
        Extra turn rate per integrated heading error [1/s²] (trims out asymmetric thrust).
    bank_max_rad : float
        Bank-angle limit [rad].
    roll_rate_ref_radps : float
        Roll rate used to shape the start and end of turns [rad/s].
    bank_gain_per_rad, roll_rate_gain_per_radps : float
        Aileron per bank error [1/rad] and per roll rate [1/(rad/s)].
    bank_integral_per_rad_s : float
        Aileron per integrated bank error [1/(rad·s)].
    sideslip_gain_per_rad : float
        Rudder per sideslip [1/rad].
    yaw_rate_gain_per_radps : float
        Rudder per yaw-rate error (washed out by the turn rate) [1/(rad/s)].
    altitude_gain_ps : float
        Vertical-speed command per altitude error [1/s].
    altitude_integral_ps2 : float
        Vertical-speed command per integrated altitude error [1/s²].
    vertical_accel_mps2 : float
        Bound on the altitude reference's acceleration [m/s²].
    gamma_max_rad : float
        Flight-path-angle command limit [rad].
    pitch_gain_per_rad, pitch_rate_gain_per_radps, pitch_integral_per_rad_s : float
        Elevator per pitch error, per pitch rate, per integrated pitch error, at the trim
        dynamic pressure.
    speed_gain_per_mps, speed_integral_per_m : float
        Throttle per airspeed error [1/(m/s)] and per integrated error [1/m].
    speed_accel_mps2 : float
        Bound on the airspeed reference's acceleration rate [m/s²/s] (jerk).
    """

    heading_rate_gain_ps: float = 0.35
    heading_integral_ps2: float = 0.03
    bank_max_rad: float = math.radians(30.0)
    roll_rate_ref_radps: float = math.radians(1.5)
    bank_gain_per_rad: float = 3.0
    roll_rate_gain_per_radps: float = 1.0
    bank_integral_per_rad_s: float = 0.5
    sideslip_gain_per_rad: float = 2.0
    yaw_rate_gain_per_radps: float = 2.0
    altitude_gain_ps: float = 0.3
    altitude_integral_ps2: float = 0.003
    vertical_accel_mps2: float = 0.5
    gamma_max_rad: float = math.radians(8.0)
    pitch_gain_per_rad: float = 8.0
    # Pitch-rate damping: with 2.0 the RCAM below about 100 m/s true airspeed swung through
    # 12–17° of pitch after a 150 m climb, a 60° turn and the descent back (and departed at
    # its lowest speeds); with 4.0 through 4°, and the c172p, DHC6 and 737 fly as before.
    pitch_rate_gain_per_radps: float = 4.0
    pitch_integral_per_rad_s: float = 0.5
    speed_gain_per_mps: float = 0.08
    speed_integral_per_m: float = 0.01
    speed_accel_mps2: float = 0.5


@dataclass
class _Integrator:
    """A clamped integral term (anti-windup by clamping)."""

    value: float = 0.0
    limit: float = 1.0

    def add(self, x: float) -> float:
        self.value = _clip(self.value + x, self.limit)
        return self.value


def _clip(x: float, limit: float) -> float:
    """``max(-limit, min(limit, x))`` (NaN gives ``limit`` too), without the builtins' cost."""
    x = x if x < limit else limit
    return x if x > -limit else -limit


def _asin_clipped(x: float) -> float:
    """asin of ``x`` clipped to [−1, 1] [rad]."""
    return math.asin(_clip(x, 1.0))


@dataclass
class Autopilot:
    """Holds the references ``heading``, ``altitude`` and ``airspeed`` on one aircraft.

    Parameters
    ----------
    trim : TrimResult
        The aircraft's trim, the operating point of the loops.
    initial : AircraftState
        State at the start, which gives the first references.
    gains : AutopilotGains
        Gains and limits.
    """

    trim: TrimResult
    initial: AircraftState
    gains: AutopilotGains = field(default_factory=AutopilotGains)

    def __post_init__(self) -> None:
        s, g = self.initial, self.gains
        self.heading = RampedReference(
            s.heading_rad, s.heading_rad, math.radians(2.0), self._heading_accel(s), angular=True
        )
        # Started where the aircraft is: its altitude and, on a climb or descent
        # (``initial.flight_path_deg``; a trimmed level start's few mm/s are taken for
        # level), its vertical speed, so that a climb commanded at once goes on unbroken.
        vs = s.vertical_speed_mps if abs(s.vertical_speed_mps) >= _CLIMBING_MPS else 0.0
        self.altitude = RampedReference(
            s.alt_msl_m, s.alt_msl_m, 3.0, g.vertical_accel_mps2, rate=vs
        )
        self.airspeed = RampedReference(s.airspeed_mps, s.airspeed_mps, 0.5, g.speed_accel_mps2)
        self._qbar_trim = max(1.0, 0.5 * s.airspeed_mps**2)
        self._i_heading = _Integrator(limit=math.radians(0.5))
        self._i_bank = _Integrator(limit=0.3)
        self._i_alt = _Integrator(limit=5.0)
        self._i_pitch = _Integrator(limit=0.5)
        self._i_speed = _Integrator(limit=0.6)
        self._last_t: float | None = None
        self._external_heading = False
        self._external_altitude = False
        # The compiled law, where its extension is built (update_reference's arithmetic).
        module = extension(AUTOPILOT_STEP)
        self._law = module.law if module is not None else None
        self._law_params = array("d")
        if module is not None:
            values = self._law_values()
            if set(values) != set(module.PARAM_NAMES):
                raise RuntimeError("the compiled autopilot law's parameters differ")
            self._law_params.extend(values[n] for n in module.PARAM_NAMES)
        self._integrals = array("d", [0.0] * 5)  # heading, bank, altitude, pitch, speed

    def _law_values(self) -> dict[str, float]:
        """The compiled law's parameters (its ``PARAM_NAMES``), as the Python law has them."""
        g = self.gains
        return {
            "G_MPS2": G_MPS2,
            "QBAR_TRIM": self._qbar_trim,
            "TRIM_THROTTLE": self.trim.throttle_norm,
            "HEADING_RATE_GAIN": g.heading_rate_gain_ps,
            "HEADING_INTEGRAL": g.heading_integral_ps2,
            "BANK_MAX": g.bank_max_rad,
            "BANK_GAIN": g.bank_gain_per_rad,
            "ROLL_RATE_GAIN": g.roll_rate_gain_per_radps,
            "BANK_INTEGRAL": g.bank_integral_per_rad_s,
            "SIDESLIP_GAIN": g.sideslip_gain_per_rad,
            "YAW_RATE_GAIN": g.yaw_rate_gain_per_radps,
            "ALTITUDE_GAIN": g.altitude_gain_ps,
            "ALTITUDE_INTEGRAL": g.altitude_integral_ps2,
            "GAMMA_MAX": g.gamma_max_rad,
            "PITCH_GAIN": g.pitch_gain_per_rad,
            "PITCH_RATE_GAIN": g.pitch_rate_gain_per_radps,
            "PITCH_INTEGRAL": g.pitch_integral_per_rad_s,
            "SPEED_GAIN": g.speed_gain_per_mps,
            "SPEED_INTEGRAL": g.speed_integral_per_m,
            "LIMIT_HEADING": self._i_heading.limit,
            "LIMIT_BANK": self._i_bank.limit,
            "LIMIT_ALT": self._i_alt.limit,
            "LIMIT_PITCH": self._i_pitch.limit,
            "LIMIT_SPEED": self._i_speed.limit,
        }

    def integrals(self) -> tuple[float, float, float, float, float]:
        """The heading, bank, altitude, pitch and speed integrators' values now."""
        if self._law is not None:
            h, b, a, p, s = self._integrals
            return h, b, a, p, s
        i = (self._i_heading, self._i_bank, self._i_alt, self._i_pitch, self._i_speed)
        return i[0].value, i[1].value, i[2].value, i[3].value, i[4].value

    def _heading_accel(self, s: AircraftState) -> float:
        """Heading acceleration available from the reference roll rate [rad/s²]."""
        return G_MPS2 / max(s.airspeed_mps, 1.0) * self.gains.roll_rate_ref_radps

    # -- targets ---------------------------------------------------------------------------
    def set_heading(self, heading_rad: float, rate_radps: float, direction: int = 0) -> None:
        """Turn to a heading [rad] at a rate [rad/s]; direction +1 right, −1 left, 0 nearest."""
        self.heading.target = wrap_2pi(heading_rad)
        self.heading.rate_max = rate_radps
        self.heading.direction = direction

    def follow_heading(self, heading_rad: float, rate_radps: float, target_rad: float) -> None:
        """Track an outside heading reference (e.g. a flatness reference) from now on.

        Parameters
        ----------
        heading_rad, rate_radps : float
            The reference ψ* [rad] and ψ̇* [rad/s] at the state's time of the next update.
        target_rad : float
            Where the reference ends [rad] (reported as the target).
        """
        self._external_heading = True
        self.heading.value = wrap_2pi(heading_rad)
        self.heading.rate = rate_radps
        self.heading.target = wrap_2pi(target_rad)

    def follow_altitude(self, altitude_m: float, rate_mps: float, target_m: float) -> None:
        """Track an outside altitude reference h* [m] with its rate ḣ* [m/s] from now on;
        ``target_m`` is where it ends [m]."""
        self._external_altitude = True
        self.altitude.value = altitude_m
        self.altitude.rate = rate_mps
        self.altitude.target = target_m

    def set_altitude(self, altitude_m: float, rate_mps: float) -> None:
        """Climb or descend to an altitude MSL [m] at a vertical speed [m/s]."""
        self.altitude.target = altitude_m
        self.altitude.rate_max = rate_mps

    def set_airspeed(self, airspeed_mps: float, accel_mps2: float) -> None:
        """Change to a true airspeed [m/s] with an acceleration [m/s²]."""
        self.airspeed.target = airspeed_mps
        self.airspeed.rate_max = accel_mps2

    def targets(self, heading_steady: bool | None = None) -> PilotTargets:
        """Targets and references now; ``heading_steady`` overrides the heading reference's
        own notion of being settled (for an outside reference)."""
        return PilotTargets(
            heading_target_rad=self.heading.target,
            heading_ref_rad=self.heading.value,
            altitude_target_m=self.altitude.target,
            altitude_ref_m=self.altitude.value,
            airspeed_target_mps=self.airspeed.target,
            airspeed_ref_mps=self.airspeed.value,
            heading_steady=self.heading.settled if heading_steady is None else heading_steady,
            altitude_steady=self.altitude.settled,
            airspeed_steady=self.airspeed.settled,
        )

    # -- loop -------------------------------------------------------------------------------
    def _advance(self, s: AircraftState) -> float:
        """Advance the references to the state's time; returns the time step [s]."""
        dt = 0.0 if self._last_t is None else s.t_s - self._last_t
        self._last_t = s.t_s
        if dt > 0.0:
            if not self._external_heading:
                self.heading.accel_max = self._heading_accel(s)
                self.heading.advance(dt)
            if not self._external_altitude:
                self.altitude.advance(dt)
            self.airspeed.advance(dt)
        return dt

    def update(self, s: AircraftState) -> ControlCommand:
        """Advance the references to the state's time and compute the controls (the
        compiled law where it is built: :meth:`update_reference`'s arithmetic)."""
        law = self._law
        if law is None:
            return self.update_reference(s)
        dt = self._advance(s)
        p, q, r = plain_rates(s.rates_radps)
        h, a, v = self.heading, self.altitude, self.airspeed
        aileron, elevator, rudder, throttle = law(
            self._law_params,
            self._integrals,
            h.value,
            h.rate,
            a.value,
            a.rate,
            v.value,
            s.heading_rad,
            s.roll_rad,
            s.pitch_rad,
            p,
            q,
            r,
            s.beta_rad,
            s.alt_msl_m,
            s.vertical_speed_mps,
            s.airspeed_mps,
            dt,
        )
        return ControlCommand(
            aileron_norm=aileron,
            elevator_norm=elevator,
            rudder_norm=rudder,
            throttle_norm=throttle,
        )

    def update_reference(self, s: AircraftState) -> ControlCommand:
        """:meth:`update` in Python, the reference the compiled law is held to."""
        dt = self._advance(s)
        g = self.gains
        v = 1.0 if s.airspeed_mps < 1.0 else s.airspeed_mps  # max(V, 1)
        qbar = 0.5 * v * v
        qbar_scale = self._qbar_trim / (qbar if qbar > 1.0 else 1.0)

        # Lateral: coordinated-turn feed-forward on the reference turn rate.
        heading_err = wrap_pi(self.heading.value - s.heading_rad)
        i_heading = self._i_heading.add(g.heading_integral_ps2 * heading_err * dt)
        turn_rate = self.heading.rate + g.heading_rate_gain_ps * heading_err + i_heading
        bank_cmd = math.atan(v * turn_rate / G_MPS2)
        bank_cmd = _clip(bank_cmd, g.bank_max_rad)
        p, q, r = plain_rates(s.rates_radps)
        bank_err = bank_cmd - s.roll_rad
        i_bank = self._i_bank.add(g.bank_integral_per_rad_s * bank_err * dt)
        aileron = qbar_scale * (g.bank_gain_per_rad * bank_err - g.roll_rate_gain_per_radps * p)
        aileron += i_bank
        # Body yaw rate of a coordinated turn: r = ψ̇ cos θ cos φ.
        r_turn = (G_MPS2 / v) * math.sin(s.roll_rad) * math.cos(s.pitch_rad)
        # JSBSim: positive rudder command yaws the nose left.
        rudder = qbar_scale * (
            g.yaw_rate_gain_per_radps * (r - r_turn) - g.sideslip_gain_per_rad * s.beta_rad
        )

        # Longitudinal: altitude → vertical speed → flight-path angle → pitch → elevator.
        alt_err = self.altitude.value - s.alt_msl_m
        i_alt = self._i_alt.add(g.altitude_integral_ps2 * alt_err * dt)
        vz_cmd = self.altitude.rate + g.altitude_gain_ps * alt_err + i_alt
        gamma_cmd = _clip(_asin_clipped(vz_cmd / v), g.gamma_max_rad)
        # Flight-path-angle hold: the pitch loop closes on γ, so a turn's extra lift
        # demand (a falling γ) is met without a load-factor model of the aircraft.
        gamma = _asin_clipped(s.vertical_speed_mps / v)
        gamma_err = gamma_cmd - gamma
        i_pitch = self._i_pitch.add(g.pitch_integral_per_rad_s * gamma_err * dt)
        # JSBSim: positive elevator command is trailing edge down, i.e. nose down.
        # Body pitch rate of a level turn, q = ψ̇ sin φ cos θ, is not damped.
        q_turn = (G_MPS2 / v) * math.sin(s.roll_rad) * math.tan(s.roll_rad)
        elevator = (
            -qbar_scale
            * (g.pitch_gain_per_rad * gamma_err - g.pitch_rate_gain_per_radps * (q - q_turn))
            - i_pitch
        )

        # Speed: throttle PI around the trim setting, integrating only while unsaturated.
        speed_err = self.airspeed.value - s.airspeed_mps
        base = self.trim.throttle_norm + g.speed_gain_per_mps * speed_err
        pushing_limit = (base + self._i_speed.value >= 1.0 and speed_err > 0.0) or (
            base + self._i_speed.value <= 0.0 and speed_err < 0.0
        )
        if not pushing_limit:
            self._i_speed.add(g.speed_integral_per_m * speed_err * dt)
        throttle = base + self._i_speed.value

        return ControlCommand(
            aileron_norm=aileron,
            elevator_norm=elevator,
            rudder_norm=rudder,
            throttle_norm=throttle,
        )
