"""The flatness-smoothed path through waypoints: the ground track a perfect follower flies.

A heading change Δψ flown as the smoother shapes it (one step, eqs. 29–37, its settling time
from the roll and roll-rate limits of eqs. 75–78) moves the aircraft, at ground speed V, by

    D = ∫₀^{t_s} V (sin ψ*(t), cos ψ*(t)) dt        (east, north).

:func:`turn_track_m` samples that turn; :func:`corner_lead_m` is how far before a waypoint
the turn onto the next leg must start for it to end on that leg (a fly-by);
:func:`smoothed_path_m` chains the two into the desired ground track through a list of
waypoints — the straight legs and their smoothed corners, the path the plan follower's
references fly when the aircraft tracks them exactly (thesis Fig. 6.4's green line).
"""

import math

import numpy as np

from harness.geometry import wrap_pi
from harness.smooth.basis import Component, Shape
from harness.smooth.limits import HeadingLimits
from harness.smooth.reference import ScalarReference
from harness.smooth.superpose import superpose

TURN_DT_S = 0.05  # [s] sampling of a smoothed turn
_NO_TURN_RAD = math.radians(0.5)  # smaller heading changes are flown as no turn
_REVERSAL_RAD = math.radians(175.0)  # larger ones have no fly-by


def bearing_rad(a_en_m: np.ndarray, b_en_m: np.ndarray) -> float:
    """Bearing from a to b (east, north [m]), clockwise from north [rad]."""
    return math.atan2(float(b_en_m[0] - a_en_m[0]), float(b_en_m[1] - a_en_m[1]))


def turn_track_m(
    from_rad: float, change_rad: float, limits: HeadingLimits, speed_mps: float
) -> np.ndarray:
    """The ground track of one smoothed heading change, from the origin.

    Parameters
    ----------
    from_rad : float
        Heading before the turn [rad].
    change_rad : float
        Heading change [rad].
    limits : HeadingLimits
        The smoother's limits (they set the settling time).
    speed_mps : float
        Ground speed [m/s].

    Returns
    -------
    numpy.ndarray
        Positions (east, north) relative to the turn's start, every ``TURN_DT_S`` until the
        turn is done, shape (N, 2) [m]; the first row is the origin.
    """
    ts = max(limits.step_settling(change_rad), 1e-3)
    ref = superpose(
        ScalarReference(from_rad, (), "heading_rad"),
        [Component(Shape.STEP, 0.0, change_rad, ts)],
        limits.ratios,
        0.0,
        limits.keeps,
    )
    psi = ref.eval(np.arange(0.0, ref.end_s + TURN_DT_S, TURN_DT_S)).value
    step = speed_mps * TURN_DT_S * np.column_stack([np.sin(psi), np.cos(psi)])
    return np.vstack([np.zeros((1, 2)), np.cumsum(step[:-1], axis=0)])


def corner_lead_m(
    from_rad: float, to_rad: float, limits: HeadingLimits, speed_mps: float, floor_m: float
) -> float:
    """How far before a waypoint the turn from one leg's course onto the next must start
    for the smoothed turn to end on the next leg [m], at least ``floor_m``.

    The turn moves the aircraft by D; started L before the waypoint W on the old leg (unit
    vector u₁), it ends on the new leg (u₂) through W when u₂ × (D − L u₁) = 0, so
    L = (u₂ × D)/(u₂ × u₁).
    """
    change = wrap_pi(to_rad - from_rad)
    if abs(change) < _NO_TURN_RAD or abs(change) > _REVERSAL_RAD:
        return floor_m
    d = turn_track_m(from_rad, change, limits, speed_mps)[-1]
    u1 = np.array([math.sin(from_rad), math.cos(from_rad)])
    u2 = np.array([math.sin(to_rad), math.cos(to_rad)])
    return max(floor_m, _cross(u2, d) / _cross(u2, u1))


def smoothed_path_m(
    start_en_m: np.ndarray,
    course_rad: float,
    waypoints_en_m: np.ndarray,
    limits: HeadingLimits,
    speed_mps: float,
    floor_m: float,
    first_turn_m: np.ndarray | None = None,
) -> np.ndarray:
    """The desired ground track through waypoints, flown by at their smoothed corners.

    From ``start_en_m`` on ``course_rad``: the smoothed turn onto the bearing of the first
    waypoint, then each leg straight to where its corner's turn starts
    (:func:`corner_lead_m` before the waypoint) and the turn onto the next leg; the last
    waypoint is flown to.

    Parameters
    ----------
    start_en_m : numpy.ndarray
        Start (east, north), shape (2,) [m].
    course_rad : float
        Course at the start [rad].
    waypoints_en_m : numpy.ndarray
        Waypoints (east, north), shape (K, 2) [m].
    limits : HeadingLimits
        The smoother's heading limits.
    speed_mps : float
        Ground speed [m/s].
    floor_m : float
        Smallest lead of a corner (the follower's waypoint reach) [m].
    first_turn_m : numpy.ndarray | None
        The track of the turn onto the first leg, shape (N, 2) [m], from ``start_en_m``
        (ending on ``course_rad``), when the heading reference flying it is known (a turn
        begun before this path adds to it); None: one smoothed turn from ``course_rad``
        onto the bearing of the first waypoint.

    Returns
    -------
    numpy.ndarray
        The track as a polyline, shape (M, 2) [m].
    """
    wp = np.asarray(waypoints_en_m, dtype=float).reshape(-1, 2)
    pos = np.asarray(start_en_m, dtype=float)[:2]
    parts = [pos[None, :]]
    if first_turn_m is not None:
        parts.append(np.asarray(first_turn_m, dtype=float).reshape(-1, 2))
    else:
        change = wrap_pi(bearing_rad(pos, wp[0]) - course_rad)
        if abs(change) >= _NO_TURN_RAD:
            parts.append(pos + turn_track_m(course_rad, change, limits, speed_mps)[1:])
    leg_from = np.asarray(start_en_m, dtype=float)[:2]
    for k in range(len(wp)):
        leg = bearing_rad(leg_from, wp[k])
        if k + 1 == len(wp):
            parts.append(wp[k][None, :])
            break
        nxt = bearing_rad(wp[k], wp[k + 1])
        lead = corner_lead_m(leg, nxt, limits, speed_mps, floor_m)
        turn_start = wp[k] - lead * np.array([math.sin(leg), math.cos(leg)])
        parts.append(turn_start[None, :])
        change = wrap_pi(nxt - leg)
        if abs(change) >= _NO_TURN_RAD:
            parts.append(turn_start + turn_track_m(leg, change, limits, speed_mps)[1:])
        leg_from = wp[k]
    return np.vstack(parts)


def _cross(x: np.ndarray, y: np.ndarray) -> float:
    return float(x[0] * y[1] - x[1] * y[0])
