"""The route a bands avoidance leaves and hands back to, and the traffic it is computed against.

**The route** is what the ownship was flying when the avoidance began: its course over ground,
a point of its line and its altitude. The return to it flies the course ψ_r − atan(x / L)
(carrot chasing: the bearing of a point L ahead on the line, L the distance of 30 s of flight,
x the distance right of the line), at most 30° off ψ_r.

**The traffic** is the perception's tracks within the detection range, each predicted with its
own velocity to the ownship's time: the planner never sees intruder truth.
"""

import math
from dataclasses import dataclass

import numpy as np

from harness.geometry import wrap_2pi
from harness.plan.base import Perception
from harness.world.state import AircraftState

RETURN_LOOKAHEAD_S = 30.0  # [s] the return aims this far ahead along the route's line
RETURN_MAX_DEG = 30.0  # the return's largest intercept angle [deg]


@dataclass(frozen=True)
class Route:
    """The route of an avoidance.

    Attributes
    ----------
    course_rad : float
        ψ_r, its course over ground, clockwise from north [rad].
    origin_en_m : numpy.ndarray
        A point of its line, ENU (east, north) [m], shape (2,).
    altitude_m : float
        Its altitude MSL [m].
    """

    course_rad: float
    origin_en_m: np.ndarray
    altitude_m: float

    @classmethod
    def of(cls, own: AircraftState) -> "Route":
        """The route the ownship flies now."""
        return cls(own.course_rad, np.array(own.pos_enu_m[:2], dtype=float), own.alt_msl_m)

    def cross_track_m(self, own: AircraftState) -> float:
        """Signed distance right of the route's line [m]."""
        c = self.course_rad
        d = np.asarray(own.pos_enu_m[:2], dtype=float) - self.origin_en_m
        return float(d[0] * math.cos(c) - d[1] * math.sin(c))

    def intercept_course_rad(self, own: AircraftState) -> float:
        """The course back onto the line: ψ_r − atan(x / L), within ±``RETURN_MAX_DEG`` [rad]."""
        lookahead_m = RETURN_LOOKAHEAD_S * max(own.ground_speed_mps, 1.0)
        bound = math.radians(RETURN_MAX_DEG)
        offset = min(max(-math.atan2(self.cross_track_m(own), lookahead_m), -bound), bound)
        return wrap_2pi(self.course_rad + offset)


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
