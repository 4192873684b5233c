"""Flying a path by: the path being flown, when a waypoint counts as passed, the carrot on the
leg, the crab that holds a course in wind, and a 3-D path's altitude knots.

The plan follower (:mod:`harness.pilots.follower`) steers with these at each sense-and-avoid
tick: a heading step onto each leg's bearing, the turn onto the next leg started where it ends
on that leg (a fly-by corner), and a step towards a point ahead on the leg (carrot chasing)
when the aircraft has drifted off it.
"""

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from harness.geometry import crab_angle_rad
from harness.plan.base import PathTarget
from harness.smooth.limits import HeadingLimits
from harness.smooth.path import bearing_rad
from harness.world.frames import EnuFrame
from harness.world.limits import AircraftLimits
from harness.world.state import AircraftState

# (course of the leg, course of the next, heading-rate bound) → how far before the waypoint
# the turn onto the next leg starts [m].
CornerLeadFn = Callable[[float, float, float | None], float]


def heading_limits(
    limits: AircraftLimits, airspeed_mps: float, heading_rate_radps: float | None
) -> HeadingLimits:
    """The smoother's heading limits: a heading-rate bound (eq. 37) and the aircraft's roll
    and roll-rate limits (eqs. 75–78), at an airspeed [m/s]."""
    return HeadingLimits(
        airspeed_mps=max(airspeed_mps, 1.0),
        heading_rate_max_rps=heading_rate_radps,
        roll_max_rad=limits.roll_max_rad,
        roll_rate_max_rps=limits.roll_rate_max_rps,
    )


def heading_for(own: AircraftState, course_rad: float) -> float:
    """The heading [rad] that holds ``course_rad`` over ground in the aircraft's wind (the
    course itself in calm air or without air data)."""
    w = own.wind_enu_mps
    if w is None or not (w[0] or w[1]):
        return course_rad
    air = np.asarray(own.vel_enu_mps[:2]) - w[:2]
    return course_rad + crab_angle_rad(course_rad, w[:2], float(np.hypot(air[0], air[1])))


@dataclass
class ActivePath:
    """The path being flown: its waypoints and the leg the aircraft is on."""

    waypoints_enu_m: np.ndarray  # (K, 2 or 3)
    times_s: np.ndarray | None
    rate_radps: float | None  # heading-rate bound; None: the roll limits alone
    leg: int = 0
    prev_en_m: np.ndarray | None = None
    lead_m: float | None = None  # where the turn onto the next leg starts, before the waypoint
    altitudes_m: np.ndarray | None = None  # (K,) MSL [m] of a path with heights, else None


def carrot_en_m(
    own: AircraftState, pos: np.ndarray, path: ActivePath, lookahead_s: float
) -> np.ndarray:
    """The point on the leg ``lookahead_s`` [s] of flight ahead of the aircraft's foot on it,
    or the waypoint when that is closer (carrot chasing) [m]."""
    target = path.waypoints_enu_m[path.leg, :2]
    a = path.prev_en_m if path.prev_en_m is not None else pos
    leg = target - a
    length = float(np.hypot(*leg))
    if length < 1e-6:
        return target
    u = leg / length
    ahead = float((pos - a) @ u) + lookahead_s * max(own.ground_speed_mps, 1.0)
    result: np.ndarray = target if ahead >= length else a + ahead * u
    return result


def passed_waypoint(
    pos: np.ndarray, path: ActivePath, reach_m: float, corner_lead_m: CornerLeadFn
) -> bool:
    """The aircraft is past the current waypoint, or close enough to it that the turn onto
    the next leg should start (a fly-by: ``corner_lead_m`` of the two legs' courses, computed
    once per waypoint and kept on the path), or within ``reach_m`` [m] of the last one."""
    wp = path.waypoints_enu_m[:, :2]
    target = wp[path.leg]
    a = path.prev_en_m if path.prev_en_m is not None else pos
    leg = target - a
    length = float(np.hypot(*leg))
    if length < 1e-6 or float((pos - a) @ leg) >= length * length:
        return True
    distance = float(np.hypot(*(target - pos)))
    if path.leg + 1 >= len(wp):
        return distance < reach_m
    if path.lead_m is None:
        path.lead_m = corner_lead_m(
            bearing_rad(a, target), bearing_rad(target, wp[path.leg + 1]), path.rate_radps
        )
    return distance < max(reach_m, path.lead_m)


def path_altitudes_m(target: PathTarget, wp: np.ndarray, frame: EnuFrame) -> np.ndarray | None:
    """Altitudes MSL of a path's waypoints [m], shape (K,): as the plan gives them, or from
    3-D waypoints' ENU heights through the frame; None for a 2-D path."""
    if target.altitudes_msl_m is not None:
        return np.asarray(target.altitudes_msl_m, dtype=float)
    if wp.shape[1] == 3:
        return np.array([frame.to_geodetic(p)[2] for p in wp])
    return None


def path_knots(own: AircraftState, path: ActivePath) -> tuple[tuple[float, float], ...]:
    """(time [s], altitude MSL [m]) of the remaining waypoints of a path with heights, at
    the plan's times or paced by the ground speed."""
    assert path.altitudes_m is not None
    rest = path.waypoints_enu_m[path.leg :]
    if path.times_s is not None:
        times = path.times_s[path.leg :]
    else:
        pts = np.vstack([np.asarray(own.pos_enu_m[:2]), rest[:, :2]])
        dist = np.cumsum(np.hypot(*np.diff(pts, axis=0).T))
        times = own.t_s + dist / max(own.ground_speed_mps, 1.0)
    alts = path.altitudes_m[path.leg :]
    return tuple((float(t), float(h)) for t, h in zip(times, alts, strict=True))
