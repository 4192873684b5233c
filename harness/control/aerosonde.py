"""The Aerosonde's model description, from Beard & McLain's parameters (aircraft/aerosonde).

Small Unmanned Aircraft (2012) and its companion code's ``aerosonde_parameters.py``: the
same equations the JSBSim model ``aerosonde`` flies. Forces and moments act at the CG (the
book's model has no transfer terms) and the thrust along body x through the CG (no pitching
moment from the throttle: M_θ,δth = 0). Rates are normalised by c/(2V) and b/(2V).
"""

import math

import numpy as np

from harness.control.model import (
    AircraftModel,
    FlightCondition,
    LateralTerms,
    PitchTerms,
    Surfaces,
    Vec3,
    stability_to_body,
)
from harness.world.limits import AircraftLimits

MASS_KG = 11.0  # [kg]
JX, JY, JZ, JXZ = 0.8244, 1.135, 1.759, 0.1204  # [kg·m²]
S_M2 = 0.55  # [m²]
B_M = 2.8956  # [m] span
C_M = 0.18994  # [m] chord
E_OSWALD = 0.9  # [-]
AR = B_M**2 / S_M2  # aspect ratio [-]
CL0, CL_ALPHA, CL_Q, CL_DE = 0.23, 5.61, 7.95, 0.13
M_BLEND, ALPHA0_RAD = 50.0, 0.47  # stall blend σ(α)
CD_P, CD_Q, CD_DE = 0.043, 0.0, 0.0135
CY_BETA, CY_P, CY_R, CY_DA, CY_DR = -0.98, 0.0, 0.0, 0.075, 0.19
CL_BETA, CL_P, CL_R, CL_DA, CL_DR = -0.13, -0.51, 0.25, 0.17, 0.0024  # rolling moment
CM0, CM_ALPHA, CM_Q, CM_DE = 0.0135, -2.74, -38.21, -0.99
CN_BETA, CN_P, CN_R, CN_DA, CN_DR = 0.073, 0.069, -0.095, -0.011, -0.069

# Motor and propeller (2nd-edition model): V_in = 44.4 V·δt.
D_PROP_M = 20.0 * 0.0254  # [m]
KV_RPM_PER_V = 145.0
KQ_VS = 60.0 / (2.0 * math.pi * KV_RPM_PER_V)  # [V·s/rad] = [N·m/A]
R_MOTOR_OHM = 0.042
I0_A = 1.5
V_MAX_V = 12 * 3.7
C_Q2, C_Q1, C_Q0 = -0.01664, 0.004970, 0.005230
C_T2, C_T1, C_T0 = -0.1079, -0.06044, 0.09357
# T = ρ (K_T0 Ω² + K_T1 V Ω + K_T2 V²), from C_T(J) with J = 2πV/(ΩD).
K_T0 = D_PROP_M**4 * C_T0 / (4.0 * math.pi**2)
K_T1 = D_PROP_M**3 * C_T1 / (2.0 * math.pi)
K_T2 = D_PROP_M**2 * C_T2


def _sigma(alpha: float) -> float:
    num = 1.0 + math.exp(-M_BLEND * (alpha - ALPHA0_RAD)) + math.exp(M_BLEND * (alpha + ALPHA0_RAD))
    den = (1.0 + math.exp(-M_BLEND * (alpha - ALPHA0_RAD))) * (
        1.0 + math.exp(M_BLEND * (alpha + ALPHA0_RAD))
    )
    return num / den


def _torque_coefficients(rho: float, v: float) -> tuple[float, float, float]:
    """a, b and the throttle-free part of c of the torque balance aΩ² + bΩ + c = 0."""
    a = rho * D_PROP_M**5 * C_Q0 / (2.0 * math.pi) ** 2
    b = rho * D_PROP_M**4 * C_Q1 * v / (2.0 * math.pi) + KQ_VS**2 / R_MOTOR_OHM
    c0 = rho * D_PROP_M**3 * C_Q2 * v**2 + KQ_VS * I0_A
    return a, b, c0


class AerosondeModel(AircraftModel):
    """Beard & McLain's Aerosonde (JSBSim model ``aerosonde``): δa > 0 rolls right, δt 0…1."""

    name = "aerosonde"
    mass_kg = MASS_KG
    inertia_kgm2 = np.array([[JX, 0.0, -JXZ], [0.0, JY, 0.0], [-JXZ, 0.0, JZ]])
    wing_area_m2 = S_M2
    aileron_sign = 1.0

    def forces_moments(self, c: FlightCondition, u: Surfaces) -> tuple[Vec3, Vec3]:
        """Force [N] and moment about the CG [N·m], body axes."""
        a, b, v = c.alpha_rad, c.beta_rad, c.airspeed_mps
        p, q, r = c.rates_radps
        sig = _sigma(a)
        cl_lin = CL0 + CL_ALPHA * a
        cl = (
            (1.0 - sig) * cl_lin
            + sig * 2.0 * math.copysign(1.0, a) * math.sin(a) ** 2 * math.cos(a)
            + CL_Q * C_M / (2.0 * v) * q
            + CL_DE * u.elevator_rad
        )
        cd = self._cd(c, u.elevator_rad)
        cy = CY_BETA * b + (B_M / (2 * v)) * (CY_P * p + CY_R * r) + CY_DA * u.aileron_rad
        cy += CY_DR * u.rudder_rad
        k = B_M / (2.0 * v)
        c_roll = (
            CL_BETA * b + k * (CL_P * p + CL_R * r) + CL_DA * u.aileron_rad + CL_DR * u.rudder_rad
        )
        c_pitch = CM0 + CM_ALPHA * a + CM_Q * C_M / (2.0 * v) * q + CM_DE * u.elevator_rad
        c_yaw = (
            CN_BETA * b + k * (CN_P * p + CN_R * r) + CN_DA * u.aileron_rad + CN_DR * u.rudder_rad
        )
        qs = c.qbar_pa * S_M2
        f = stability_to_body(a, cd * qs, cy * qs, cl * qs)
        force = (f[0] + self.thrust_n(u.throttle, c), f[1], f[2])
        return force, (qs * B_M * c_roll, qs * C_M * c_pitch, qs * B_M * c_yaw)

    def moment_terms(self, c: FlightCondition) -> tuple[PitchTerms, LateralTerms]:
        """The affine terms of :meth:`forces_moments` in closed form: the moments are
        ½ρV²S b C_l, ½ρV²S c C_m, ½ρV²S b C_n with no transfer and no thrust moment, so each
        control power is a coefficient times ½ρV²S b (or c). Equal to
        :meth:`~harness.control.model.AircraftModel.moment_terms_reference` to rounding."""
        a, b, v = c.alpha_rad, c.beta_rad, c.airspeed_mps
        p, q, r = c.rates_radps
        qs = 0.5 * c.density_kgm3 * v * v * S_M2
        qsb, qsc = qs * B_M, qs * C_M
        k = B_M / (2.0 * v)
        roll0 = qsb * (CL_BETA * b + k * (CL_P * p + CL_R * r))
        pitch0 = qsc * (CM0 + CM_ALPHA * a + CM_Q * C_M / (2.0 * v) * q)
        yaw0 = qsb * (CN_BETA * b + k * (CN_P * p + CN_R * r))
        pitch = PitchTerms(pitch0, qsc * CM_DE, 0.0, -qsc * CM_Q * C_M / (2.0 * v))
        lateral = LateralTerms(
            (roll0, yaw0), ((qsb * CL_DA, qsb * CL_DR), (qsb * CN_DA, qsb * CN_DR))
        )
        return pitch, lateral

    @staticmethod
    def _cd(c: FlightCondition, elevator_rad: float) -> float:
        q = c.rates_radps[1]
        cl_lin = CL0 + CL_ALPHA * c.alpha_rad
        induced = cl_lin**2 / (math.pi * E_OSWALD * AR)
        return CD_P + induced + CD_Q * C_M / (2.0 * c.airspeed_mps) * q + CD_DE * elevator_rad

    def thrust_n(self, throttle: float, c: FlightCondition) -> float:
        """Propeller thrust at δt (torque balance, then C_T), floored at 0 as in the model [N]."""
        rho, v = c.density_kgm3, c.airspeed_mps
        a, b, c0 = _torque_coefficients(rho, v)
        cc = c0 - KQ_VS * V_MAX_V * throttle / R_MOTOR_OHM
        omega = max(0.0, (math.sqrt(max(0.0, b * b - 4.0 * a * cc)) - b) / (2.0 * a))
        return max(0.0, rho * (K_T0 * omega**2 + K_T1 * v * omega + K_T2 * v**2))

    def throttle_for_thrust(self, thrust_n: float, c: FlightCondition) -> float:
        """Invert :meth:`thrust_n`: Ω from the thrust, then V_in from the torque balance."""
        rho, v = c.density_kgm3, c.airspeed_mps
        disc = (K_T1 * v) ** 2 - 4.0 * K_T0 * (K_T2 * v**2 - max(thrust_n, 0.0) / rho)
        omega = (-K_T1 * v + math.sqrt(max(0.0, disc))) / (2.0 * K_T0)
        a, b, c0 = _torque_coefficients(rho, v)
        cc = -(a * omega**2 + b * omega)
        v_in = (c0 - cc) * R_MOTOR_OHM / KQ_VS
        return v_in / V_MAX_V

    def drag_n(self, c: FlightCondition, elevator_rad: float) -> float:
        """D_r = ½ρV²S (C_Dp + (C_L0 + C_Lα α)²/(π e AR) + C_Dδe δe) [N]."""
        return c.qbar_pa * S_M2 * self._cd(c, elevator_rad)

    def lift_slope_per_rad(self, c: FlightCondition) -> float:
        """C_Lα, away from the stall blend [1/rad]."""
        return CL_ALPHA

    def throttle_from_norm(self, norm: float) -> float:
        """δt is JSBSim's ``throttle-cmd-norm``."""
        return norm

    def throttle_to_norm(self, throttle: float) -> float:
        """δt is JSBSim's ``throttle-cmd-norm``."""
        return throttle

    def throttle_range(self, limits: AircraftLimits) -> tuple[float, float]:
        """δt range from ``limits.yaml`` [-]."""
        return limits.throttle_min_norm, limits.throttle_max_norm
