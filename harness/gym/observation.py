"""What a learned policy sees: the ownship's own state against its route, and the nearest
tracks relative to it — from the station's tracks, never intruder truth.

The observation is one flat ``float32`` vector, :data:`OWN_FEATURES` first, then
``tracks`` slots of :data:`TRACK_FEATURES` each, nearest track first (by horizontal range);
a slot without a track is all zeros (its ``present`` is 0). Units are SI: metres, metres per
second, radians, seconds. Each feature is clipped to the bounds of
:func:`observation_bounds`.

Own features, against the *route* (:class:`harness.plan.route.Route`: the course, line
and altitude the ownship flew at the start of the episode):

- ``ground_speed_mps`` [m/s]; ``vertical_speed_mps`` [m/s], up positive;
- ``course_offset_rad``: course over ground less the route's course, in (−π, π], right
  positive [rad];
- ``cross_track_m``: distance right of the route's line [m];
- ``altitude_offset_m``: altitude above the route's altitude [m].

Track features, each track predicted with its own velocity to the ownship's time:

- ``present``: 1 for a track, 0 for an empty slot;
- ``range_m``: horizontal range [m]; ``bearing_rad``: its bearing less the ownship's course,
  in (−π, π], right positive [rad];
- ``rel_along_mps``, ``rel_right_mps``, ``rel_up_mps``: its velocity less the ownship's, along
  the ownship's course, to its right and up [m/s];
- ``altitude_difference_m``: its height less the ownship's [m];
- ``cpa_distance_m``: the 3-D distance at the closest point of approach, eq. (14) [m];
- ``tau_s``: the time to it, eq. (16) [s], negative once past.
"""

import math

import numpy as np

from harness.detect.cpa import cpa_from_relative
from harness.geometry import wrap_pi
from harness.plan.base import Perception
from harness.plan.route import Route
from harness.world.state import AircraftState

OWN_FEATURES = (
    "ground_speed_mps",
    "vertical_speed_mps",
    "course_offset_rad",
    "cross_track_m",
    "altitude_offset_m",
)
TRACK_FEATURES = (
    "present",
    "range_m",
    "bearing_rad",
    "rel_along_mps",
    "rel_right_mps",
    "rel_up_mps",
    "altitude_difference_m",
    "cpa_distance_m",
    "tau_s",
)
_OWN_BOUND = (400.0, 100.0, math.pi, 1.0e5, 1.0e4)
_TRACK_LOW = (0.0, 0.0, -math.pi, -1000.0, -1000.0, -200.0, -1.0e4, 0.0, -1.0e4)
_TRACK_HIGH = (1.0, 1.0e5, math.pi, 1000.0, 1000.0, 200.0, 1.0e4, 1.0e5, 1.0e4)


def feature_names(tracks: int) -> list[str]:
    """The name of each element of the observation vector, in order."""
    names = list(OWN_FEATURES)
    for i in range(tracks):
        names += [f"track{i}.{f}" for f in TRACK_FEATURES]
    return names


def observation_bounds(tracks: int) -> tuple[np.ndarray, np.ndarray]:
    """The observation's lower and upper bounds, ``float32`` of shape
    ``(len(OWN_FEATURES) + tracks × len(TRACK_FEATURES),)``."""
    low = [-b for b in _OWN_BOUND] + list(_TRACK_LOW) * tracks
    high = list(_OWN_BOUND) + list(_TRACK_HIGH) * tracks
    return np.array(low, dtype=np.float32), np.array(high, dtype=np.float32)


def observe(own: AircraftState, perception: Perception, route: Route, tracks: int) -> np.ndarray:
    """The observation vector (see the module docstring)."""
    course = own.course_rad
    v = np.asarray(own.vel_enu_mps, dtype=float)
    own_part = [
        own.ground_speed_mps,
        float(v[2]),
        wrap_pi(course - route.course_rad),
        route.cross_track_m(own),
        own.alt_msl_m - route.altitude_m,
    ]
    out = np.zeros(len(OWN_FEATURES) + tracks * len(TRACK_FEATURES), dtype=np.float64)
    out[: len(OWN_FEATURES)] = own_part
    if perception.tracks and tracks:
        p_own = np.asarray(own.pos_enu_m, dtype=float)
        pos = np.array([t.pos_enu_m + t.vel_enu_mps * (own.t_s - t.t_s) for t in perception.tracks])
        rel_p = pos - p_own
        rel_v = np.array([t.vel_enu_mps for t in perception.tracks]) - v
        rng = np.hypot(rel_p[:, 0], rel_p[:, 1])
        order = np.argsort(rng, kind="stable")[:tracks]
        cpa = cpa_from_relative(rel_p[order], rel_v[order])
        s, c = math.sin(course), math.cos(course)
        for slot, i in enumerate(order):
            bearing = math.atan2(rel_p[i, 0], rel_p[i, 1])
            row = (
                1.0,
                rng[i],
                wrap_pi(bearing - course),
                rel_v[i, 0] * s + rel_v[i, 1] * c,
                rel_v[i, 0] * c - rel_v[i, 1] * s,
                rel_v[i, 2],
                rel_p[i, 2],
                cpa.miss_distance_m[slot],
                cpa.tau_s[slot],
            )
            k = len(OWN_FEATURES) + slot * len(TRACK_FEATURES)
            out[k : k + len(TRACK_FEATURES)] = row
    low, high = observation_bounds(tracks)
    return np.clip(out, low, high).astype(np.float32)
