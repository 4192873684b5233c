"""Lateral loop: roll and heading by aileron and rudder, eqs. (79)–(80).

Eqs. (1)–(4) write the lateral dynamics as R_l q̈_l + ∂F/∂q̇_l = M_L,u u_l with q_l = [φ, ψ]
and u_l = [δa, δr]. The thesis multiplies its terms out by projecting the body moments on
inertial axes (its M_φ,δa = −630.63 V² cos θ cos ψ vanishes at ψ = 90°: the form is only
right near ψ = 0). Derived here from the rigid body instead:

- Euler kinematics: p = φ̇ − ψ̇ sin θ, r = −θ̇ sin φ + ψ̇ cos φ cos θ (the rate combinations
  inside eqs. 3–4), so [ṗ, ṙ] = J q̈_l + b with J = [[1, −sin θ], [0, cos φ cos θ]] and
  b = [−ψ̇θ̇ cos θ, −θ̈ sin φ − θ̇φ̇ cos φ − ψ̇φ̇ sin φ cos θ − ψ̇θ̇ cos φ sin θ];
- Euler's equations, roll and yaw rows with the product of inertia I_xz:
  I₂[ṗ, ṙ] + g(ω) = [L₀, N₀] + B u_l, I₂ = [[I_x, −I_xz], [−I_xz, I_z]],
  g = [(I_z − I_y)qr − I_xz pq, (I_y − I_x)pq + I_xz qr];
- multiplied by Jᵀ this is eq. (1)–(2)'s form with R_l = JᵀI₂J (the thesis's diag(I_x, I_z)
  at φ = θ = 0 without I_xz), ∂F/∂q̇_l = Jᵀ(I₂b + g − [L₀, N₀]) and M_L,u = JᵀB, B the
  model's control powers (:meth:`AircraftModel.moment_terms`).

Eq. (80) then reads u_l = M_L,u⁻¹[R_l q̈_ld + ∂F/∂q̇_l − C_p e − C_d ė] — the thesis prints
R_l q̈_l, the measured acceleration, where the reference's q̈_ld belongs. With C_p = R_l K_p and
C_d = R_l K_d it gives λ_l = 0 of eq. (79) as ë + K_d ė + K_p e = 0 on each axis; Jᵀ cancels.
"""

import math
from dataclasses import dataclass

from harness.control.gains import EnergyGains
from harness.control.measure import Measurement
from harness.control.model import AircraftModel, LateralTerms
from harness.geometry import wrap_pi
from harness.smooth.flight import FlightSample
from harness.values import fast_init


@fast_init
@dataclass(frozen=True)
class LateralOutput:
    """What the lateral law asks for.

    Attributes
    ----------
    aileron_rad, rudder_rad : float
        Unclipped δa, δr in the model's signs [rad].
    roll_accel_radps2, yaw_accel_radps2 : float
        The body ṗ and ṙ the law demands [rad/s²] (the pitch loop uses ṙ).
    """

    aileron_rad: float
    rudder_rad: float
    roll_accel_radps2: float
    yaw_accel_radps2: float


def lateral_law(
    model: AircraftModel,
    m: Measurement,
    ref: FlightSample,
    pitch_accel_ref_radps2: float,
    gains: EnergyGains,
    terms: LateralTerms,
    disturbance_radps2: tuple[float, float] = (0.0, 0.0),
) -> LateralOutput:
    """Eq. (80): aileron and rudder for the roll and heading references.

    Parameters
    ----------
    model : AircraftModel
        The aircraft's model description.
    m : Measurement
        What the controller sees.
    ref : FlightSample
        The reference now (roll and heading with their first two derivatives).
    pitch_accel_ref_radps2 : float
        θ̈ of the pitch reference (in b) [rad/s²].
    gains : EnergyGains
        K_p, K_d per axis.
    terms : LateralTerms
        The model's roll and yaw terms at the measured condition.
    disturbance_radps2 : tuple[float, float]
        The disturbance observer's estimate of the body ṗ and ṙ the model misses
        (``harness.control.disturbance``), taken off what the surfaces are solved for
        [rad/s²]; the returned accelerations are those the aircraft should then fly.
    """
    phi, theta = m.roll_rad, m.pitch_rad
    phi_d, theta_d, psi_d = m.euler_rates()
    p, q, r = m.body_rates()
    e_roll = phi - ref.roll_rad
    e_heading = wrap_pi(m.heading_rad - ref.heading_rad)
    accel_roll = (
        ref.roll_accel_radps2
        - gains.roll_kp_ps2 * e_roll
        - gains.roll_kd_ps * (phi_d - ref.roll_rate_radps)
    )
    accel_heading = (
        ref.heading_accel_radps2
        - gains.heading_kp_ps2 * e_heading
        - gains.heading_kd_ps * (psi_d - ref.heading_rate_radps)
    )
    sp, cp = math.sin(phi), math.cos(phi)
    st, ct = math.sin(theta), math.cos(theta)
    # [ṗ, ṙ] = J q̈_l + b, J = [[1, −sin θ], [0, cos φ cos θ]]
    roll_accel = accel_roll - st * accel_heading - psi_d * theta_d * ct
    yaw_accel = (
        cp * ct * accel_heading
        - pitch_accel_ref_radps2 * sp
        - theta_d * phi_d * cp
        - psi_d * phi_d * sp * ct
        - psi_d * theta_d * cp * st
    )
    ix, iy, iz, ixz = model.inertia_axes_kgm2
    # I₂[ṗ, ṙ] + g(ω) − [L₀, N₀] = B u_l, solved for u_l by Cramer's rule (B is 2 × 2)
    l0, n0 = terms.moment0_nm
    (l_a, l_r), (n_a, n_r) = terms.control_nm_per_rad
    ask_roll = roll_accel - disturbance_radps2[0]
    ask_yaw = yaw_accel - disturbance_radps2[1]
    rhs_roll = ix * ask_roll - ixz * ask_yaw + (iz - iy) * q * r - ixz * p * q - l0
    rhs_yaw = iz * ask_yaw - ixz * ask_roll + (iy - ix) * p * q + ixz * q * r - n0
    det = l_a * n_r - l_r * n_a
    aileron = (rhs_roll * n_r - l_r * rhs_yaw) / det
    rudder = (l_a * rhs_yaw - n_a * rhs_roll) / det
    return LateralOutput(aileron, rudder, roll_accel, yaw_accel)
