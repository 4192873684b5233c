"""Typed snapshots of an aircraft's state and control positions, SI units, ENU frame."""

from dataclasses import dataclass, fields
from operator import attrgetter
from typing import Any, Protocol

import numpy as np

from harness.geometry import wrap_2pi
from harness.values import fast_init


@fast_init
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


@fast_init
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
    climb_mps : float | None
        Vertical speed along the local vertical, the rate of ``alt_msl_m`` [m/s]; None for
        hand-made states, whose ENU up velocity stands in. Far from the scenario origin the
        ENU up axis leans away from the local vertical (0.15° at 17 km), so the ENU up
        velocity of a level aircraft is not zero: use :attr:`vertical_speed_mps` for climb.
    density_kgm3 : float | None
        Air density at the aircraft, as JSBSim's atmosphere computes it [kg/m³]; None for
        hand-made states.
    wind_enu_mps : numpy.ndarray | None
        Velocity of the air mass at the aircraft in ENU (steady wind, gusts and turbulence)
        [m/s], shape (3,); None for hand-made states (calm air).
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
    climb_mps: float | None = None
    density_kgm3: float | None = None
    wind_enu_mps: np.ndarray | None = None

    def with_wind(self, wind_enu_mps: np.ndarray | None) -> "AircraftState":
        """This state with another air-mass velocity: ``dataclasses.replace(self,
        wind_enu_mps=...)`` at half its cost (a sense-and-avoid tick's wind estimate)."""
        return AircraftState(*_ALL_BUT_WIND(self), wind_enu_mps)  # type: ignore[call-arg]

    @property
    def vertical_speed_mps(self) -> float:
        """Rate of climb along the local vertical [m/s] (the ENU up velocity if unknown)."""
        return float(self.vel_enu_mps[2]) if self.climb_mps is None else self.climb_mps

    @property
    def wind_mps(self) -> np.ndarray:
        """The air mass's velocity in ENU [m/s], shape (3,) (zero when unknown)."""
        return np.zeros(3) if self.wind_enu_mps is None else self.wind_enu_mps

    @property
    def air_velocity_enu_mps(self) -> np.ndarray:
        """Velocity relative to the air mass in ENU [m/s], shape (3,): ground minus wind."""
        return np.asarray(self.vel_enu_mps) - self.wind_mps

    @property
    def ground_speed_mps(self) -> float:
        """Horizontal speed over ground [m/s]."""
        return float(np.hypot(self.vel_enu_mps[0], self.vel_enu_mps[1]))

    @property
    def course_rad(self) -> float:
        """Course over ground, clockwise from north, in [0, 2π) [rad]."""
        return wrap_2pi(float(np.arctan2(self.vel_enu_mps[0], self.vel_enu_mps[1])))


_STATE_FIELDS = tuple(f.name for f in fields(AircraftState))
assert _STATE_FIELDS[-1] == "wind_enu_mps"  # with_wind passes the others in order
_ALL_BUT_WIND = attrgetter(*_STATE_FIELDS[:-1])


def kinematic_state(
    t_s: float,
    pos_enu_m: "np.ndarray | list[float] | tuple[float, ...]",
    vel_enu_mps: "np.ndarray | list[float] | tuple[float, ...]",
    frame: "GeodeticFrame | None" = None,
    **fields: Any,
) -> AircraftState:
    """A state from position and velocity alone: wings level, heading along the velocity,
    true airspeed |v| (no wind), controls neutral — for feeding the sensing and detection
    code with hand-made traffic.

    Parameters
    ----------
    t_s : float
        Time [s].
    pos_enu_m, vel_enu_mps : array_like
        ENU position [m] and velocity [m/s], shape (3,).
    frame : GeodeticFrame | None
        The scenario frame, for the geodetic position (NaN latitude and longitude and the
        ENU up as altitude without one).
    **fields
        Any other ``AircraftState`` field to set.
    """
    pos = np.asarray(pos_enu_m, dtype=float)
    vel = np.asarray(vel_enu_mps, dtype=float)
    if frame is not None:
        lat, lon, alt = frame.to_geodetic(pos)
    else:
        lat, lon, alt = float("nan"), float("nan"), float(pos[2])
    values: dict[str, Any] = {
        "t_s": t_s,
        "pos_enu_m": pos,
        "vel_enu_mps": vel,
        "lat_deg": lat,
        "lon_deg": lon,
        "alt_msl_m": alt,
        "roll_rad": 0.0,
        "pitch_rad": 0.0,
        "heading_rad": wrap_2pi(float(np.arctan2(vel[0], vel[1]))),
        "rates_radps": np.zeros(3),
        "airspeed_mps": float(np.linalg.norm(vel)),
        "alpha_rad": 0.0,
        "beta_rad": 0.0,
        "controls": Controls(0.0, 0.0, 0.0, (0.0,)),
    }
    values.update(fields)
    return AircraftState(**values)


class GeodeticFrame(Protocol):
    """What :func:`kinematic_state` needs of a frame (``harness.world.frames.EnuFrame``)."""

    def to_geodetic(self, enu_m: np.ndarray) -> tuple[float, float, float]:
        """ENU [m] to (lat [deg], lon [deg], altitude [m])."""
        ...
