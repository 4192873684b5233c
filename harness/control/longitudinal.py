"""Longitudinal loops: pitch inner loop (52)–(54), energy loop (57), altitude outer loop (61)–(62).

Eq. (5) is I_y θ̈ + ∂F/∂θ̇ = M_θ,δe δe + M_θ,δth δth. Written from the rigid body: with
θ̇ = q cos φ − r sin φ, θ̈ = q̇ cos φ − ṙ sin φ − (q sin φ + r cos φ) φ̇, and Euler's pitch row
I_y q̇ + (I_x − I_z) p r + I_xz (p² − r²) = M₀ + M_θ,δe δe + M_θ,δth δth, where M₀ is the
model's aerodynamic moment about the CG at δe = 0 (−∂F/∂θ̇ of eq. 9, evaluated at the
measured α, q, V and density rather than multiplied out at ρ = 1.225 kg/m³).

Eq. (53) asks for θ̈ = θ̈_d − (ζ + K_d/I_y)(θ̇ − θ̇_d) − (K_d/I_y) ζ (θ − θ_d), which makes
Υ_i = I_y ė_i + K_d e_i = 0 (eq. 52): e_i decays at K_d/I_y and θ − θ_d at ζ. The thesis's
"− M_θ,δth_i" inside eq. (53)'s bracket is a moment where M_θ,δth·δth belongs; it is the
moment of the whole throttle here (inner, energy and outer parts), not of δth_i alone.

The energy loop, eq. (57), is the thrust that makes V̇ = V̇_d − K_ds(V − V_d) along the flight
path: T cos α = D_r + m g sin γ + m(V̇_d − K_ds (V − V_d)); the thesis's 1/(19.62 cos α)
is the RCAM's 1/(2g cos α) with δth per engine, here the aircraft's own thrust model.

In gusts both the speed error and the drag of eq. (57) are taken at the airspeed the
aircraft would have in the low-passed air mass (``harness.control.gust``): the same loop in
calm air or a steady wind, and one that leaves each gust's airspeed and drag to pass.

Near the throttle's stops the elevator takes what the engines cannot (a thrust reserve), and
the outer loop's pitch command moves within the pitch-rate limit (``harness.control.reserve``).

The outer loop, eq. (61), adds to the elevator K1(z − z_d) + K2 tanh(0.1∫(z − z_d)) +
K3(ż − ż_d) with K_j = −(K_d ζ / M_θ,δe)·k_j: the steady pitch change it makes is then
−k_j × (error) whatever the aircraft, so k_j are pitch per metre. Eq. (62)'s K4(z − z_d) is a
specific force k4(z − z_d) added to the energy loop's.
"""

import math
from dataclasses import dataclass, replace

from harness.control.disturbance import AccelerationObserver
from harness.control.gains import EnergyGains
from harness.control.measure import Measurement
from harness.control.model import AircraftModel, PitchTerms
from harness.control.reserve import protected_rate_radps, reserve_surplus_mps2
from harness.units import G_MPS2
from harness.values import fast_init

_PITCH_INTEGRAL_MAX_RADPS2 = 0.05  # [rad/s²] the pitch integral's largest pitch acceleration
_TANH_ARG_MAX = 3.0  # |0.1∫e| is held below this (tanh(3) = 0.995): anti-windup


@fast_init
@dataclass(frozen=True)
class PitchReference:
    """The pitch the inner loop tracks.

    Attributes
    ----------
    pitch_rad, pitch_rate_radps, pitch_accel_radps2 : float
        θ_d, θ̇_d, θ̈_d.
    """

    pitch_rad: float
    pitch_rate_radps: float
    pitch_accel_radps2: float


@fast_init
@dataclass(frozen=True)
class AltitudeReference:
    """The outer loop's reference (eq. 61).

    Attributes
    ----------
    altitude_m : float
        z_d [m].
    climb_rate_mps : float
        ż_d [m/s].
    """

    altitude_m: float
    climb_rate_mps: float


@fast_init
@dataclass(frozen=True)
class LongitudinalOutput:
    """What the longitudinal loops ask for (unclipped) and why.

    Attributes
    ----------
    elevator_rad : float
        δe_i + δe_out [rad].
    throttle : float
        δth_i + δth_s + δth_out, model unit.
    thrust_n : float
        The thrust asked for [N].
    """

    elevator_rad: float
    throttle: float
    thrust_n: float


class LongitudinalLoops:
    """The inner, energy and outer loops with their integral states.

    Parameters
    ----------
    model : AircraftModel
        The aircraft's model description.
    gains : EnergyGains
        Gains.
    elevator_range_rad : tuple[float, float]
        Elevator limits [rad].
    throttle_range : tuple[float, float]
        Throttle limits, model unit.
    pitch_rate_max_radps : float
        The aircraft's pitch-rate limit, for the pitch-rate protection
        (``harness.control.reserve``) [rad/s]; ``math.inf`` gives none.
    """

    def __init__(
        self,
        model: AircraftModel,
        gains: EnergyGains,
        elevator_range_rad: tuple[float, float],
        throttle_range: tuple[float, float],
        pitch_rate_max_radps: float = math.inf,
    ) -> None:
        self.model = model
        self.gains = gains
        self.elevator_range = elevator_range_rad
        self.throttle_range = throttle_range
        self.speed_integral_m = 0.0
        self.altitude_integral_m_s = 0.0
        self.pitch_integral_rad_s = 0.0
        self.accel_filtered_mps2: float | None = None
        self.pitch_observer = AccelerationObserver(gains.pitch_observer_tau_s)
        self.load_filtered_mps2: float | None = None
        self.reserve_surplus_mps2 = 0.0
        self.pitch_rate_max_radps = pitch_rate_max_radps

    def throttle(
        self,
        m: Measurement,
        pitch: PitchReference,
        altitude: AltitudeReference | None,
        airspeed_mps: float,
        airspeed_rate_mps2: float,
        elevator_rad: float,
        dt_s: float,
    ) -> LongitudinalOutput:
        """Eqs. (54), (57), (62): the thrust and throttle (elevator filled in later)."""
        g, model = self.gains, self.model
        cond = m.condition()
        # The speed error against the airspeed in the low-passed air mass (gust rejection,
        # EnergyGains.speed_gust_tau_s); the thesis's V − V_d in calm air or a steady wind.
        e_v = m.airspeed_mps - m.gust_airspeed_mps - airspeed_mps
        _, pitch_rate, _ = m.euler_rates()
        # ... and the drag it would have there: the gust's drag passes within seconds, and
        # the engines answering it only took the throttle to its stop.
        steady = cond
        if m.air_moving:
            steady = replace(
                cond,
                airspeed_mps=m.airspeed_mps - m.gust_airspeed_mps,
                alpha_rad=m.alpha_rad - m.gust_alpha_rad,
            )
        # The disturbance terms of eq. (57), drag and weight along the path ...
        # (the path's angle through that air too: sin γ = (ż − w̄_up)/V in moving air)
        load = model.drag_n(steady, elevator_rad) / model.mass_kg + G_MPS2 * m.steady_air_sin_gamma
        if g.gust_thrust_filter_tau_s > 0.0 and m.air_moving:
            # ... low-passed in moving air (EnergyGains.gust_thrust_filter_tau_s): what the
            # gust split leaves of each gust's drag and climb passes within seconds. Only
            # these feed-forward terms: a lag in the feedback terms below cost the
            # chapter 5 descents more time at the idle stop.
            prev = load if self.load_filtered_mps2 is None else self.load_filtered_mps2
            load = prev + dt_s / (g.gust_thrust_filter_tau_s + dt_s) * (load - prev)
            self.load_filtered_mps2 = load
        accel = (
            load
            + airspeed_rate_mps2
            - (g.gust_speed_kds_ps if m.air_moving else g.speed_kds_ps) * e_v
            - g.speed_ki_ps2 * self.speed_integral_m
        )  # eq. (57)
        accel += -g.throttle_pitch_mps2_per_rad * (m.pitch_rad - pitch.pitch_rad) - (
            g.throttle_pitch_rate_mps2_per_radps * (pitch_rate - pitch.pitch_rate_radps)
        )  # eq. (54)
        alt_term = 0.0
        if altitude is not None:
            alt_term = g.altitude_k4_mps2_per_m * (m.altitude_m - altitude.altitude_m)
            accel += alt_term  # eq. (62)
        if g.thrust_filter_tau_s > 0.0:
            # The robustness term against gusts: the engines cannot follow the drag and
            # airspeed of each gust (turbulence moves them within seconds), so the thrust
            # demand is low-passed; the mean energy balance is untouched.
            prev = accel if self.accel_filtered_mps2 is None else self.accel_filtered_mps2
            accel = prev + dt_s / (g.thrust_filter_tau_s + dt_s) * (accel - prev)
            self.accel_filtered_mps2 = accel
        cos_alpha = max(math.cos(m.alpha_rad), 0.2)
        thrust = model.mass_kg * accel / cos_alpha
        throttle = model.throttle_for_thrust(thrust, cond)
        lo, hi = self.throttle_range
        self.reserve_surplus_mps2 = 0.0
        idle_band = full_band = 0.0
        fractions = (g.idle_reserve_fraction, g.full_reserve_fraction)
        if altitude is not None and max(fractions) > 0.0:
            # The thrust reserve (harness.control.reserve): what the engines will not shed or
            # add near a stop, for the elevator to trade (eq. 61's pitch command).
            k = cos_alpha / model.mass_kg
            idle_band, full_band = (f * (hi - lo) for f in fractions)
            # Eq. (62)'s altitude term moves the thrust only up to the reserve's edge.
            base = accel - alt_term
            if idle_band > 0.0 and alt_term < 0.0:
                edge = model.thrust_n(lo + idle_band, cond) * k
                if accel < edge:
                    accel = base + min(0.0, max(alt_term, edge - base))
            if full_band > 0.0 and alt_term > 0.0:
                edge = model.thrust_n(hi - full_band, cond) * k
                if accel > edge:
                    accel = base + max(0.0, min(alt_term, edge - base))
            thrust = model.mass_kg * accel / cos_alpha
            throttle = model.throttle_for_thrust(thrust, cond)
            self.reserve_surplus_mps2 = reserve_surplus_mps2(
                throttle,
                accel,
                self.throttle_range,
                fractions,
                lambda th: model.thrust_n(th, cond) * k,
            )
        # Anti-windup: the speed integral only moves when the throttle can follow it (inside
        # the reserve, when the elevator trades the energy).
        lo, hi = lo + idle_band, hi - full_band
        if (lo < throttle < hi) or (throttle >= hi and e_v > 0) or (throttle <= lo and e_v < 0):
            self.speed_integral_m += e_v * dt_s
        return LongitudinalOutput(math.nan, throttle, thrust)

    def _protect(
        self, pitch: PitchReference, e: float, c: float, cp: float, iy: float, terms: PitchTerms
    ) -> float:
        """The elevator [rad] that holds eq. (53)'s pitch-rate target within the limit less
        ``pitch_rate_margin_radps`` (``harness.control.reserve``), with the outer loop's
        command ``c`` [rad] counted in the pitch error ``e`` [rad]; 0 inside it."""
        g = self.gains
        target = pitch.pitch_rate_radps - g.pitch_zeta_ps * (e + c)
        held = protected_rate_radps(target, self.pitch_rate_max_radps, g.pitch_rate_margin_radps)
        if held == target:
            return 0.0
        return iy * g.pitch_kd_ps * (held - target) / cp / terms.elevator_nm_per_rad

    def _asked_pitch(self, q: float, q_dot: float, elevator: float) -> None:
        lo, hi = self.elevator_range
        self.pitch_observer.asked(q, 0.0, q_dot, 0.0, saturated=not lo < elevator < hi)

    def elevator(
        self,
        m: Measurement,
        pitch: PitchReference,
        altitude: AltitudeReference | None,
        throttle: float,
        yaw_accel_radps2: float,
        terms: PitchTerms,
        dt_s: float,
    ) -> float:
        """Eqs. (53) and (61): the elevator for the pitch reference and the altitude error [rad]."""
        g, model = self.gains, self.model
        cond = m.condition()
        roll_rate, pitch_rate, _ = m.euler_rates()
        p, q, r = m.body_rates()
        kd, zeta = g.pitch_kd_ps, g.pitch_zeta_ps
        e, e_rate = m.pitch_rad - pitch.pitch_rad, pitch_rate - pitch.pitch_rate_radps
        theta_acc = pitch.pitch_accel_radps2 - (zeta + kd) * e_rate - kd * zeta * e  # eq. (53)
        if g.pitch_ki_ps3 > 0.0 and altitude is None:
            # The robustness term: the model's error integrated out, bounded so that a long
            # saturation cannot wind it up. With an altitude loop, its own integral (eq. 61)
            # takes the steady error out, and a second one in series cost the altitude hold
            # ten times its calm error (0.1 → 1 m RMS in ch4 and ch5_altitude_tracking).
            self.pitch_integral_rad_s += e * dt_s
            bound = _PITCH_INTEGRAL_MAX_RADPS2 / g.pitch_ki_ps3
            self.pitch_integral_rad_s = max(-bound, min(bound, self.pitch_integral_rad_s))
            theta_acc -= g.pitch_ki_ps3 * self.pitch_integral_rad_s
        sp, cp = math.sin(m.roll_rad), max(math.cos(m.roll_rad), 0.2)
        q_dot = (
            theta_acc + yaw_accel_radps2 * sp + (q * sp + r * math.cos(m.roll_rad)) * roll_rate
        ) / cp
        ix, iy, iz, ixz = model.inertia_axes_kgm2
        d_q = self.pitch_observer.observe(q, 0.0, dt_s)[0]
        q_dot -= d_q  # the pitch observer (harness.control.disturbance)
        moment = iy * q_dot + (ix - iz) * p * r + ixz * (p * p - r * r)
        thrust_moment = terms.thrust_arm_m * model.thrust_n(throttle, cond)
        elevator = (moment - terms.moment0_nm - thrust_moment) / terms.elevator_nm_per_rad
        if altitude is None:
            elevator += self._protect(pitch, e, 0.0, cp, iy, terms)
            self._asked_pitch(q, q_dot, elevator)
            return elevator
        e_z = m.altitude_m - altitude.altitude_m
        e_zdot = m.climb_rate_mps - altitude.climb_rate_mps
        s = g.altitude_integral_scale_per_m_s
        pitch_cmd = (
            g.altitude_k1_rad_per_m * e_z
            + g.altitude_k2_rad * math.tanh(s * self.altitude_integral_m_s)
            + g.altitude_k3_rad_per_mps * e_zdot
        )
        # The thrust reserve's trade (harness.control.reserve): the steady pitch change is
        # −pitch_cmd, so the surplus s raises the path by k s / g.
        pitch_cmd -= g.reserve_pitch_gain * self.reserve_surplus_mps2 / G_MPS2
        scale = -iy * kd * zeta / terms.elevator_nm_per_rad  # K_j = scale · k_j, eq. (61)
        elevator += scale * pitch_cmd
        elevator += self._protect(pitch, e, pitch_cmd, cp, iy, terms)
        self._asked_pitch(q, q_dot + scale * pitch_cmd * terms.elevator_nm_per_rad / iy, elevator)
        lo, hi = self.elevator_range
        # Anti-windup: integrate only while the elevator can act on it, and keep tanh unsaturated.
        pushes_up = scale * e_z > 0.0
        if (
            (lo < elevator < hi)
            or (elevator >= hi and not pushes_up)
            or (elevator <= lo and pushes_up)
        ):
            self.altitude_integral_m_s += e_z * dt_s
        limit = _TANH_ARG_MAX / s if s > 0 else math.inf
        self.altitude_integral_m_s = max(-limit, min(limit, self.altitude_integral_m_s))
        return elevator
