"""When a threat is behind: the time to the closest approach and the clear test, shared by
every planner's threat bookkeeping."""

import numpy as np

from harness.geometry import time_of_closest_approach_s
from harness.tracks.track import Track
from harness.world.state import AircraftState

__all__ = ["clear_of", "tau_s"]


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
