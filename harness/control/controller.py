"""The energy-based controller (Figs. 5.5 and 6.10): lateral, inner, energy and outer loops.

One :meth:`EnergyController.update` per control tick, in this order: the pitch reference
(from a pitch schedule, or from the altitude's flight path), the lateral law (eq. 80), the
throttle (eqs. 54, 57, 62), the elevator (eqs. 53, 61, with the chosen throttle's moment),
then every command clipped to the aircraft's limits.
"""

import math
from dataclasses import dataclass, fields

from harness.control.disturbance import AccelerationObserver
from harness.control.energy_step import MeasuredValues, compiled_energy_step
from harness.control.gains import EnergyGains
from harness.control.lateral import lateral_law
from harness.control.longitudinal import (
    AltitudeReference,
    LongitudinalLoops,
    PitchReference,
)
from harness.control.measure import Measurement
from harness.control.model import AircraftModel, Surfaces
from harness.smooth.flight import FlightSample
from harness.units import G_MPS2
from harness.values import compiled_layout, fast_init
from harness.world.aircraft import ControlCommand
from harness.world.limits import AircraftLimits


def _clip(x: float, lo: float, hi: float) -> float:
    """``min(hi, max(lo, x))`` (NaN gives ``lo`` too), without the builtins' cost."""
    x = x if x > lo else lo
    return x if x < hi else hi


@dataclass(frozen=True)
class TrimPoint:
    """The straight-and-level trim the aircraft started from.

    Attributes
    ----------
    airspeed_mps : float
        Trim airspeed [m/s].
    density_kgm3 : float
        Air density at the trim [kg/m³].
    alpha_rad, pitch_rad : float
        Trim angle of attack and pitch [rad].
    surfaces : Surfaces
        Trim surfaces and throttle (model conventions).
    command_trim_norm : tuple[float, float, float]
        JSBSim's pitch, roll and yaw trim commands (``fcs/*-trim-cmd-norm``), which the
        normalised commands are added to.
    """

    airspeed_mps: float
    density_kgm3: float
    alpha_rad: float
    pitch_rad: float
    surfaces: Surfaces
    command_trim_norm: tuple[float, float, float]


@fast_init
@dataclass(frozen=True)
class ControlOutput:
    """One tick's result.

    Attributes
    ----------
    surfaces : Surfaces
        Commands clipped to the limits.
    demand : Surfaces
        Commands before clipping (saturation shows as a difference).
    pitch : PitchReference
        The pitch reference the inner loop tracked.
    """

    surfaces: Surfaces
    demand: Surfaces
    pitch: PitchReference


def _layout(cls: type) -> tuple[type, tuple[object, ...]]:
    return compiled_layout(cls, tuple(f.name for f in fields(cls)))


# What the compiled tick needs to make its ControlOutput itself (harness.values).
_OUTPUT_LAYOUT = (_layout(ControlOutput), _layout(Surfaces), _layout(PitchReference))


class EnergyController:
    """Tracks a :class:`~harness.smooth.flight.FlightReference` sample by sample.

    Parameters
    ----------
    model : AircraftModel
        The aircraft's model description.
    limits : AircraftLimits
        Surface and throttle limits (``load_limits``).
    gains : EnergyGains
        Gains.
    trim : TrimPoint
        The initial trim.
    compiled : bool
        Fly the compiled tick (:mod:`harness.control.energy_step`) where there is one for the
        model (the RCAM) and its extension is built; False flies this module's Python, the
        reference, always. Both give the same bits.
    """

    def __init__(
        self,
        model: AircraftModel,
        limits: AircraftLimits,
        gains: EnergyGains,
        trim: TrimPoint,
        compiled: bool = True,
    ) -> None:
        self.model = model
        self.limits = limits
        self.gains = gains
        self.trim = trim
        self.throttle_range = model.throttle_range(limits)
        self.loops = LongitudinalLoops(
            model,
            gains,
            (limits.elevator_min_rad, limits.elevator_max_rad),
            self.throttle_range,
            limits.pitch_rate_max_rps,
        )
        self.last = trim.surfaces
        self.observer = AccelerationObserver(gains.lateral_observer_tau_s)
        qs = 0.5 * trim.density_kgm3 * trim.airspeed_mps**2 * model.wing_area_m2
        self._cl_trim = model.mass_kg * G_MPS2 / qs
        self.compiled = (
            compiled_energy_step(
                model,
                limits,
                gains,
                trim.alpha_rad,
                self._cl_trim,
                self.throttle_range,
                trim.surfaces.elevator_rad,
            )
            if compiled
            else None
        )

    def pitch_reference(self, m: Measurement, ref: FlightSample) -> PitchReference:
        """θ_d from the pitch schedule, or from the altitude's flight path (flatness).

        With the altitude h* as flat output, γ* = asin(ḣ*/V) and the lift must bend the path:
        L cos φ = m(g cos γ* + V γ̇*), so C_L* = m(g cos γ* + V γ̇*)/(cos φ*·½ρV*²S) and,
        linearised about the trim, α* = α_trim + (C_L* − C_L,trim)/C_Lα, α̇* ≈
        m V γ̈*/(cos φ*·½ρV*²S·C_Lα). In a bank γ ≈ θ − α cos φ (the small-angle form of
        sin γ = sin θ cos α − cos φ sin α cos θ), so θ* = γ* + α* cos φ*.
        """
        if not math.isnan(ref.pitch_rad):
            return PitchReference(ref.pitch_rad, ref.pitch_rate_radps, ref.pitch_accel_radps2)
        gamma = 0.0 if math.isnan(ref.gamma_rad) else ref.gamma_rad
        gamma_rate = 0.0 if math.isnan(ref.gamma_rate_radps) else ref.gamma_rate_radps
        gamma_accel = 0.0 if math.isnan(ref.gamma_accel_radps2) else ref.gamma_accel_radps2
        cos_roll = max(math.cos(ref.roll_rad), 0.3)
        v = ref.airspeed_mps
        qs = 0.5 * m.density_kgm3 * v**2 * self.model.wing_area_m2 * cos_roll
        mass = self.model.mass_kg
        slope = self.model.lift_slope_per_rad(m.condition())
        cl = mass * (G_MPS2 * math.cos(gamma) + v * gamma_rate) / qs
        alpha = self.trim.alpha_rad + (cl - self._cl_trim) / slope
        alpha_rate = mass * v * gamma_accel / (qs * slope)
        return PitchReference(
            gamma + alpha * cos_roll, gamma_rate + alpha_rate * cos_roll, gamma_accel
        )

    def update(self, m: Measurement, ref: FlightSample, dt_s: float) -> ControlOutput:
        """The commands for one control tick.

        Parameters
        ----------
        m : Measurement
            What the controller sees.
        ref : FlightSample
            The reference now.
        dt_s : float
            Time since the previous tick [s] (for the integrals).
        """
        if self.compiled is not None:
            surfaces, demand, pitch = self.compiled.update(m, ref, dt_s)
            self.last = surfaces
            return ControlOutput(surfaces, demand, pitch)
        return self.update_reference(m, ref, dt_s)

    def update_values(
        self, values: MeasuredValues, ref: FlightSample, dt_s: float
    ) -> ControlOutput:
        """:meth:`update` from a measurement's values, on the compiled tick only (no
        :class:`Measurement` built: ``ControllerSensors.measure_values``).

        Raises
        ------
        RuntimeError
            There is no compiled tick (``compiled`` is None): use :meth:`update`.
        """
        if self.compiled is None:
            raise RuntimeError("update_values needs the compiled tick; use update()")
        out = self.compiled.output_values(values, ref, dt_s, _OUTPUT_LAYOUT)
        self.last = out.surfaces
        return out

    def update_reference(self, m: Measurement, ref: FlightSample, dt_s: float) -> ControlOutput:
        """:meth:`update` in Python, the reference the compiled tick is held to."""
        lim = self.limits
        pitch = self.pitch_reference(m, ref)
        altitude = None
        if not math.isnan(ref.altitude_m):
            altitude = AltitudeReference(ref.altitude_m, ref.altitude_rate_mps)
        pitch_terms, lateral_terms = self.model.moment_terms(m.condition())
        p, _, r = m.body_rates()
        disturbance = self.observer.observe(p, r, dt_s)
        lat = lateral_law(
            self.model, m, ref, pitch.pitch_accel_radps2, self.gains, lateral_terms, disturbance
        )
        lon = self.loops.throttle(
            m,
            pitch,
            altitude,
            ref.airspeed_mps,
            ref.airspeed_rate_mps2,
            self.last.elevator_rad,
            dt_s,
        )
        lo, hi = self.throttle_range
        throttle = _clip(lon.throttle, lo, hi)
        elevator = self.loops.elevator(
            m, pitch, altitude, throttle, lat.yaw_accel_radps2, pitch_terms, dt_s
        )
        demand = Surfaces(elevator, lat.aileron_rad, lat.rudder_rad, lon.throttle)
        surfaces = Surfaces(
            _clip(elevator, lim.elevator_min_rad, lim.elevator_max_rad),
            _clip(lat.aileron_rad, -lim.aileron_max_rad, lim.aileron_max_rad),
            _clip(lat.rudder_rad, -lim.rudder_max_rad, lim.rudder_max_rad),
            throttle,
        )
        self.observer.asked(
            p,
            r,
            lat.roll_accel_radps2 - disturbance[0],
            lat.yaw_accel_radps2 - disturbance[1],
            saturated=surfaces.aileron_rad != lat.aileron_rad
            or surfaces.rudder_rad != lat.rudder_rad,
        )
        self.last = surfaces
        return ControlOutput(surfaces, demand, pitch)

    def command(self, s: Surfaces) -> ControlCommand:
        """Surfaces as JSBSim's normalised commands, net of the trim commands.

        The elevator map has two slopes (RCAM: −1 → −25°, +1 → +10°): a deflection is divided
        by the limit on its side; aileron and rudder are symmetric; the throttle goes through
        the model's map (RCAM: 0 → 0.5°, 1 → 10°).
        """
        lim = self.limits
        pitch_trim, roll_trim, yaw_trim = self.trim.command_trim_norm
        if s.elevator_rad >= 0.0:
            elevator = s.elevator_rad / lim.elevator_max_rad
        else:
            elevator = -s.elevator_rad / lim.elevator_min_rad
        aileron = self.model.aileron_sign * s.aileron_rad / lim.aileron_max_rad
        return ControlCommand(
            aileron_norm=aileron - roll_trim,
            elevator_norm=elevator - pitch_trim,
            rudder_norm=s.rudder_rad / lim.rudder_max_rad - yaw_trim,
            throttle_norm=self.model.throttle_to_norm(s.throttle),
        )
