"""An independent implementation of the GARTEUR RCAM equations, for checking the JSBSim model.

Written from the model description (Magni, Bennani & Terlouw 1997, GARTEUR/TP-088-3, as
summarised in the project's ``shared/reference/rcam.md``), not from ``aircraft/rcam/rcam.xml``.
Everything is SI and body axes (x forward, y right, z down); the reference's F_M positions
(x aft, y right, z up) are converted with r_body = [-X, Y, -Z]. The thesis's chapter-3 model,
eqs. (1)-(10), multiplies these same equations out.

Two things are parameters here although the report holds them constant, so that the
JSBSim model can be compared where it differs on purpose: the air density ``rho`` (JSBSim uses
its standard atmosphere) and the gravity ``g_grav`` (JSBSim's is WGS-84 with Earth rotation).
The engine's thrust constant stays the report's g = 9.81 m/s² (``G_THRUST``).
"""

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import fsolve

Vec = NDArray[np.float64]

# Constants of the report (SI)
MASS_KG = 120000.0  # [kg]
CBAR_M = 6.6  # [m] mean aerodynamic chord
LT_M = 24.8  # [m] tail arm, AC of tail to AC of wing-body
S_M2 = 260.0  # [m^2] wing area
ST_M2 = 64.0  # [m^2] tail area
RHO_REPORT = 1.225  # [kg/m^3] the report's constant density
G_THRUST = 9.81  # [m/s^2] the g of F = delta_th m g
INERTIA_KGM2 = MASS_KG * np.array(
    [[40.07, 0.0, -2.0923], [0.0, 64.0, 0.0], [-2.0923, 0.0, 99.92]]
)  # [kg m^2] about the CG, body axes

ALPHA_L0_RAD = np.deg2rad(-11.5)  # [rad] zero-lift angle of the wing-body
ALPHA_SWITCH_RAD = np.deg2rad(14.5)  # [rad] start of the stall polynomial
N_LIFT = 5.5  # [1/rad] wing-body lift slope
A3, A2, A1, A0 = -768.5, 609.2, -155.2, 15.212  # stall polynomial in alpha [rad]
DEPS_DALPHA = 0.25  # downwash gradient


def _fm_to_body(x_fm: float, y_fm: float, z_fm: float) -> Vec:
    """A position in the report's F_M frame (x aft, y right, z up) as body axes [m]."""
    return np.array([-x_fm, y_fm, -z_fm])


R_CG_M = _fm_to_body(0.23 * CBAR_M, 0.0, 0.10 * CBAR_M)
R_AC_M = _fm_to_body(0.12 * CBAR_M, 0.0, 0.0)
R_ENGINES_M = (_fm_to_body(0.0, -7.94, -1.9), _fm_to_body(0.0, 7.94, -1.9))

# Control limits [rad]
AILERON_MAX_RAD = np.deg2rad(25.0)
TAIL_MIN_RAD, TAIL_MAX_RAD = np.deg2rad(-25.0), np.deg2rad(10.0)
RUDDER_MAX_RAD = np.deg2rad(30.0)
THROTTLE_MIN_RAD, THROTTLE_MAX_RAD = np.deg2rad(0.5), np.deg2rad(10.0)


@dataclass(frozen=True)
class Controls:
    """RCAM control positions.

    Attributes
    ----------
    aileron_rad : float
        delta_A [rad], positive rolls left.
    tail_rad : float
        delta_T [rad], positive trailing edge down.
    rudder_rad : float
        delta_R [rad], positive yaws nose left.
    throttle1_rad, throttle2_rad : float
        delta_th of the left and right engine [rad].
    """

    aileron_rad: float
    tail_rad: float
    rudder_rad: float
    throttle1_rad: float
    throttle2_rad: float


@dataclass(frozen=True)
class Loads:
    """Body-axis forces [N] and moments about the CG [N m], aerodynamic and propulsive."""

    force_aero_n: Vec
    force_prop_n: Vec
    moment_aero_nm: Vec
    moment_prop_nm: Vec


def wing_body_lift(alpha_rad: float) -> float:
    """Wing-body lift coefficient with the stall polynomial."""
    if alpha_rad <= ALPHA_SWITCH_RAD:
        return N_LIFT * (alpha_rad - ALPHA_L0_RAD)
    a = alpha_rad
    return A3 * a**3 + A2 * a**2 + A1 * a + A0


def loads(velocity_mps: Vec, rates_rps: Vec, controls: Controls, rho: float) -> Loads:
    """Aerodynamic and engine loads at a body velocity and body rates.

    Parameters
    ----------
    velocity_mps : ndarray, shape (3,)
        Air-relative velocity [u, v, w] in body axes [m/s].
    rates_rps : ndarray, shape (3,)
        Body rates [p, q, r] [rad/s].
    controls : Controls
        Surface and throttle positions.
    rho : float
        Air density [kg/m^3].
    """
    u, v, w = velocity_mps
    va = float(np.linalg.norm(velocity_mps))
    alpha = float(np.arctan2(w, u))
    beta = float(np.arcsin(v / va))
    qbar = 0.5 * rho * va**2

    eps = DEPS_DALPHA * (alpha - ALPHA_L0_RAD)
    alpha_t = alpha - eps + controls.tail_rad + 1.3 * rates_rps[1] * LT_M / va
    cl = wing_body_lift(alpha) + 3.1 * (ST_M2 / S_M2) * alpha_t
    cd = 0.13 + 0.07 * (5.5 * alpha + 0.654) ** 2
    cy = -1.6 * beta + 0.24 * controls.rudder_rad
    f_stab = np.array([-cd * qbar * S_M2, cy * qbar * S_M2, -cl * qbar * S_M2])
    ca, sa = np.cos(alpha), np.sin(alpha)
    c_bs = np.array([[ca, 0.0, -sa], [0.0, 1.0, 0.0], [sa, 0.0, ca]])
    f_aero = c_bs @ f_stab

    k_tail = ST_M2 * LT_M / (S_M2 * CBAR_M)
    eta = np.array(
        [
            -1.4 * beta,
            -0.59 - 3.1 * k_tail * (alpha - eps),
            (1.0 - alpha * 180.0 / (15.0 * np.pi)) * beta,
        ]
    )
    dcm_dx = (CBAR_M / va) * np.array(
        [
            [-11.0, 0.0, 5.0],
            [0.0, -4.03 * ST_M2 * LT_M**2 / (S_M2 * CBAR_M**2), 0.0],
            [1.7, 0.0, -11.5],
        ]
    )
    dcm_du = np.array([[-0.6, 0.0, 0.22], [0.0, -3.1 * k_tail, 0.0], [0.0, 0.0, -0.63]])
    u_surf = np.array([controls.aileron_rad, controls.tail_rad, controls.rudder_rad])
    cm_ac = eta + dcm_dx @ rates_rps + dcm_du @ u_surf
    m_ac = cm_ac * qbar * S_M2 * CBAR_M
    m_aero = m_ac + np.cross(f_aero, R_CG_M - R_AC_M)

    f_prop = np.zeros(3)
    m_prop = np.zeros(3)
    for r_eng, dth in zip(
        R_ENGINES_M, (controls.throttle1_rad, controls.throttle2_rad), strict=True
    ):
        f_eng = np.array([dth * MASS_KG * G_THRUST, 0.0, 0.0])
        f_prop += f_eng
        m_prop += np.cross(r_eng - R_CG_M, f_eng)
    return Loads(f_aero, f_prop, m_aero, m_prop)


def angular_acceleration(
    rates_rps: Vec, moment_nm: Vec, earth_rate_body_rps: Vec | None = None
) -> Vec:
    """Body angular acceleration [rad/s^2], flat earth I^-1 (M - w x I w) by default.

    Parameters
    ----------
    rates_rps : ndarray, shape (3,)
        Body rates relative to the earth [rad/s].
    moment_nm : ndarray, shape (3,)
        Moment about the CG, body axes [N m].
    earth_rate_body_rps : ndarray, shape (3,), optional
        The earth's rotation in body axes [rad/s]. When given, Euler's equation is applied to
        the inertial rates w_i = w + W and the result expressed relative to the rotating earth:
        dw/dt = I^-1 (M - w_i x I w_i) + w x W.
    """
    if earth_rate_body_rps is None:
        return np.linalg.solve(
            INERTIA_KGM2, moment_nm - np.cross(rates_rps, INERTIA_KGM2 @ rates_rps)
        )
    w_i = rates_rps + earth_rate_body_rps
    inertial = np.linalg.solve(INERTIA_KGM2, moment_nm - np.cross(w_i, INERTIA_KGM2 @ w_i))
    return inertial + np.cross(rates_rps, earth_rate_body_rps)


def derivatives(x: Vec, controls: Controls, rho: float, g_grav: float) -> Vec:
    """Flat-earth rigid-body state derivative.

    Parameters
    ----------
    x : ndarray, shape (9,)
        [u, v, w] [m/s], [p, q, r] [rad/s], [phi, theta, psi] [rad].
    controls : Controls
        Surface and throttle positions.
    rho : float
        Air density [kg/m^3].
    g_grav : float
        Gravity [m/s^2].
    """
    vel, rates = x[0:3], x[3:6]
    phi, theta = x[6], x[7]
    ld = loads(vel, rates, controls, rho)
    force = ld.force_aero_n + ld.force_prop_n
    moment = ld.moment_aero_nm + ld.moment_prop_nm
    grav = g_grav * np.array(
        [-np.sin(theta), np.cos(theta) * np.sin(phi), np.cos(theta) * np.cos(phi)]
    )
    vel_dot = force / MASS_KG + grav - np.cross(rates, vel)
    rates_dot = angular_acceleration(rates, moment)
    p, q, r = rates
    euler_dot = np.array(
        [
            p + np.tan(theta) * (q * np.sin(phi) + r * np.cos(phi)),
            q * np.cos(phi) - r * np.sin(phi),
            (q * np.sin(phi) + r * np.cos(phi)) / np.cos(theta),
        ]
    )
    return np.concatenate([vel_dot, rates_dot, euler_dot])


@dataclass(frozen=True)
class Trim:
    """Straight-and-level trim of the reference model (wings level, symmetric throttles)."""

    alpha_rad: float
    tail_rad: float
    throttle_rad: float

    def feasible(self) -> bool:
        """True when tailplane and throttle are inside the report's limits."""
        return bool(
            TAIL_MIN_RAD <= self.tail_rad <= TAIL_MAX_RAD
            and THROTTLE_MIN_RAD <= self.throttle_rad <= THROTTLE_MAX_RAD
            and self.alpha_rad <= ALPHA_SWITCH_RAD + np.deg2rad(5.0)
        )


def trim_level(airspeed_mps: float, rho: float, g_grav: float) -> Trim:
    """Solve u_dot = w_dot = q_dot = 0 for level flight (theta = alpha), unconstrained controls.

    Parameters
    ----------
    airspeed_mps : float
        True airspeed [m/s].
    rho : float
        Air density [kg/m^3].
    g_grav : float
        Gravity [m/s^2].
    """

    def residual(z: Vec) -> Vec:
        alpha, tail, dth = z
        x = np.array(
            [airspeed_mps * np.cos(alpha), 0.0, airspeed_mps * np.sin(alpha), 0, 0, 0, 0, alpha, 0]
        )
        c = Controls(0.0, float(tail), 0.0, float(dth), float(dth))
        xd = derivatives(x, c, rho, g_grav)
        return np.array([xd[0], xd[2], xd[4] * 100.0])

    sol, _, ier, msg = fsolve(residual, np.array([0.0, -0.1, 0.08]), full_output=True, xtol=1e-12)
    if ier != 1:
        raise RuntimeError(f"reference trim failed at {airspeed_mps} m/s, rho {rho}: {msg}")
    return Trim(float(sol[0]), float(sol[1]), float(sol[2]))
