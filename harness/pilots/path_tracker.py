"""The path tracker: a timed trajectory flown by feed-forward with cross- and along-track
correction, at the controller's rate.

The plan follower's fly-by mode steers heading steps at each sense-and-avoid tick (onto the
next leg at a corner, towards a carrot when it has drifted): between ticks nothing corrects
the track, and a drift smaller than the re-aim tolerance is never corrected. When a path is
*tracked*, the follower hands the inner loop the path's course reference ψ*(t) (its turns
smoothed as one reference: :mod:`harness.smooth.timed_path`), whose rate and acceleration are
the feed-forward of the lateral loop (the coordinated-turn roll of eq. 75 and its
derivatives), and this tracker corrects it at every control tick from the error against the
timed reference p*(t) (:class:`~harness.metrics.timed_tracking.TimedReference`, the reference
the strict reading of chapter 6.1 measures against):

- across track, e_c (left of the course positive): a course correction
  δ* = (k_c e_c + k_ci ∫e_c dt)/V, so that ė_c = −V sin δ ≈ −k_c e_c − k_ci ∫e_c: the error
  decays at k_c [1/s], the integral removing a steady bias (a wind the crab angle misses);
- along track, e_a (ahead positive): an airspeed change ΔV* = −(k_a e_a + k_ai ∫e_a dt), so
  that ė_a = ΔV;
- each command shaped by a critically damped second-order filter at ω (eq. 29's dynamics),
  so the correction reaches the lateral loop with a continuous rate and acceleration (no
  roll-rate step), and clipped to ``max_correction`` and ``max_speed_change``;
- the heading flown is the course plus δ plus the crab angle of the wind (the course is over
  ground); in a wind the airspeed also takes the change that holds the path's ground speed
  on the present course (√(V² − w_c²) + w_a changes as the course turns against the wind),
  and the follower times a path at the mean ground speed over it, so those changes are as
  large into the wind as with it.

The defaults (k_c = 2 s⁻¹, k_ci = 0.02 s⁻², k_a = 1 s⁻¹, k_ai = 0, ω = 4 rad/s) were chosen
on chapter 6.1's Aerosonde at 20 m/s from a grid on its scenario seed and held over 20 seeds;
docs/planning-mdp2d.md shows them beside the first guess (0.5, 0.02, 0.3, 0.02, 2 rad/s) and
the fly-by follower. Along track the aircraft can only be as quick as its speed loop and its
throttle: while it sheds height at idle it cannot slow down. The along-track integral is off
by default for that reason (it winds up while the throttle sits on its stop).
"""

import math
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from harness.geometry import crab_angle_rad
from harness.metrics.timed_tracking import TimedReference
from harness.smooth.flight import Derivatives
from harness.smooth.limits import HeadingLimits
from harness.smooth.reference import ScalarReference
from harness.smooth.timed_path import TimedPath, timed_path
from harness.world.state import AircraftState


@dataclass(frozen=True)
class TrackGains:
    """The tracker's gains and limits.

    Attributes
    ----------
    cross_track_per_s : float
        k_c, the rate the cross-track error decays at [1/s].
    cross_track_integral_per_s2 : float
        k_ci, on the integral of the cross-track error [1/s²].
    along_track_per_s : float
        k_a, the rate the along-track error decays at [1/s].
    along_track_integral_per_s2 : float
        k_ai, on the integral of the along-track error [1/s²].
    max_correction_rad : float
        Largest course correction δ [rad].
    max_speed_change_mps : float
        Largest airspeed change ΔV [m/s].
    filter_radps : float
        ω of the corrections' critically damped shaping [rad/s].
    """

    cross_track_per_s: float = 2.0
    cross_track_integral_per_s2: float = 0.02
    along_track_per_s: float = 1.0
    along_track_integral_per_s2: float = 0.0
    max_correction_rad: float = math.radians(20.0)
    max_speed_change_mps: float = 3.0
    filter_radps: float = 4.0


class PathGuidance(Protocol):
    """What an inner loop asks of a path tracker at each control tick."""

    def guide(
        self, own: AircraftState, heading: Derivatives, airspeed: Derivatives
    ) -> tuple[Derivatives, Derivatives]:
        """The heading and airspeed references to fly now, from the course and airspeed
        references in force ([rad], [m/s], each with three derivatives)."""
        ...


def _windy(own: AircraftState) -> bool:
    """The aircraft knows of a horizontal wind."""
    w = own.wind_enu_mps
    return w is not None and bool(w[0] or w[1])


def ground_speed_mps(
    air_mps: float, courses_rad: np.ndarray, wind_en_mps: np.ndarray
) -> np.ndarray:
    """Ground speed on each course [rad] at airspeed ``air_mps`` in a wind [m/s]:
    √(V² − w_c²) + w_a, with w_c and w_a the wind across and along the course."""
    u = np.column_stack([np.sin(courses_rad), np.cos(courses_rad)])
    along = u @ wind_en_mps[:2]
    cross = u[:, 1] * wind_en_mps[0] - u[:, 0] * wind_en_mps[1]
    out: np.ndarray = np.sqrt(np.maximum(air_mps * air_mps - cross * cross, 1.0)) + along
    return out


class _Shaped:
    """A command through a critically damped second-order filter: value, rate and
    acceleration continuous."""

    def __init__(self, omega_radps: float) -> None:
        self.omega = omega_radps
        self.value = self.rate = self.accel = 0.0

    def step(self, command: float, dt_s: float) -> None:
        w = self.omega
        self.accel = w * w * (command - self.value) - 2.0 * w * self.rate
        self.rate += self.accel * dt_s
        self.value += self.rate * dt_s


class PathTracker:
    """Flies a timed reference: the course reference's feed-forward plus corrections.

    Parameters
    ----------
    gains : TrackGains
        Gains and limits.
    """

    def __init__(self, gains: TrackGains) -> None:
        self.gains = gains
        self.airspeed_base_mps: float | None = None  # the airspeed reference last seen
        self.reset()

    def reset(self) -> None:
        """A new reference and no correction (a tracked path given up, or none yet)."""
        self.reference = TimedReference()
        self._delta = _Shaped(self.gains.filter_radps)
        self._dv = _Shaped(self.gains.filter_radps)
        self._cross_integral = 0.0
        self._along_integral = 0.0
        self._last_t: float | None = None
        self.cross_m = 0.0  # the errors at the last tick [m]
        self.along_m = 0.0

    def path_speed_mps(self, own: AircraftState, course_rad: float) -> float:
        """The ground speed a new path is timed at [m/s]: the airspeed reference (not the
        airspeed flown, which carries the along-track correction) plus the wind along the
        course."""
        base = own.airspeed_mps if self.airspeed_base_mps is None else self.airspeed_base_mps
        u = np.array([math.sin(course_rad), math.cos(course_rad)])
        return max(base + float(own.wind_mps[:2] @ u), 1.0)

    def plan(
        self,
        own: AircraftState,
        course_now: ScalarReference,
        waypoints_en_m: np.ndarray,
        limits: HeadingLimits,
        floor_m: float,
    ) -> TimedPath:
        """A new path's course reference and trajectory from the aircraft (``timed_path``),
        timed at :meth:`path_speed_mps`; in a wind, where the ground speed changes with the
        course, timed again at the mean ground speed over the first one's courses, so the
        airspeed changes that hold the clock are as large into the wind as with it."""
        pos = np.asarray(own.pos_enu_m[:2], dtype=float)
        v = self.path_speed_mps(own, course_now.target)
        planned = timed_path(course_now, own.t_s, pos, waypoints_en_m, limits, v, floor_m)
        if _windy(own):
            base = own.airspeed_mps if self.airspeed_base_mps is None else self.airspeed_base_mps
            courses = planned.course.eval(planned.t_s).value
            v = max(float(np.mean(ground_speed_mps(base, courses, own.wind_mps))), 1.0)
            planned = timed_path(course_now, own.t_s, pos, waypoints_en_m, limits, v, floor_m)
        return planned

    def _wind_speed_change(self, own: AircraftState, u: np.ndarray, base_mps: float) -> float:
        """The airspeed change that holds the reference's ground speed on the course ``u``
        in the wind [m/s] (:func:`ground_speed_mps` at the airspeed reference differs from
        the path's when the course has turned against the wind since the plan)."""
        speed = self.reference.speed_mps
        if speed is None or not _windy(own):
            return 0.0
        course = np.array([math.atan2(u[0], u[1])])
        return speed - float(ground_speed_mps(base_mps, course, own.wind_mps)[0])

    def guide(
        self, own: AircraftState, heading: Derivatives, airspeed: Derivatives
    ) -> tuple[Derivatives, Derivatives]:
        """The heading (course + δ + crab) and airspeed (+ ΔV) references now."""
        self.airspeed_base_mps = airspeed[0]
        at = self.reference.at(own.t_s)
        if at is None:
            return heading, airspeed
        dt = 0.0 if self._last_t is None else max(own.t_s - self._last_t, 0.0)
        self._last_t = own.t_s
        g = self.gains
        p_d, u = at
        e = np.asarray(own.pos_enu_m[:2], dtype=float) - p_d
        cross = float(u[0] * e[1] - u[1] * e[0])
        along = float(u @ e)
        self.cross_m, self.along_m = cross, along
        v = max(own.ground_speed_mps, 1.0)
        delta = g.cross_track_per_s * cross + g.cross_track_integral_per_s2 * self._cross_integral
        delta /= v
        if abs(delta) < g.max_correction_rad:  # no wind-up while clipped
            self._cross_integral += cross * dt
        dv = -(g.along_track_per_s * along + g.along_track_integral_per_s2 * self._along_integral)
        dv += self._wind_speed_change(own, u, airspeed[0])
        if abs(dv) < g.max_speed_change_mps:
            self._along_integral += along * dt
        lim = g.max_correction_rad
        self._delta.step(min(max(delta, -lim), lim), dt)
        lim = g.max_speed_change_mps
        self._dv.step(min(max(dv, -lim), lim), dt)
        psi, psi_d, psi_dd, psi_ddd = heading
        crab = crab_angle_rad(psi, own.wind_mps[:2], own.airspeed_mps) if _windy(own) else 0.0
        d = self._delta
        s = self._dv
        return (
            (psi + d.value + crab, psi_d + d.rate, psi_dd + d.accel, psi_ddd),
            (airspeed[0] + s.value, airspeed[1] + s.rate, airspeed[2] + s.accel, airspeed[3]),
        )
