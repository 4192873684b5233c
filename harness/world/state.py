"""Typed snapshots of an aircraft's state and control positions, SI units, ENU frame."""

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True, slots=True)
class Controls:
    """Control-surface and throttle positions as the FDM reports them.

    Attributes
    ----------
    aileron_rad : float
        Right-aileron deflection [rad], JSBSim sign (positive trailing edge down).
    elevator_rad : float
        Elevator (or tailplane) deflection [rad], positive trailing edge down.
    rudder_rad : float
        Rudder deflection [rad], positive trailing edge left.
    throttle_norm : tuple[float, ...]
        Throttle position of each engine, 0…1.
    """

    aileron_rad: float
    elevator_rad: float
    rudder_rad: float
    throttle_norm: tuple[float, ...]


@dataclass(frozen=True, slots=True)
class AircraftState:
    """The true state of one aircraft at one instant.

    Attributes
    ----------
    t_s : float
        Simulation time [s].
    pos_enu_m : numpy.ndarray
        Position in the scenario's local ENU frame [m], shape (3,): east, north, up.
    vel_enu_mps : numpy.ndarray
        Inertial velocity in ENU [m/s], shape (3,).
    lat_deg, lon_deg : float
        Geodetic latitude and longitude (WGS-84) [deg].
    alt_msl_m : float
        Altitude above mean sea level [m].
    roll_rad, pitch_rad : float
        Euler roll φ and pitch θ [rad].
    heading_rad : float
        True heading ψ, clockwise from north, in [0, 2π) [rad].
    rates_radps : numpy.ndarray
        Body rates [p, q, r] [rad/s], shape (3,).
    airspeed_mps : float
        True airspeed [m/s].
    alpha_rad, beta_rad : float
        Angle of attack and sideslip [rad].
    controls : Controls
        Surface and throttle positions.
    """

    t_s: float
    pos_enu_m: np.ndarray
    vel_enu_mps: np.ndarray
    lat_deg: float
    lon_deg: float
    alt_msl_m: float
    roll_rad: float
    pitch_rad: float
    heading_rad: float
    rates_radps: np.ndarray
    airspeed_mps: float
    alpha_rad: float
    beta_rad: float
    controls: Controls

    @property
    def ground_speed_mps(self) -> float:
        """Horizontal speed over ground [m/s]."""
        return float(np.hypot(self.vel_enu_mps[0], self.vel_enu_mps[1]))

    @property
    def course_rad(self) -> float:
        """Course over ground, clockwise from north, in [0, 2π) [rad]."""
        return float(np.arctan2(self.vel_enu_mps[0], self.vel_enu_mps[1]) % (2.0 * np.pi))
