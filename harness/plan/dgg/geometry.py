"""The geometry of differential geometric guidance: eqs. (25)–(26), the influence factor,
the predicted miss of a smoothed turn, the choice of its side, the time to the closest
approach and the clear test (the planner: ``harness.plan.dgg.planner``).

**Turn direction.** The thesis always turns right: its encounters are head-on, where the
right turn opens the miss as well as the left. An intruder that would pass a little to the
ownship's right (chapter 4 scenario 1 with the intruder's heading turned by −6°: unavoided
miss 1808 m, just inside D_safe) is the counter-example: turning right crosses its path, and
the 80° right turn flown as printed ended at 1393 m, closer than with no avoidance. So the
planner predicts both turns (with the smoother below, or a turn at the heading-rate bound
without one) and takes the right one if it reaches D_safe·margin with a turn at most
``_RIGHT_OF_WAY_DEG`` wider than the left's, else the left one; when neither reaches it,
the side with the larger predicted miss, and no turn at all when even that predicts less
than holding the present heading. A turn widened later stays on its side.

**Influence factor.** The thesis names ρ but gives no formula. Here ρ = |V_r| / (2 |V_own|):
eq. (25) is the geometry of two aircraft of equal speed meeting head-on, for which the
closing speed is twice the ownship's and ρ = 1; the lateral offset a heading change ψ builds
before the CPA is V_own sin ψ · R / |V_r|, so keeping that offset for another closing speed
asks for sin ψ* ≈ (|V_r| / 2V_own) sin ψ, i.e. ψ* ≈ ρψ to first order. A faster intruder
(thesis scenarios 2 and 3) gives ρ > 1 and a larger turn, a slower one (scenario 4) ρ < 1.
ρ is evaluated once, when the avoidance starts, from the track of the intruder.

**Turn lag.** Eq. (25) gives the tangent heading for a turn made at once. The flatness
reference (eqs. 30–37) reaches a heading step only gradually — at 150 m/s the RCAM's roll
limits (±25°, ±3°/s) hold it below about 1.7°/s — and the lateral offset the geometry counts
on is not built in time: flown as printed, the chapter 4 turn misses the 1852 m circle by
several hundred metres. With ``heading_profile`` given (the smoother the pilot will fly), the
planner predicts the closest approach of the smoothed turn against the intruder's track and
takes, on each side, the smallest ψ' ≥ ρψ (in whole degrees, at most 80°) whose predicted
miss distance reaches D_safe·margin, or the best one when none does.
"""

import math
from collections.abc import Callable, Sequence

import numpy as np

from harness.geometry import crab_angle_rad, wrap_2pi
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


RIGHT, LEFT = 1.0, -1.0  # signs of a heading offset from the original heading ψ_i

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
    # The profile is the track through the air; the wind carries the air mass along.
    v, w = air_speed_h_mps(own), own.wind_mps
    own_xy = np.asarray(own.pos_enu_m[:2]) + np.cumsum(
        np.stack([v * np.sin(psi) + w[0], v * np.cos(psi) + w[1]], axis=1) * step_s, axis=0
    )
    dt = (t - track.t_s)[:, None]
    intr_xy = np.asarray(track.pos_enu_m[:2]) + dt * np.asarray(track.vel_enu_mps[:2])
    return float(np.min(np.linalg.norm(intr_xy - own_xy, axis=1)))


def air_speed_h_mps(own: AircraftState) -> float:
    """Horizontal speed through the air [m/s]: the ground speed in calm air."""
    a = own.air_velocity_enu_mps
    return float(np.hypot(a[0], a[1]))


def air_course_rad(own: AircraftState) -> float:
    """Direction of the horizontal velocity through the air [rad] (the course in calm air)."""
    a = own.air_velocity_enu_mps
    return wrap_2pi(float(np.arctan2(a[0], a[1])))


def wind_correction_rad(course_rad: float, own: AircraftState) -> float:
    """The heading minus the course [rad] that holds the course ``course_rad`` over ground
    in the ownship's wind (the crab angle, positive when the nose points right of the
    track): the air velocity cancels the wind's part across the track, V sin(ψ − χ) = −w_r.
    Zero in calm air."""
    w = own.wind_mps
    if not (w[0] or w[1]):
        return 0.0
    return crab_angle_rad(course_rad, w[:2], air_speed_h_mps(own))


def rate_limited_course(
    own: AircraftState, change_rad: float, rate_radps: float
) -> Callable[[np.ndarray], np.ndarray]:
    """The track through the air [rad] of a turn by ``change_rad`` begun now at the
    constant rate ``rate_radps`` [rad/s] (vectorised over times [s]): the predictor of
    eq. (26) as printed, when no smoother is given (the course over ground in calm air)."""
    t0, psi0 = own.t_s, air_course_rad(own)
    limit = abs(change_rad)
    sign = 1.0 if change_rad >= 0.0 else -1.0

    def course(t: np.ndarray) -> np.ndarray:
        return psi0 + sign * np.minimum(limit, rate_radps * np.maximum(t - t0, 0.0))

    return course


def choose_turn(
    miss_m: Callable[[float], float],
    magnitudes_rad: Sequence[float],
    sides: Sequence[float],
    need_m: float,
    hold_rad: float,
    right_of_way_rad: float,
) -> float:
    """The signed heading offset [rad] (positive right) of the turn to fly.

    Parameters
    ----------
    miss_m : callable
        Predicted miss distance [m] of flying a signed offset [rad] from the original heading.
    magnitudes_rad : sequence of float
        Turn magnitudes to try on each side, smallest first [rad].
    sides : sequence of float
        ``RIGHT`` and/or ``LEFT``.
    need_m : float
        The miss distance a turn must reach [m].
    hold_rad : float
        The present offset [rad]: kept when every turn predicts a closer miss than it.
    right_of_way_rad : float
        The right turn is taken if it reaches ``need_m`` with a magnitude at most this much
        larger than the left turn's [rad].

    Returns
    -------
    float
        On each side the smallest magnitude that reaches ``need_m`` (else that side's best);
        the right one by the rule above, else the left one if it reaches ``need_m``; when
        neither does, the side with the larger miss, or ``hold_rad`` if holding predicts a
        larger miss still.
    """
    found: dict[float, tuple[float, float, bool]] = {}
    for side in sides:
        best = (side * magnitudes_rad[0], -math.inf, False)
        for mag in magnitudes_rad:
            m = miss_m(side * mag)
            if m >= need_m:
                best = (side * mag, m, True)
                break
            if m > best[1]:
                best = (side * mag, m, False)
        found[side] = best
    right, left = found.get(RIGHT), found.get(LEFT)
    if right is not None and right[2]:
        if left is None or not left[2] or abs(right[0]) <= abs(left[0]) + right_of_way_rad:
            return right[0]
        return left[0]
    if left is not None and left[2]:
        return left[0]
    offset, best_miss, _ = max(found.values(), key=lambda f: f[1])
    if best_miss < miss_m(hold_rad):
        return hold_rad  # every turn predicts a closer miss than holding on
    return offset
