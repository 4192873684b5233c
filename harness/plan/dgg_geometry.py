"""The geometry of differential geometric guidance: eqs. (25)–(26), the influence factor,
the predicted miss of a smoothed turn, the time to the closest approach and the clear test."""

import math
from collections.abc import Callable

import numpy as np

from harness.geometry import time_of_closest_approach_s
from harness.tracks.track import Track
from harness.world.state import AircraftState


def dgg_heading_change(d_safe_m: float, range_m: float) -> float:
    """ψ of eq. (25): the angle between the line of sight and the tangent to the safety
    circle of radius ``d_safe_m`` seen from ``range_m`` [rad]."""
    return 2.0 * math.atan(d_safe_m / range_m)


def influence_factor(own_vel_mps: np.ndarray, intruder_vel_mps: np.ndarray) -> float:
    """ρ = |V_r| / (2 |V_own|) (see the module docstring), horizontal components."""
    v_own = float(np.hypot(own_vel_mps[0], own_vel_mps[1]))
    v_rel = float(np.hypot(*(np.asarray(intruder_vel_mps[:2]) - np.asarray(own_vel_mps[:2]))))
    return v_rel / (2.0 * max(v_own, 1e-6))


HeadingProfileFn = Callable[[AircraftState, float, float], Callable[[np.ndarray], np.ndarray]]
"""Given the ownship's state, a further heading change [rad] and the heading-rate bound
[rad/s], the course over ground [rad] the pilot would fly (vectorised over times [s])."""


def predicted_miss_m(
    own: AircraftState,
    track: Track,
    heading: Callable[[np.ndarray], np.ndarray],
    horizon_s: float,
    step_s: float = 0.25,
) -> float:
    """Closest predicted horizontal distance [m] between the ownship flying the course
    profile ``heading(t)`` [rad] at its present ground speed and the intruder's track
    extrapolated at constant velocity, over ``horizon_s`` [s] from ``own.t_s``."""
    t = own.t_s + np.arange(0.0, horizon_s + step_s, step_s)
    psi = heading(t)
    v = own.ground_speed_mps
    own_xy = np.asarray(own.pos_enu_m[:2]) + np.cumsum(
        np.stack([v * np.sin(psi), v * np.cos(psi)], axis=1) * step_s, axis=0
    )
    dt = (t - track.t_s)[:, None]
    intr_xy = np.asarray(track.pos_enu_m[:2]) + dt * np.asarray(track.vel_enu_mps[:2])
    return float(np.min(np.linalg.norm(intr_xy - own_xy, axis=1)))


def tau_s(own: AircraftState, track: Track) -> float:
    """Time to the closest approach from now, eq. (16) [s] (negative: behind)."""
    rel_p = track.pos_enu_m - own.pos_enu_m - track.vel_enu_mps * (track.t_s - own.t_s)
    return float(time_of_closest_approach_s(rel_p, track.vel_enu_mps - own.vel_enu_mps))


def clear_of(own: AircraftState, track: Track, d_safe_m: float) -> bool:
    """The closest approach is behind and the range is opening past D_safe."""
    rel_p = track.pos_enu_m - own.pos_enu_m
    rel_v = track.vel_enu_mps - own.vel_enu_mps
    opening = float(rel_p @ rel_v) > 0.0
    return opening and float(np.linalg.norm(rel_p)) > d_safe_m
