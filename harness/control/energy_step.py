"""The energy controller's tick compiled: :meth:`EnergyController.update
<harness.control.controller.EnergyController.update>` for the RCAM in one C call.

``_energy_step.c`` computes what the Python loops compute (``controller``, ``longitudinal``,
``lateral``, ``disturbance``, ``reserve`` and the RCAM's terms in ``rcam``), operation for
operation, on flat arrays: the model's constants, gains, limits and trim (``params``), and the
integrals, filters and observers (``state``, updated in place). The Python code stays the
reference; ``tests/control/test_energy_step.py`` holds the two together bit for bit.
"""

from array import array
from typing import Any

from harness.compiled import extension
from harness.control import rcam
from harness.control.gains import EnergyGains
from harness.control.longitudinal import (
    _PITCH_INTEGRAL_MAX_RADPS2,
    _TANH_ARG_MAX,
    PitchReference,
)
from harness.control.measure import Measurement
from harness.control.model import AircraftModel, Surfaces
from harness.smooth.flight import FlightSample
from harness.units import G_MPS2
from harness.world.limits import AircraftLimits

EXTENSION = "harness.control._energy_step"

MeasuredValues = tuple[
    float,
    float,
    float,
    float,
    float,
    float,
    float,
    float,
    float,
    float,
    float,
    float,
    float,
    float,
    float,
    float,
]
"""A measurement's values in the step's order: airspeed [m/s], α, β, φ, θ, ψ [rad], p, q, r
[rad/s], altitude [m], climb rate [m/s], density [kg/m³], the gusts' airspeed [m/s] and α
[rad], whether the air moves (1.0 or 0.0), the steady air's vertical velocity [m/s]."""


def _params(
    model: AircraftModel,
    limits: AircraftLimits,
    gains: EnergyGains,
    trim_alpha_rad: float,
    cl_trim: float,
    throttle_range: tuple[float, float],
) -> dict[str, float]:
    """The C step's parameters by name (its ``PARAM_NAMES``), as the Python code has them."""
    ix, iy, iz, ixz = model.inertia_axes_kgm2
    dx, dy, dz = rcam._CG_FROM_AC
    g = gains
    return {
        "G_MPS2": G_MPS2,
        "MASS_KG": model.mass_kg,
        "WING_AREA_M2": model.wing_area_m2,
        "IX": ix,
        "IY": iy,
        "IZ": iz,
        "IXZ": ixz,
        "ALPHA_L0_RAD": rcam.ALPHA_L0_RAD,
        "ALPHA_SWITCH_RAD": rcam.ALPHA_SWITCH_RAD,
        "N_LIFT": rcam.N_LIFT,
        "A3": rcam.A3,
        "A2": rcam.A2,
        "A1": rcam.A1,
        "A0": rcam.A0,
        "DEPS_DALPHA": rcam.DEPS_DALPHA,
        "ST_M2": rcam.ST_M2,
        "S_M2": rcam.S_M2,
        "LT_M": rcam.LT_M,
        "CBAR_M": rcam.CBAR_M,
        "TAIL_VOLUME": rcam._TAIL_VOLUME,
        "CMQ": rcam._CMQ,
        "CG_DX": dx,
        "CG_DY": dy,
        "CG_DZ": dz,
        "TAIL_LIFT": rcam._TAIL_LIFT,
        "THRUST_ARM_M": rcam._THRUST_ARM_M,
        "N_ENGINES": float(rcam.N_ENGINES),
        "THRUST_N_PER_KG_RAD": rcam.THRUST_N_PER_KG_RAD,
        "THRUST_PER_THROTTLE_N": rcam.N_ENGINES * rcam.MASS_KG * rcam.THRUST_N_PER_KG_RAD,
        "PITCH_ZETA": g.pitch_zeta_ps,
        "PITCH_KD": g.pitch_kd_ps,
        "PITCH_KI": g.pitch_ki_ps3,
        "THROTTLE_PITCH": g.throttle_pitch_mps2_per_rad,
        "THROTTLE_PITCH_RATE": g.throttle_pitch_rate_mps2_per_radps,
        "SPEED_KDS": g.speed_kds_ps,
        "GUST_SPEED_KDS": g.gust_speed_kds_ps,
        "SPEED_KI": g.speed_ki_ps2,
        "THRUST_FILTER_TAU": g.thrust_filter_tau_s,
        "GUST_THRUST_FILTER_TAU": g.gust_thrust_filter_tau_s,
        "IDLE_RESERVE": g.idle_reserve_fraction,
        "FULL_RESERVE": g.full_reserve_fraction,
        "RESERVE_PITCH_GAIN": g.reserve_pitch_gain,
        "PITCH_RATE_MARGIN": g.pitch_rate_margin_radps,
        "ALT_K1": g.altitude_k1_rad_per_m,
        "ALT_K2": g.altitude_k2_rad,
        "ALT_INTEGRAL_SCALE": g.altitude_integral_scale_per_m_s,
        "ALT_K3": g.altitude_k3_rad_per_mps,
        "ALT_K4": g.altitude_k4_mps2_per_m,
        "ROLL_KP": g.roll_kp_ps2,
        "ROLL_KD": g.roll_kd_ps,
        "HEADING_KP": g.heading_kp_ps2,
        "HEADING_KD": g.heading_kd_ps,
        "LATERAL_OBSERVER_TAU": g.lateral_observer_tau_s,
        "PITCH_OBSERVER_TAU": g.pitch_observer_tau_s,
        "ELEVATOR_MIN": limits.elevator_min_rad,
        "ELEVATOR_MAX": limits.elevator_max_rad,
        "AILERON_MAX": limits.aileron_max_rad,
        "RUDDER_MAX": limits.rudder_max_rad,
        "THROTTLE_LO": throttle_range[0],
        "THROTTLE_HI": throttle_range[1],
        "PITCH_RATE_MAX": limits.pitch_rate_max_rps,
        "TRIM_ALPHA": trim_alpha_rad,
        "CL_TRIM": cl_trim,
        "PITCH_INTEGRAL_MAX": _PITCH_INTEGRAL_MAX_RADPS2,
        "TANH_ARG_MAX": _TANH_ARG_MAX,
    }


class CompiledEnergyStep:
    """One aircraft's controller state and the compiled tick over it.

    Parameters
    ----------
    module : types.ModuleType
        The loaded extension.
    params : dict[str, float]
        Its parameters by name.
    last_elevator_rad : float
        The elevator of the tick before the first (the trim's) [rad].
    """

    __slots__ = ("_params", "_step", "state", "state_names")

    def __init__(self, module: object, params: dict[str, float], last_elevator_rad: float) -> None:
        names: tuple[str, ...] = module.PARAM_NAMES  # type: ignore[attr-defined]
        missing = set(names) ^ set(params)
        if missing:
            raise RuntimeError(f"compiled energy step: parameters differ: {sorted(missing)}")
        self._params = array("d", [params[n] for n in names])
        self.state_names: tuple[str, ...] = module.STATE_NAMES  # type: ignore[attr-defined]
        self.state = array("d", [0.0] * len(self.state_names))
        self.state[self.state_names.index("LAST_ELEVATOR")] = last_elevator_rad
        self._step = module.step  # type: ignore[attr-defined]

    def update(
        self, m: Measurement, ref: FlightSample, dt_s: float
    ) -> tuple[Surfaces, Surfaces, PitchReference]:
        """One control tick: the clipped surfaces, the demand and the pitch reference."""
        p, q, r = m.body_rates()
        values = (
            m.airspeed_mps, m.alpha_rad, m.beta_rad, m.roll_rad, m.pitch_rad, m.heading_rad,
            p, q, r, m.altitude_m, m.climb_rate_mps, m.density_kgm3, m.gust_airspeed_mps,
            m.gust_alpha_rad, 1.0 if m.air_moving else 0.0, m.steady_up_mps,
        )  # fmt: skip
        return self.update_values(values, ref, dt_s)

    def update_values(
        self, values: MeasuredValues, ref: FlightSample, dt_s: float
    ) -> tuple[Surfaces, Surfaces, PitchReference]:
        """:meth:`update` from the measurement's values (``ControllerSensors.measure_values``:
        no :class:`Measurement` built; its Euler rates are computed in the step)."""
        out = self._step(self._params, self.state, *values, *_reference_values(ref), dt_s)
        return (
            Surfaces(out[0], out[1], out[2], out[3]),
            Surfaces(out[4], out[5], out[6], out[7]),
            PitchReference(out[8], out[9], out[10]),
        )

    def output_values(
        self, values: MeasuredValues, ref: FlightSample, dt_s: float, layout: tuple[object, ...]
    ) -> Any:
        """:meth:`update_values`, the step making the controller's ``ControlOutput`` itself
        (``layout``: the :func:`~harness.values.compiled_layout` of ``ControlOutput``,
        ``Surfaces`` and ``PitchReference``)."""
        return self._step(self._params, self.state, *values, *_reference_values(ref), dt_s, layout)


def _reference_values(ref: FlightSample) -> tuple[float, ...]:
    """The reference sample's inputs of the step, in its order."""
    return (
        ref.pitch_rad,
        ref.pitch_rate_radps,
        ref.pitch_accel_radps2,
        ref.gamma_rad,
        ref.gamma_rate_radps,
        ref.gamma_accel_radps2,
        ref.roll_rad,
        ref.roll_rate_radps,
        ref.roll_accel_radps2,
        ref.heading_rad,
        ref.heading_rate_radps,
        ref.heading_accel_radps2,
        ref.airspeed_mps,
        ref.airspeed_rate_mps2,
        ref.altitude_m,
        ref.altitude_rate_mps,
    )


def compiled_energy_step(
    model: AircraftModel,
    limits: AircraftLimits,
    gains: EnergyGains,
    trim_alpha_rad: float,
    cl_trim: float,
    throttle_range: tuple[float, float],
    last_elevator_rad: float,
) -> CompiledEnergyStep | None:
    """The compiled tick for this controller, or None where the reference must fly: no
    extension (not built, stale, or ``HARNESS_PURE_PYTHON``), or a model other than the
    RCAM (the C step has the RCAM's terms only)."""
    module = extension(EXTENSION)
    if module is None or type(model) is not rcam.RcamModel:
        return None
    params = _params(model, limits, gains, trim_alpha_rad, cl_trim, throttle_range)
    return CompiledEnergyStep(module, params, last_elevator_rad)
