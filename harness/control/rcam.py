"""The RCAM's model description, from the GARTEUR report's constants (shared/reference/rcam.md).

Forces and moments are the report's equations as they stand, SI, body axes (x forward,
y right, z down); positions given in the report's F_M frame (x aft, y right, z up) become
body vectors r = [−X, Y, −Z]. The moment about the CG is M_ac + F_b × (r_cg − r_ac) plus the
engines' r_e − r_cg × T. Multiplied out at ρ = 1.225 kg/m³ and α = 0 these give the thesis's
printed constants where it has them right (M_θ,δe = −2925.47 V², the damping 94317.23 V,
D_r = 25.47V² + 80.20V²α + 337.21V²α², M_ψ,δr's 634.41 V²; tests/control/test_models.py checks) —
and differ where the thesis drops a term (see docs/flight-control.md):

- eq. (5)'s thrust moment M_θ,δth = 37.278 m is 2·k_T·1.9 m·m, the engines' 1.9 m below the
  F_M origin; about the CG, which is 0.66 m higher, the arm is 2.56 m: 2·k_T·2.56·m = 50.23 m;
- the thesis drops the CG's height above the aerodynamic centre (Z_cg = 0.1 c̄) in every
  transfer term: here it adds 0.1 c̄ (L sin α − D cos α) to the pitching moment and −0.1 c̄ Y
  to the rolling moment;
- the thesis's density is the report's constant 1.225 kg/m³; here it is the flight
  condition's (JSBSim flies the standard atmosphere).
"""

import math

import numpy as np

from harness.control.model import (
    AircraftModel,
    FlightCondition,
    LateralTerms,
    PitchTerms,
    Surfaces,
    Vec,
    Vec3,
    cross,
    stability_to_body,
)
from harness.world.limits import AircraftLimits

MASS_KG = 120000.0  # [kg]
CBAR_M = 6.6  # [m] mean aerodynamic chord
LT_M = 24.8  # [m] tail arm
S_M2 = 260.0  # [m²] wing area
ST_M2 = 64.0  # [m²] tail area
# Model parameter, not gravity: the report's engine law F_i = δ_th,i · m · k_T with its
# k_T = 9.81 N/(kg·rad) (its g), also the size of aircraft/rcam's engine table.
THRUST_N_PER_KG_RAD = 9.81  # [N/(kg·rad)]
N_ENGINES = 2
ALPHA_L0_RAD = math.radians(-11.5)  # [rad] zero-lift angle of the wing-body
ALPHA_SWITCH_RAD = math.radians(14.5)  # [rad] start of the stall polynomial
N_LIFT = 5.5  # [1/rad] wing-body lift slope
A3, A2, A1, A0 = -768.5, 609.2, -155.2, 15.212  # stall polynomial in α [rad]
DEPS_DALPHA = 0.25  # downwash gradient [-]
THROTTLE_NORM0_RAD = math.radians(0.5)  # throttle-cmd-norm 0 → δ_th = 0.5° (rcam.xml)
THROTTLE_NORM1_RAD = math.radians(10.0)  # throttle-cmd-norm 1 → δ_th = 10°

INERTIA_KGM2 = MASS_KG * np.array([[40.07, 0.0, -2.0923], [0.0, 64.0, 0.0], [-2.0923, 0.0, 99.92]])


def _fm_to_body(x: float, y: float, z: float) -> Vec:
    return np.array([-x, y, -z])


R_CG_M = _fm_to_body(0.23 * CBAR_M, 0.0, 0.10 * CBAR_M)
R_AC_M = _fm_to_body(0.12 * CBAR_M, 0.0, 0.0)
R_ENGINES_M = (_fm_to_body(0.0, -7.94, -1.9), _fm_to_body(0.0, 7.94, -1.9))

_TAIL_VOLUME = ST_M2 * LT_M / (S_M2 * CBAR_M)  # S_t l_t / (S c̄) [-]
_CMQ = -4.03 * ST_M2 * LT_M**2 / (S_M2 * CBAR_M**2)  # ∂C_m/∂(q c̄/V) [-]
_CG_FROM_AC: Vec3 = tuple(float(x) for x in R_CG_M - R_AC_M)  # type: ignore[assignment]
_ENGINES_FROM_CG = tuple(tuple(float(x) for x in r - R_CG_M) for r in R_ENGINES_M)
_NO_CONTROLS = Surfaces(0.0, 0.0, 0.0, 0.0)
_TAIL_LIFT = 3.1 * ST_M2 / S_M2  # ∂C_L/∂α_t [1/rad]
_THRUST_ARM_M = sum(d[2] for d in _ENGINES_FROM_CG) / N_ENGINES  # pitching moment per N [m]


def wing_body_lift(alpha_rad: float) -> float:
    """C_L,wb: linear up to 14.5°, the report's cubic above [-]."""
    if alpha_rad <= ALPHA_SWITCH_RAD:
        return N_LIFT * (alpha_rad - ALPHA_L0_RAD)
    a = alpha_rad
    return A3 * a**3 + A2 * a**2 + A1 * a + A0


class RcamModel(AircraftModel):
    """The GARTEUR RCAM (JSBSim model ``rcam``): δ_A > 0 rolls left, δ_th per engine in rad."""

    name = "rcam"
    mass_kg = MASS_KG
    inertia_kgm2 = INERTIA_KGM2
    wing_area_m2 = S_M2
    aileron_sign = -1.0  # aileron-cmd-norm +1 gives δ_A = −25° (aircraft/rcam/README.md)

    def coefficients(self, c: FlightCondition, u: Surfaces) -> tuple[float, float, float, Vec3]:
        """C_L, C_D, C_Y and the moment coefficients about the aerodynamic centre [-]."""
        a, b, v = c.alpha_rad, c.beta_rad, c.airspeed_mps
        p, q, r = c.rates_radps
        eps = DEPS_DALPHA * (a - ALPHA_L0_RAD)
        alpha_t = a - eps + u.elevator_rad + 1.3 * q * LT_M / v
        cl = wing_body_lift(a) + 3.1 * (ST_M2 / S_M2) * alpha_t
        cd = 0.13 + 0.07 * (5.5 * a + 0.654) ** 2
        cy = -1.6 * b + 0.24 * u.rudder_rad
        k = CBAR_M / v
        # η + ∂C_M/∂x·[p, q, r] + ∂C_M/∂u·[δA, δT, δR] (rcam.md)
        c_roll = -1.4 * b + k * (-11.0 * p + 5.0 * r) - 0.6 * u.aileron_rad + 0.22 * u.rudder_rad
        c_pitch = (
            -0.59
            - 3.1 * _TAIL_VOLUME * (a - eps)
            + k * _CMQ * q
            - 3.1 * _TAIL_VOLUME * u.elevator_rad
        )
        c_yaw = (
            (1.0 - a * 180.0 / (15.0 * math.pi)) * b
            + k * (1.7 * p - 11.5 * r)
            - 0.63 * u.rudder_rad
        )
        return cl, cd, cy, (c_roll, c_pitch, c_yaw)

    def forces_moments(self, c: FlightCondition, u: Surfaces) -> tuple[Vec3, Vec3]:
        """Force [N] and moment about the CG [N·m], body axes."""
        cl, cd, cy, cm = self.coefficients(c, u)
        qs = c.qbar_pa * S_M2
        f = stability_to_body(c.alpha_rad, cd * qs, cy * qs, cl * qs)
        transfer = cross(f, _CG_FROM_AC)  # M_cg = M_ac + F_b × (r_cg − r_ac)
        thrust = u.throttle * MASS_KG * THRUST_N_PER_KG_RAD  # per engine, along body x
        # Σ (r_e − r_cg) × [T, 0, 0] = [0, z T, −y T] summed over the engines
        m_eng = (
            0.0,
            sum(d[2] for d in _ENGINES_FROM_CG) * thrust,
            -sum(d[1] for d in _ENGINES_FROM_CG) * thrust,
        )
        qsc = qs * CBAR_M
        moment = (
            cm[0] * qsc + transfer[0] + m_eng[0],
            cm[1] * qsc + transfer[1] + m_eng[1],
            cm[2] * qsc + transfer[2] + m_eng[2],
        )
        return (f[0] + N_ENGINES * thrust, f[1], f[2]), moment

    def moment_terms(self, c: FlightCondition) -> tuple[PitchTerms, LateralTerms]:
        """The affine terms of :meth:`forces_moments` in closed form (one evaluation).

        With d = r_cg − r_ac and F_s → F_b the stability-to-body rotation, each term is the
        surface's (or q's) coefficient slope times ½ρV²S c̄ plus the transfer of its force:
        M_θ,δe = −3.1 V_t q̄Sc̄ + (ΔF_b × d)_y with ΔF_b from ΔC_L = 3.1 S_t/S; the rudder's
        side force 0.24 q̄S adds (ΔF_b × d) to L and N; the aileron moves only C_l; the
        engines' arm is Σ z_e / 2 (no thrust at δ_th = 0). Equal to
        :meth:`~harness.control.model.AircraftModel.moment_terms_reference` to rounding.
        """
        a, v = c.alpha_rad, c.airspeed_mps
        dx, dy, dz = _CG_FROM_AC
        ca, sa = math.cos(a), math.sin(a)
        cl, cd, cy, (c_roll, c_pitch, c_yaw) = self.coefficients(c, _NO_CONTROLS)
        qs = 0.5 * c.density_kgm3 * v * v * S_M2
        qsc = qs * CBAR_M
        drag, side, lift = cd * qs, cy * qs, cl * qs
        fx, fy, fz = -drag * ca + lift * sa, side, -drag * sa - lift * ca  # stability_to_body
        # M_cg = M_ac + F_b × d at zero surfaces and thrust
        roll0 = c_roll * qsc + fy * dz - fz * dy
        pitch0 = c_pitch * qsc + fz * dx - fx * dz
        yaw0 = c_yaw * qsc + fx * dy - fy * dx

        def lift_pitch(dcl: float) -> float:
            """(ΔF_b × d)_y of a lift change ΔC_L [N·m]."""
            dl = dcl * qs
            return -dl * ca * dx - dl * sa * dz

        elevator = -3.1 * _TAIL_VOLUME * qsc + lift_pitch(_TAIL_LIFT)
        damping = -(CBAR_M / v * _CMQ * qsc + lift_pitch(_TAIL_LIFT * 1.3 * LT_M / v))
        dside = 0.24 * qs  # side force per rad of rudder [N/rad]
        pitch = PitchTerms(pitch0, elevator, _THRUST_ARM_M, damping)
        lateral = LateralTerms(
            (roll0, yaw0),
            ((-0.6 * qsc, 0.22 * qsc + dside * dz), (0.0, -0.63 * qsc - dside * dx)),
        )
        return pitch, lateral

    def thrust_n(self, throttle: float, c: FlightCondition) -> float:
        """Two engines at δ_th each: 2 δ_th m k_T [N]."""
        return N_ENGINES * throttle * MASS_KG * THRUST_N_PER_KG_RAD

    def throttle_for_thrust(self, thrust_n: float, c: FlightCondition) -> float:
        """δ_th = T / (2 m k_T) [rad] (eq. 57's 19.62 = 2 k_T)."""
        return thrust_n / (N_ENGINES * MASS_KG * THRUST_N_PER_KG_RAD)

    def drag_n(self, c: FlightCondition, elevator_rad: float) -> float:
        """D_r = ½ρV²S (0.13 + 0.07 (5.5α + 0.654)²) [N]."""
        return c.qbar_pa * S_M2 * (0.13 + 0.07 * (5.5 * c.alpha_rad + 0.654) ** 2)

    def lift_slope_per_rad(self, c: FlightCondition) -> float:
        """n + 3.1 (S_t/S)(1 − dε/dα) below the stall break [1/rad]."""
        a = c.alpha_rad
        wb = N_LIFT if a <= ALPHA_SWITCH_RAD else 3 * A3 * a**2 + 2 * A2 * a + A1
        return wb + 3.1 * (ST_M2 / S_M2) * (1.0 - DEPS_DALPHA)

    def throttle_from_norm(self, norm: float) -> float:
        """``throttle-cmd-norm`` 0…1 → δ_th 0.5°…10° (linear, rcam.xml) [rad]."""
        return THROTTLE_NORM0_RAD + norm * (THROTTLE_NORM1_RAD - THROTTLE_NORM0_RAD)

    def throttle_to_norm(self, throttle: float) -> float:
        """δ_th [rad] → ``throttle-cmd-norm``."""
        return (throttle - THROTTLE_NORM0_RAD) / (THROTTLE_NORM1_RAD - THROTTLE_NORM0_RAD)

    def throttle_range(self, limits: AircraftLimits) -> tuple[float, float]:
        """δ_th range from ``limits.yaml`` [rad]."""
        assert limits.throttle_min_rad is not None and limits.throttle_max_rad is not None
        return limits.throttle_min_rad, limits.throttle_max_rad
