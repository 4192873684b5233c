"""A path's course as one flatness reference: the timed trajectory a path tracker flies.

:func:`~harness.smooth.path.smoothed_path_m` chains each corner's smoothed turn after the one
before; corners closer together than a turn needs are then flown one after the other, and
the aircraft cannot keep up. Here the whole path becomes one course reference ψ*(t) (eq. 29,
critically damped steps of eqs. 29–37): the turn from the course in force onto the bearing of
the first waypoint, then, for each corner, a step from the leg's course onto the next leg's,
started when the ground track flown so far is the corner's lead (:func:`corner_lead_m`)
short of the waypoint. A corner whose turn would start before the turn before it has begun
starts with it: the two steps superpose (eq. 29 is linear), the later one stretched until
the sum keeps the roll and roll-rate limits (eqs. 75–78, :func:`superpose`), so corners the
turn radius does not allow are merged into one turn that it does. Flown at the ground speed V
from the aircraft's position, the reference is the desired trajectory,

    p*(t) = p₀ + ∫ V (sin ψ*, cos ψ*) dt        (east, north),

which passes each waypoint at its corner's distance (off by what a merged turn leaves) and
ends where p* passes the last one. A timed trajectory: position, course, turn rate and its
derivatives at every instant, the feed-forward of a tracker.
"""

import math
from dataclasses import dataclass

import numpy as np

from harness.geometry import wrap_pi
from harness.smooth.basis import Component, Shape
from harness.smooth.limits import HeadingLimits
from harness.smooth.path import TURN_DT_S, bearing_rad, corner_lead_m
from harness.smooth.reference import ScalarReference
from harness.smooth.superpose import superpose, truncated

_NO_TURN_RAD = math.radians(0.5)  # smaller course changes are flown as no turn
_MIN_GAP_S = 1e-3  # [s] a merged corner starts this long after the one before


@dataclass(frozen=True)
class TimedPath:
    """A path's course reference and the trajectory it flies.

    Attributes
    ----------
    course : ScalarReference
        ψ*(t), the course over ground [rad] (unwrapped), with its derivatives.
    t_s : numpy.ndarray
        Times of the trajectory's samples, every ``TURN_DT_S`` from the start [s], shape (N,).
    track_en_m : numpy.ndarray
        p*(t), east and north [m], shape (N, 2); the last sample is where p* passes the
        last waypoint.
    speed_mps : float
        The ground speed it is flown at [m/s].
    merged : int
        Corners whose turn started before the one before had ended (closer than a turn
        needs). Merged turns end off the next leg (the S-bend of a jog is shallower than its
        two corners), parallel to it: the trajectory passes the later waypoints off by as
        much (5 m for a 45° jog of 28 m at an 80 m turn radius).
    """

    course: ScalarReference
    t_s: np.ndarray
    track_en_m: np.ndarray
    speed_mps: float
    merged: int


def fly_course(
    course: ScalarReference, t0_s: float, t1_s: float, start_en_m: np.ndarray, speed_mps: float
) -> tuple[np.ndarray, np.ndarray]:
    """The ground track of a course reference flown at ``speed_mps`` [m/s] from
    ``start_en_m`` [m] at ``t0_s`` to ``t1_s`` [s]: times, shape (N,), and positions, shape
    (N, 2), every ``TURN_DT_S`` (trapezoidal)."""
    n = max(math.ceil((t1_s - t0_s) / TURN_DT_S), 1)
    t = t0_s + TURN_DT_S * np.arange(n + 1)
    psi = course.eval(t).value
    rate = speed_mps * np.column_stack([np.sin(psi), np.cos(psi)])
    step = 0.5 * (rate[1:] + rate[:-1]) * TURN_DT_S
    start = np.asarray(start_en_m, dtype=float)[:2]
    pos = start + np.vstack([np.zeros((1, 2)), np.cumsum(step, axis=0)])
    return t, pos


def timed_path(
    course_now: ScalarReference,
    t0_s: float,
    start_en_m: np.ndarray,
    waypoints_en_m: np.ndarray,
    limits: HeadingLimits,
    speed_mps: float,
    floor_m: float,
) -> TimedPath:
    """The course reference through ``waypoints_en_m`` and its trajectory (module docstring).

    Parameters
    ----------
    course_now : ScalarReference
        The course reference in force [rad]; its part under way at ``t0_s`` is kept (a turn
        begun continues, and the reference stays continuous in value and rate).
    t0_s : float
        Now [s].
    start_en_m : numpy.ndarray
        The aircraft's position (east, north) [m], where the trajectory starts.
    waypoints_en_m : numpy.ndarray
        The waypoints (east, north) [m], shape (K, 2).
    limits : HeadingLimits
        The smoother's limits (roll and roll rate at the airspeed; a heading-rate bound).
    speed_mps : float
        Ground speed [m/s].
    floor_m : float
        Smallest lead of a corner [m].
    """
    wp = np.asarray(waypoints_en_m, dtype=float).reshape(-1, 2)
    pos = np.asarray(start_en_m, dtype=float)[:2]
    v = max(speed_mps, 1.0)
    ref = truncated(course_now, t0_s)
    course = ref.target
    change = wrap_pi(bearing_rad(pos, wp[0]) - course)
    last_start = t0_s
    if abs(change) >= _NO_TURN_RAD:
        ref = _with_step(ref, t0_s, change, limits)
        course += change
    merged = 0
    for k in range(len(wp) - 1):
        nxt = course + wrap_pi(bearing_rad(wp[k], wp[k + 1]) - course)
        if abs(nxt - course) < _NO_TURN_RAD:
            continue
        end = max(ref.end_s, t0_s)
        _, track = fly_course(ref, t0_s, end, pos, v)
        u = np.array([math.sin(course), math.cos(course)])
        lead = corner_lead_m(course, nxt, limits, v, floor_m)
        start = end + (float((wp[k] - track[-1]) @ u) - lead) / v
        if start < end:  # the turn before is still under way
            merged += 1
        start = max(start, last_start + _MIN_GAP_S)
        ref = _with_step(ref, start, nxt - course, limits)
        course, last_start = nxt, start
    end = max(ref.end_s, t0_s)
    _, track = fly_course(ref, t0_s, end, pos, v)
    u = np.array([math.sin(course), math.cos(course)])
    t1 = end + max(float((wp[-1] - track[-1]) @ u), 0.0) / v
    t, track = fly_course(ref, t0_s, max(t1, t0_s + TURN_DT_S), pos, v)
    if t1 < end:  # the last waypoint is passed within a turn: end where p* is nearest it
        k = int(np.argmin(np.hypot(*(track - wp[-1]).T)))
        t, track = t[: k + 2], track[: k + 2]
    return TimedPath(ref, t, track, v, merged)


def _with_step(
    ref: ScalarReference, t_s: float, change_rad: float, limits: HeadingLimits
) -> ScalarReference:
    """``ref`` plus a smoothed course step of ``change_rad`` starting at ``t_s``, its
    settling time stretched until the sum keeps the limits."""
    ts = max(limits.step_settling(change_rad), 1e-3)
    step = Component(Shape.STEP, t_s, change_rad, ts)
    return superpose(ref, [step], limits.ratios, t_s, limits.keeps)
