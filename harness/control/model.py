"""What the energy-based controller knows of an aircraft: a typed model description.

Each description computes, from the aircraft's own published constants (never from numbers
multiplied out in the thesis), the terms of the Euler–Lagrange forms of chapter 3: the
moments about the centre of gravity at zero surface deflection, the surfaces' control powers
(the matrices M_X,u and M_L,u of eqs. 1–10), the drag D_r of eq. (57) and the thrust model.
Every aircraft's forces and moments are affine in each control surface, so the control
powers are exact differences of the model at δ = 1 rad and δ = 0.
"""

import math
from abc import ABC, abstractmethod
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from numpy.typing import NDArray

from harness.smooth.limits import PitchAuthority
from harness.values import fast_init
from harness.world.limits import AircraftLimits
from harness.world.state import AircraftState

Vec = NDArray[np.float64]
Vec3 = tuple[float, float, float]

ISA_RHO0_KGM3 = 1.225  # [kg/m³] sea-level density of the standard atmosphere
ISA_T0_K = 288.15  # [K]
ISA_LAPSE_KPM = 0.0065  # [K/m]
ISA_EXPONENT = 4.255876  # g/(R·L) − 1 for the troposphere [-]


def isa_density(alt_msl_m: float) -> float:
    """Air density of the ISA troposphere (JSBSim's standard atmosphere below 11 km) [kg/m³].

    Parameters
    ----------
    alt_msl_m : float
        Geopotential altitude, taken as the altitude above mean sea level [m].
    """
    h = min(max(alt_msl_m, -500.0), 11000.0)
    return ISA_RHO0_KGM3 * (1.0 - ISA_LAPSE_KPM * h / ISA_T0_K) ** ISA_EXPONENT


def air_density_kgm3(state: "AircraftState") -> float:
    """The air density the controller uses [kg/m³]: JSBSim's, from the aircraft's air data;
    the ISA troposphere's at its altitude only for a hand-made state without air data."""
    if state.density_kgm3 is not None:
        return state.density_kgm3
    return isa_density(state.alt_msl_m)


@fast_init
@dataclass(frozen=True)
class FlightCondition:
    """The aerodynamic state the model terms are evaluated at (SI, body axes).

    Attributes
    ----------
    airspeed_mps : float
        True airspeed V [m/s].
    alpha_rad, beta_rad : float
        Angle of attack and sideslip [rad].
    rates_radps : tuple[float, float, float]
        Body rates [p, q, r] [rad/s].
    density_kgm3 : float
        Air density ρ [kg/m³].
    """

    airspeed_mps: float
    alpha_rad: float
    beta_rad: float
    rates_radps: Vec3
    density_kgm3: float

    @property
    def qbar_pa(self) -> float:
        """Dynamic pressure ½ρV² [Pa]."""
        return 0.5 * self.density_kgm3 * self.airspeed_mps**2


@fast_init
@dataclass(frozen=True)
class Surfaces:
    """Control positions in the model's own conventions.

    Attributes
    ----------
    elevator_rad : float
        Elevator (RCAM: tailplane δ_T), positive trailing edge down [rad].
    aileron_rad : float
        Aileron in the model's sign (RCAM δ_A > 0 rolls left; Aerosonde δa > 0 rolls right) [rad].
    rudder_rad : float
        Rudder, positive nose left [rad].
    throttle : float
        Throttle in the model's unit (RCAM: δ_th per engine [rad]; Aerosonde: δt [0…1]).
    """

    elevator_rad: float
    aileron_rad: float
    rudder_rad: float
    throttle: float


@fast_init
@dataclass(frozen=True)
class PitchTerms:
    """The pitch axis of eq. (5) at one condition: M = M₀ + M_δe δe + M_δth δth.

    Attributes
    ----------
    moment0_nm : float
        Aerodynamic pitching moment about the CG at δe = 0, no thrust [N·m] (−∂F/∂θ̇'s
        static and damping parts, eq. 9).
    elevator_nm_per_rad : float
        M_θ,δe [N·m/rad].
    thrust_arm_m : float
        Pitching moment per newton of thrust [m] (M_θ,δth = arm × dT/dδth).
    damping_nms_per_rad : float
        c_q = −∂M/∂q [N·m·s/rad].
    """

    moment0_nm: float
    elevator_nm_per_rad: float
    thrust_arm_m: float
    damping_nms_per_rad: float


@fast_init
@dataclass(frozen=True)
class LateralTerms:
    """Roll and yaw moments about the CG at one condition: [L, N] = [L₀, N₀] + B [δa, δr].

    Plain floats, not arrays: the controller reads them every tick.

    Attributes
    ----------
    moment0_nm : tuple[float, float]
        [L₀, N₀] at zero aileron and rudder [N·m].
    control_nm_per_rad : tuple[tuple[float, float], tuple[float, float]]
        B = ((L_δa, L_δr), (N_δa, N_δr)) [N·m/rad].
    """

    moment0_nm: tuple[float, float]
    control_nm_per_rad: tuple[tuple[float, float], tuple[float, float]]


class AircraftModel(ABC):
    """The model terms of one aircraft type, in its own sign conventions.

    Attributes
    ----------
    name : str
        JSBSim model name.
    mass_kg : float
        Mass [kg].
    inertia_kgm2 : numpy.ndarray
        Inertia tensor about the CG, body axes [kg·m²], shape (3, 3).
    wing_area_m2 : float
        Reference area S [m²].
    aileron_sign : float
        +1 when a positive ``aileron_rad`` is JSBSim's +1 ``aileron-cmd-norm`` side, −1 if not.
    """

    name: str
    mass_kg: float
    inertia_kgm2: Vec
    wing_area_m2: float
    aileron_sign: float

    @cached_property
    def inertia_axes_kgm2(self) -> tuple[float, float, float, float]:
        """(I_x, I_y, I_z, I_xz) as plain floats [kg·m²], with I_xz = −I[0, 2]."""
        i = self.inertia_kgm2
        return float(i[0, 0]), float(i[1, 1]), float(i[2, 2]), float(-i[0, 2])

    @abstractmethod
    def forces_moments(self, c: FlightCondition, u: Surfaces) -> tuple[Vec3, Vec3]:
        """Aerodynamic and propulsive force [N] and moment about the CG [N·m], body axes."""

    @abstractmethod
    def thrust_n(self, throttle: float, c: FlightCondition) -> float:
        """Total thrust along body x at a throttle setting (model unit) [N]."""

    @abstractmethod
    def throttle_for_thrust(self, thrust_n: float, c: FlightCondition) -> float:
        """The throttle (model unit) that gives a thrust [N]; unclipped."""

    @abstractmethod
    def drag_n(self, c: FlightCondition, elevator_rad: float) -> float:
        """Drag D_r along the airflow [N] (eq. 57)."""

    @abstractmethod
    def lift_slope_per_rad(self, c: FlightCondition) -> float:
        """dC_L/dα of the whole aircraft at the condition [1/rad]."""

    @abstractmethod
    def throttle_from_norm(self, norm: float) -> float:
        """JSBSim's ``throttle-cmd-norm`` to the model's throttle unit."""

    @abstractmethod
    def throttle_to_norm(self, throttle: float) -> float:
        """The model's throttle unit to JSBSim's ``throttle-cmd-norm``."""

    @abstractmethod
    def throttle_range(self, limits: AircraftLimits) -> tuple[float, float]:
        """The throttle range in the model's unit, from the aircraft's limits."""

    def moment_terms(self, c: FlightCondition) -> tuple[PitchTerms, LateralTerms]:
        """The pitch, roll and yaw axes' affine terms at a condition.

        A model overrides this with its closed form (one evaluation per control tick); the
        default is :meth:`moment_terms_reference`, which the closed forms are tested against.
        """
        return self.moment_terms_reference(c)

    def moment_terms_reference(self, c: FlightCondition) -> tuple[PitchTerms, LateralTerms]:
        """:meth:`moment_terms` as exact differences of :meth:`forces_moments` (the reference).

        The moments are affine in each surface, in the thrust and in q, so differences of
        the model at δ = 1 rad and δ = 0 (and at q + 10⁻³ rad/s) are the control powers and
        the damping. The lateral terms are taken at zero elevator (neither model's rolling
        or yawing moment depends on it). Six evaluations of the model: too slow per tick.
        """
        t0 = self.throttle_for_thrust(0.0, c)
        m0 = self.forces_moments(c, Surfaces(0.0, 0.0, 0.0, t0))[1]
        me = self.forces_moments(c, Surfaces(1.0, 0.0, 0.0, t0))[1]
        ma = self.forces_moments(c, Surfaces(0.0, 1.0, 0.0, t0))[1]
        mr = self.forces_moments(c, Surfaces(0.0, 0.0, 1.0, t0))[1]
        thrust_ref = 1000.0  # [N]
        t1 = self.throttle_for_thrust(thrust_ref, c)
        mt = self.forces_moments(c, Surfaces(0.0, 0.0, 0.0, t1))[1]
        dq = 1e-3  # [rad/s]; the moment is affine in q as well
        p, q, r = c.rates_radps
        c_dq = FlightCondition(
            c.airspeed_mps, c.alpha_rad, c.beta_rad, (p, q + dq, r), c.density_kgm3
        )
        mq = self.forces_moments(c_dq, Surfaces(0.0, 0.0, 0.0, t0))[1]
        pitch = PitchTerms(
            moment0_nm=m0[1],
            elevator_nm_per_rad=me[1] - m0[1],
            thrust_arm_m=(mt[1] - m0[1]) / thrust_ref,
            damping_nms_per_rad=-(mq[1] - m0[1]) / dq,
        )
        lateral = LateralTerms(
            (m0[0], m0[2]),
            ((ma[0] - m0[0], mr[0] - m0[0]), (ma[2] - m0[2], mr[2] - m0[2])),
        )
        return pitch, lateral

    def pitch_terms(self, c: FlightCondition) -> PitchTerms:
        """The pitch axis's affine terms (see :meth:`moment_terms`)."""
        return self.moment_terms(c)[0]

    def lateral_terms(self, c: FlightCondition) -> LateralTerms:
        """The roll and yaw axes' affine terms (see :meth:`moment_terms`)."""
        return self.moment_terms(c)[1]

    def pitch_authority(
        self, c: FlightCondition, elevator_trim_rad: float, limits: AircraftLimits
    ) -> PitchAuthority:
        """The elevator model the smoother needs for eqs. (47)–(51), at a trim condition."""
        p = self.pitch_terms(c)
        return PitchAuthority(
            inertia_kgm2=float(self.inertia_kgm2[1, 1]),
            elevator_power_nm_per_rad=p.elevator_nm_per_rad,
            damping_nms_per_rad=p.damping_nms_per_rad,
            elevator_trim_rad=elevator_trim_rad,
            elevator_min_rad=limits.elevator_min_rad,
            elevator_max_rad=limits.elevator_max_rad,
        )


def stability_to_body(alpha_rad: float, drag_n: float, side_n: float, lift_n: float) -> Vec3:
    """Drag, side force and lift (stability axes) as a body-axis force [N].

    F_s = [−D, Y, −L] rotated by α about y (the RCAM report's C_bs).
    """
    ca, sa = math.cos(alpha_rad), math.sin(alpha_rad)
    return (-drag_n * ca + lift_n * sa, side_n, -drag_n * sa - lift_n * ca)


def cross(a: Vec3, b: Vec3) -> Vec3:
    """a × b of two 3-vectors (plain floats: the controller's fast path)."""
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
