"""The route a bands avoidance leaves and hands back to, and the traffic it is computed against.

**The route** (:class:`harness.plan.route.Route`) is what the ownship was flying when the
avoidance began — the active leg of the pilot's waypoints, or its present track without
them: a course over ground, a point of its line and an altitude.

**The traffic** is the perception's tracks within the detection range, each predicted with its
own velocity to the ownship's time: the planner never sees intruder truth.
"""

import math
from dataclasses import dataclass

import numpy as np

from harness.plan.base import Perception
from harness.plan.route import RETURN_LOOKAHEAD_S, RETURN_MAX_DEG, Route
from harness.world.state import AircraftState


@dataclass(frozen=True)
class Traffic:
    """Perceived intruders at the ownship's time.

    Attributes
    ----------
    pos_enu_m, vel_enu_mps : numpy.ndarray
        Positions [m] and velocities [m/s], ENU, shape (N, 3).
    icaos : tuple[int, ...]
        Their ICAO addresses.
    """

    pos_enu_m: np.ndarray
    vel_enu_mps: np.ndarray
    icaos: tuple[int, ...]


def perceived_traffic(
    own: AircraftState, perception: Perception, detection_range_m: float
) -> Traffic:
    """The tracks within ``detection_range_m`` [m] horizontally, predicted to ``own.t_s``."""
    pos, vel, icaos = [], [], []
    for track in perception.tracks:
        p = track.pos_enu_m + track.vel_enu_mps * (own.t_s - track.t_s)
        if math.hypot(p[0] - own.pos_enu_m[0], p[1] - own.pos_enu_m[1]) <= detection_range_m:
            pos.append(p)
            vel.append(track.vel_enu_mps)
            icaos.append(track.icao)
    if not pos:
        return Traffic(np.zeros((0, 3)), np.zeros((0, 3)), ())
    return Traffic(np.array(pos, dtype=float), np.array(vel, dtype=float), tuple(icaos))


__all__ = ["RETURN_LOOKAHEAD_S", "RETURN_MAX_DEG", "Route", "Traffic", "perceived_traffic"]
