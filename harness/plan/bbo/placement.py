"""Where a route-mode BBO problem lies: waypoint offsets along the route, sized from the
ownship's performance and the encounter.

The frame is the route's (``harness.plan.route.Route``): s along its course from the
ownship's foot on it, y right of its line, z above its altitude. A path is k waypoints at
fixed stations s_0 = 0 < s_1 < … < s_{k−1} = L, each with an offset from the route — y in
the ``horizontal`` plane, z in the ``vertical`` one — that BBO chooses (the k − 2 inner
ones; the start is the ownship's present offset, the goal is back on the route), and one
tail leg along the route after the goal, so that the return onto it is costed too.

Each choice and its reason:

- **Turn radius** R = max(V² / (g tan φ_max), V / ψ̇_max) at the ground speed V, φ_max the
  follower's bank limit (25° without limits), ψ̇_max the pilot's heading-rate bound.
- **Zone** of radius ``ZONE_MARGIN`` × D_safe (the margin is the path-following error
  a turn smoothed within the roll-rate limit leaves), against each threat's predicted
  motion: its tracked position now and its tracked velocity (``moving``, the default here,
  because in a crossing the point of closest approach moves with the path); with
  ``moving: false`` the zone stays at the conflict's predicted intruder position at the CPA.
  The distance is 3-D, as D_safe is a 3-D miss distance.
- **Length** L: the farthest of the conflicts' predicted points along the route (the
  intruder's and the ownship's at the predicted CPA, and the closest approach if the
  ownship flew the route straight from here) — at least the distance to come back from
  the present offset at ``RETURN_ANGLE_DEG`` — plus the zone and ``TAIL_RADII`` turn radii
  to come back onto the route; the tail leg is one more zone and turn radius. With no
  threat the same problem is the hand-back, over the return at ``RETURN_ANGLE_DEG`` and
  one turn radius: the path length of eq. (22) spreads a return evenly over the range, so
  the range is kept short for the return to be prompt.
- **Spacing** about ``SPACING_RADII`` × R (between ``MIN_WAYPOINTS`` and ``MAX_WAYPOINTS``
  waypoints): close enough to place a detour of one zone, far enough apart that a
  fly-by turn at a waypoint fits in the legs either side.
- **Flyable segments.** The follower flies a heading change Δψ as a flatness step whose
  settling time keeps the peak rate within the bank (eq. 78) or heading-rate (eq. 37) limit:
  its mean rate is e / 5.83 of the peak, so it turns like an arc of radius
  R' = (5.83 / e) R ≈ 2.14 R (``SMOOTH_FACTOR``). A fly-by turn at that radius starts
  R' tan(Δψ/2) before its waypoint; it fits in half a leg when Δψ ≤ 2 atan(Δs / (2 R')).
  That is the largest turn at a waypoint (from the present course at the start, onto the
  route at the goal); segments within ``MAX_INTERCEPT_DEG`` of the route.
  Vertically: the segment's flight-path angle within the climb and descent
  limits (``max_path_angle_deg``, else the smaller of 6° and half the pitch limits), no
  limit on the change. An unflyable segment is weighted like a crossing.
- **Near-miss core.** Within the near-miss core of a zone centre
  (:mod:`~harness.plan.clearance`: the NMAC's cylinder with a margin, its radius at most
  the zone's) a segment weighs up to ``CORE_WEIGHT`` more per metre: eq. (21)'s
  crossing weight alone makes every crossing of a zone equal but for its length, so
  when no path clears the zone (a slow ownship against a fast intruder: the zone sweeps
  the route faster than the ownship can leave it) the shortest crossing wins, and that is
  the one flown towards the intruder, into it. With the core, a path that must cross
  passes outside the near miss if any does.
- **Bounds.** Horizontal offsets within ± (2 zones + R); vertical within ± the climb over
  half the length, never below ``floor_height_m`` above the ground datum.
"""

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from harness.detect.conflicts import Conflict
from harness.geometry import wrap_pi
from harness.plan.bbo.kernel import route_cost_kernel
from harness.plan.bbo.spec import BboSpec
from harness.plan.clearance import CORE_HEIGHT_M, CORE_RADIUS_M
from harness.plan.route import Route
from harness.tracks.track import Track
from harness.units import G_MPS2
from harness.world.limits import AircraftLimits
from harness.world.state import AircraftState

FloatArray = NDArray[np.float64]

ROLL_FALLBACK_RAD = math.radians(25.0)  # bank limit without the follower's limits
ZONE_MARGIN = 1.35  # zone radius / D_safe
TAIL_RADII = 2.0  # turn radii after the farthest conflict point and its zone
SPACING_RADII = 0.75  # waypoint spacing / turn radius
MIN_WAYPOINTS, MAX_WAYPOINTS = 5, 20
SMOOTH_FACTOR = 5.83 / math.e  # R' / R: peak over mean rate of a flatness step (eq. 37)
RETURN_ANGLE_DEG = 30.0  # [deg] a path comes back from its start offset at most this steeply
MAX_INTERCEPT_DEG = 60.0  # [deg] largest angle of a segment to the route (horizontal)
MAX_PATH_ANGLE_DEG = 6.0  # [deg] climb or descent cap (vertical), as the landing's
FLOOR_HEIGHT_M = 100.0  # [m] lowest path above the datum (vertical)
THREAT_WEIGHT = 10.0  # J_t, as the landing's
CORE_WEIGHT = 1000.0  # the near-miss core's weight per metre of segment [-]

__all__ = ["Performance", "RouteProblem", "Threat", "place_problem"]


@dataclass(frozen=True)
class Performance:
    """What the ownship can fly, for sizing a problem.

    Attributes
    ----------
    roll_max_rad : float
        Bank limit [rad].
    heading_rate_max_radps : float | None
        The pilot's heading-rate bound [rad/s], None without one.
    pitch_min_rad, pitch_max_rad : float
        Pitch limits [rad] (negative down).
    """

    roll_max_rad: float = ROLL_FALLBACK_RAD
    heading_rate_max_radps: float | None = None
    pitch_min_rad: float = -math.radians(2 * MAX_PATH_ANGLE_DEG)
    pitch_max_rad: float = math.radians(2 * MAX_PATH_ANGLE_DEG)

    @classmethod
    def of(cls, limits: AircraftLimits | None, heading_rate_radps: float | None) -> "Performance":
        """From the follower's limits (None: the fallbacks) and the pilot's rate bound."""
        rate = heading_rate_radps if heading_rate_radps and heading_rate_radps > 0 else None
        if limits is None:
            return cls(heading_rate_max_radps=rate)
        return cls(limits.roll_max_rad, rate, limits.pitch_min_rad, limits.pitch_max_rad)

    def turn_radius_m(self, speed_mps: float) -> float:
        """R = max(V² / (g tan φ_max), V / ψ̇_max) at ``speed_mps`` [m/s] [m]."""
        r = speed_mps**2 / (G_MPS2 * math.tan(self.roll_max_rad))
        if self.heading_rate_max_radps is not None:
            r = max(r, speed_mps / self.heading_rate_max_radps)
        return r


@dataclass(frozen=True)
class Threat:
    """A conflict acted on: its track (perceived, never truth) and its latest conflict."""

    track: Track
    conflict: Conflict


@dataclass(frozen=True)
class RouteProblem:
    """One route-mode path problem (module docstring); lengths [m], angles [rad].

    Attributes
    ----------
    plane : {"horizontal", "vertical"}
        Axis of the offsets.
    route : Route
        The route (its line, course and altitude).
    start_along_m : float
        The ownship's along-route position, from the route's origin [m].
    stations_m : numpy.ndarray
        Stations of the k waypoints and the tail point from the start [m], shape (k + 1,).
    start_offset_m, start_other_m : float
        The ownship's offset along the variables' axis and the other one [m].
    start_angle_rad : float
        Its course (horizontal) or flight-path angle (vertical) relative to the route.
    centres_m, velocities_mps : numpy.ndarray
        Zones at t = 0, (along from the start, right of the route, up from the route
        altitude (vertical) or from the ownship (horizontal)) [m], and velocities [m/s],
        shape (C, 3).
    icaos : tuple[int, ...]
        The threats, in the order of the zones.
    zone_radius_m, threat_weight, ground_speed_mps, turn_radius_m : float
        Zone radius [m], J_t [-], V [m/s], R [m].
    angle_min_rad, angle_max_rad, max_turn_rad : float
        Flyable segment angles and the largest turn at a waypoint.
    lower_m, upper_m : float
        Bounds of the inner offsets [m].
    conflict_along_m : float
        The farthest predicted conflict point along the route from the start [m].
    core_radius_m, core_height_m, core_weight : float
        The near-miss core around each zone centre, its radius and half-height [m], and its
        weight (module docstring); radius 0: none.
    """

    plane: Literal["horizontal", "vertical"]
    route: Route
    start_along_m: float
    stations_m: FloatArray
    start_offset_m: float
    start_other_m: float
    start_angle_rad: float
    centres_m: FloatArray
    velocities_mps: FloatArray
    icaos: tuple[int, ...]
    zone_radius_m: float
    threat_weight: float
    ground_speed_mps: float
    turn_radius_m: float
    angle_min_rad: float
    angle_max_rad: float
    max_turn_rad: float
    lower_m: float
    upper_m: float
    conflict_along_m: float
    core_radius_m: float = 0.0
    core_height_m: float = math.inf
    core_weight: float = 0.0

    @property
    def waypoints(self) -> int:
        """k, start and goal included (the tail point not)."""
        return int(self.stations_m.size - 1)

    @property
    def dimension(self) -> int:
        """Decision variables, k − 2."""
        return self.waypoints - 2

    @property
    def range_m(self) -> float:
        """L, the start to the goal along the route [m]."""
        return float(self.stations_m[-2])

    def cost_function(
        self, *, threat_weight: float | None = None, zones: bool = True
    ) -> "RouteCost":
        """The cost of a population of inner offsets (P, k − 2) [m] → (P,) [m, weighted];
        ``zones=False`` and ``threat_weight=1`` give the plain length."""
        return RouteCost(self, self.threat_weight if threat_weight is None else threat_weight,
                         zones)  # fmt: skip

    def offsets_m(self, inner_m: FloatArray) -> FloatArray:
        """All offsets of a path, start, goal and tail included [m], shape (k + 1,)."""
        return np.concatenate([[self.start_offset_m], np.asarray(inner_m, float), [0.0, 0.0]])

    def waypoints_enu(self, inner_m: FloatArray) -> tuple[FloatArray, FloatArray | None]:
        """The path after the start in ENU: (east, north) [m], shape (k, 2), and for the
        vertical plane the altitudes MSL [m], shape (k,) (None: horizontal)."""
        q = self.offsets_m(inner_m)[1:]
        along = self.start_along_m + self.stations_m[1:]
        r = self.route
        u = np.array([math.sin(r.course_rad), math.cos(r.course_rad)])
        right = np.array([u[1], -u[0]])
        lateral = q if self.plane == "horizontal" else np.zeros_like(q)
        en = r.origin_en_m[None, :] + along[:, None] * u[None, :] + lateral[:, None] * right
        if self.plane == "horizontal":
            return en, None
        return en, r.altitude_m + q


class RouteCost:
    """The compiled cost of a :class:`RouteProblem` (:func:`route_cost_kernel`)."""

    def __init__(self, problem: RouteProblem, threat_weight: float, zones: bool) -> None:
        p = problem
        self.dimension = p.dimension
        self._stations = np.ascontiguousarray(p.stations_m)
        n = p.centres_m.shape[0] if zones else 0
        self._centres = np.ascontiguousarray(p.centres_m[:n])
        self._velocities = np.ascontiguousarray(p.velocities_mps[:n])
        free = threat_weight == 1.0
        self._args = (
            float(p.start_offset_m), float(p.start_other_m), p.plane == "horizontal",
            self._centres, self._velocities, float(p.zone_radius_m), 1.0,
            float(threat_weight), float(p.ground_speed_mps),
            -math.pi if free else float(p.angle_min_rad),
            math.pi if free else float(p.angle_max_rad),
            2.0 * math.pi if free else float(p.max_turn_rad), float(p.start_angle_rad),
            float(p.core_radius_m), float(p.core_height_m),
            0.0 if free else float(p.core_weight),
        )  # fmt: skip

    def __call__(self, x: FloatArray) -> FloatArray:
        z = np.ascontiguousarray(x, dtype=np.float64)
        if z.ndim != 2 or z.shape[1] != self.dimension:  # the kernel does not check bounds
            raise ValueError(f"expected (P, {self.dimension}) offsets; got {z.shape}")
        out = np.empty(z.shape[0])
        route_cost_kernel(self._stations, z, *self._args, out)
        return out


def place_problem(
    own: AircraftState,
    route: Route,
    threats: dict[int, Threat],
    d_safe_m: float,
    spec: BboSpec,
    performance: Performance,
    plane: Literal["horizontal", "vertical"],
) -> RouteProblem:
    """The path problem of the threats from where the ownship is (module docstring).

    Parameters
    ----------
    own : AircraftState
        The ownship's own navigation state.
    route : Route
        The route it hands back to.
    threats : dict[int, Threat]
        The threats by ICAO address (their tracks are predicted to ``own.t_s``).
    d_safe_m : float
        D_safe [m].
    spec : BboSpec
        Explicit fields override the derived sizes (``zone_radius_m``, ``range_m``,
        ``waypoints``, ``height_m``, ``max_path_angle_deg``, ``threat_weight``,
        ``floor_height_m``, ``moving``).
    performance : Performance
        Bank, heading-rate and pitch limits.
    plane : {"horizontal", "vertical"}
        Axis of the offsets.

    Returns
    -------
    RouteProblem
        The problem.
    """
    v = max(own.ground_speed_mps, 1.0)
    radius = performance.turn_radius_m(v)
    zone = spec.zone_radius_m if spec.zone_radius_m is not None else ZONE_MARGIN * d_safe_m
    u = np.array([math.sin(route.course_rad), math.cos(route.course_rad)])
    right = np.array([u[1], -u[0]])
    here = np.asarray(own.pos_enu_m, dtype=float)
    start_along = float((here[:2] - route.origin_en_m) @ u)
    cross = float((here[:2] - route.origin_en_m) @ right)
    horizontal = plane == "horizontal"
    moving = True if spec.moving is None else spec.moving
    centres, velocities, far = [], [], 0.0
    own_vel = np.array([v * u[0], v * u[1], 0.0])  # flying the route straight from here
    for icao in sorted(threats):
        tr, c = threats[icao].track, threats[icao].conflict
        p = tr.pos_enu_m + tr.vel_enu_mps * (own.t_s - tr.t_s)
        vel = np.asarray(tr.vel_enu_mps, dtype=float)
        rel, w = p - here, vel - own_vel
        t_star = max(0.0, -float(rel @ w) / max(float(w @ w), 1e-9))
        points = [c.intruder_cpa_enu_m, c.own_cpa_enu_m, p + vel * t_star, here + own_vel * t_star]
        far = max([far] + [float((np.asarray(q)[:2] - here[:2]) @ u) for q in points])
        if not moving:
            p, vel = np.asarray(c.intruder_cpa_enu_m, dtype=float), np.zeros(3)
        up = (
            float(p[2] - here[2])
            if horizontal
            else own.alt_msl_m - route.altitude_m + float(p[2] - here[2])
        )
        centres.append([float((p[:2] - here[:2]) @ u), float((p[:2] - route.origin_en_m) @ right),
                        up])  # fmt: skip
        velocities.append([float(vel[:2] @ u), float(vel[:2] @ right), float(vel[2])])
    back = abs(own.alt_msl_m - route.altitude_m if not horizontal else cross)
    far = max(far, back / math.tan(math.radians(RETURN_ANGLE_DEG)))
    if spec.range_m is not None:
        length = spec.range_m
    elif threats:
        length = far + zone + TAIL_RADII * radius
    else:  # the hand-back: no longer than a return at RETURN_ANGLE_DEG and one radius
        length = far + radius
    if spec.waypoints is not None:
        k = spec.waypoints
    else:
        k = int(np.clip(math.ceil(length / (SPACING_RADII * radius)) + 1, MIN_WAYPOINTS,
                        MAX_WAYPOINTS))  # fmt: skip
    spacing = length / (k - 1)
    stations = np.append(np.linspace(0.0, length, k), length + zone + radius)
    if horizontal:
        max_turn = 2.0 * math.atan(spacing / (2.0 * SMOOTH_FACTOR * radius))
        a_max = math.radians(MAX_INTERCEPT_DEG)
        a_min = -a_max
        bound = spec.height_m if spec.height_m is not None else 2.0 * zone + radius
        lower, upper = -bound, bound
        start_q, start_o = cross, 0.0
        start_angle = wrap_pi(own.course_rad - route.course_rad)
    else:
        cap = spec.max_path_angle_deg if spec.max_path_angle_deg is not None else None
        a_max = math.radians(cap) if cap else min(math.radians(MAX_PATH_ANGLE_DEG),
                                                  0.5 * performance.pitch_max_rad)  # fmt: skip
        a_min = -math.radians(cap) if cap else max(-math.radians(MAX_PATH_ANGLE_DEG),
                                                   0.5 * performance.pitch_min_rad)  # fmt: skip
        max_turn = 2.0 * math.pi
        bound = spec.height_m if spec.height_m is not None else 0.5 * length * math.tan(a_max)
        floor = spec.floor_height_m if spec.floor_height_m is not None else FLOOR_HEIGHT_M
        lower, upper = max(-bound, floor - route.altitude_m), bound
        start_q, start_o = own.alt_msl_m - route.altitude_m, cross
        start_angle = math.atan2(float(own.vel_enu_mps[2]), v)
    return RouteProblem(
        plane=plane,
        route=route,
        start_along_m=start_along,
        stations_m=stations,
        start_offset_m=start_q,
        start_other_m=start_o,
        start_angle_rad=start_angle,
        centres_m=np.array(centres, dtype=float).reshape(-1, 3),
        velocities_mps=np.array(velocities, dtype=float).reshape(-1, 3),
        icaos=tuple(sorted(threats)),
        zone_radius_m=zone,
        threat_weight=spec.threat_weight if spec.threat_weight is not None else THREAT_WEIGHT,
        ground_speed_mps=v,
        turn_radius_m=radius,
        angle_min_rad=a_min,
        angle_max_rad=a_max,
        max_turn_rad=max_turn,
        lower_m=lower,
        upper_m=max(upper, lower + 1.0),
        conflict_along_m=far,
        core_radius_m=min(CORE_RADIUS_M, zone),
        core_height_m=CORE_HEIGHT_M,
        core_weight=CORE_WEIGHT,
    )
