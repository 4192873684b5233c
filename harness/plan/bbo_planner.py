"""The chapter 5 planner in the loop: BBO paths in the longitudinal plane around conflicts.

On every perception the planner takes the conflicts of ``perception.conflicts`` whose tracks
are within ``detection_range_m`` (never intruder truth). With a conflict and no plan, or when
the set of conflicts inside the planning range changes (an intruder new or lost) or a
predicted conflict point moves by more than ``replan_tolerance_m``, it plans a path:

- **The plane.** The longitudinal plane local to the ownship, as chapter 5 puts its grid
  where the avoidance starts (reference §5 item 3): x along the present course from the
  present position, z the altitude; ``range_m`` ahead and ``height_m`` tall (the thesis's
  10000 × 1000 m), the range centred on the start and goal altitudes but never below
  ``floor_height_m`` above the approach runway.
- **Start and goal.** The start is the present altitude; the goal is where the original
  vertical plan would be at the goal: the altitude and climb rate when the first avoidance
  began, extrapolated at the present ground speed (on an approach's glide path at constant
  speed, the glide path itself), but at most a third of the steepest planned climb over the
  range away from the start: with a goal as low as the glide path, a detour over a zone
  early in the range has to come down steeper than ``max_path_angle_deg`` afterwards, and
  no flyable path is left.
- **Zones.** Each predicted conflict point is the intruder's predicted position at the CPA
  (``Conflict.intruder_cpa_enu_m``), projected on the plane (the planner replans when a
  point comes within the range or moves; a point being passed keeps the path flown); with
  ``moving`` the zones start at the intruders' present tracked positions and move with
  their tracked velocities projected on the plane (``harness.plan.bbo_path``).
- **Cost and search.** :func:`harness.plan.bbo_path.path_cost_function` (eqs. 20–22), plus
  — beyond the thesis — the same J_t weight on a segment steeper than
  ``max_path_angle_deg``, which keeps the planned climb within what the pitch and elevator
  limits fly. :func:`harness.plan.bbo.minimize` runs ``restarts`` times from the planner's
  own random stream, alternately on the segments' climbs (each within that angle, see
  :class:`_ClimbVariables`: flyable paths, but a detour that must begin far from the
  straight line is rarely found) and on the altitudes themselves (the thesis's SIVs: the
  detours are found, on jagged paths). The plan is the best run clear of every zone, by
  the slope-limited cost; a path through a zone only when no run found another.
- **The plan.** ``Plan(phase="avoid", target=PathTarget(...))`` with the k − 1 waypoints
  after the start in ENU (east, north, up), flown by the plan follower.

When no conflict is predicted any more and every threat is clear (the closest approach
behind and the range opening past D_safe, :func:`harness.plan.dgg_geometry.clear_of`; a
lost track once its predicted CPA is
``lost_track_margin_s`` behind), an ownship on an approach goes around
(``Plan(phase="go_around", target=GoAround(...))``): the approach guidance climbs to the
pattern altitude, flies the circuit and lands — beyond the thesis, which stops at the climb.
Without an approach the planner returns to ``cruise`` and the path is flown to its end.
"""

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from harness.detect.conflicts import Conflict
from harness.plan.base import GoAround, PathTarget, Perception, Plan, PlanRecordMessage
from harness.plan.bbo import BboResult, minimize
from harness.plan.bbo_path import PathProblem, dp_optimum, full_altitudes_m, path_cost_function
from harness.plan.bbo_record import PlanFrame, plan_message
from harness.plan.dgg_geometry import clear_of
from harness.scenario.planners import BboSpec
from harness.tracks.track import Track
from harness.world.runway import Runway
from harness.world.state import AircraftState

FloatArray = NDArray[np.float64]

CRUISE = "cruise"  # no conflict acted on
AVOID = "avoid"  # flying a BBO path around the predicted conflicts
GO_AROUND = "go_around"  # threats clear on an approach: the approach abandoned
PHASES = (CRUISE, AVOID, GO_AROUND)
DP_STEP_M = 10.0  # [m] altitude grid of the DP optimum each static plan is compared with

__all__ = ["AVOID", "CRUISE", "GO_AROUND", "PHASES", "BboPlanner", "PlanRecord"]


@dataclass(frozen=True)
class PlanRecord:
    """One BBO plan, for the summary and the figures.

    Attributes
    ----------
    t_s : float
        When it was made [s].
    problem : PathProblem
        The path problem solved (plane local to the ownship then).
    altitudes_m : numpy.ndarray
        The k altitudes of the best path, start and goal included [m], shape (k,).
    cost : float
        Its slope-limited cost [m, weighted].
    history : numpy.ndarray
        Best cost per generation of the run chosen, in that run's own cost (slope-limited on
        the climbs, the zone cost alone on the altitudes) [m, weighted], shape (generations,).
    dp_cost : float | None
        The DP optimum of the static zone cost on a 10 m grid [m, weighted] (None with
        ``moving``): a lower bound of the slope-limited cost.
    restart_costs : tuple[float, ...]
        The best cost of each BBO restart [m, weighted].
    """

    t_s: float
    problem: PathProblem
    altitudes_m: np.ndarray
    cost: float
    history: np.ndarray
    dp_cost: float | None
    restart_costs: tuple[float, ...] = ()


@dataclass
class _Threat:
    track: Track
    conflict: Conflict


@dataclass
class BboPlanner:
    """The chapter 5 planner: BBO paths around the predicted conflicts, then a go-around.

    Parameters
    ----------
    spec : BboSpec
        Its scenario section.
    rng : numpy.random.Generator
        Its own random stream (from the run's seed).
    approach : Runway | None
        The runway the ownship flies an approach to, None without one.
    """

    spec: BboSpec
    rng: np.random.Generator
    approach: Runway | None = None
    name: str = "bbo"
    phases: tuple[str, ...] = PHASES
    phase: str = CRUISE
    records: list[PlanRecord] = field(default_factory=list)
    go_arounds: int = 0
    _threats: dict[int, _Threat] = field(default_factory=dict)
    _planned: dict[int, np.ndarray] = field(default_factory=dict)
    _original: tuple[float, float, float] | None = None  # t [s], altitude [m], climb [m/s]
    _frames: list[PlanFrame] = field(default_factory=list)  # one per record, for the log
    _drained: int = 0  # records handed out by drain_records

    def update(self, own: AircraftState, perception: Perception) -> Plan | None:
        """A new path when the conflicts change, a go-around when they are clear."""
        if self.phase == GO_AROUND:
            return None
        tracks = {t.icao: t for t in perception.tracks}
        for icao, threat in self._threats.items():
            if icao in tracks:
                threat.track = tracks[icao]
        for c in perception.conflicts:
            track = tracks.get(c.icao)
            if track is None:
                continue
            if float(np.hypot(*(track.pos_enu_m[:2] - own.pos_enu_m[:2]))) <= (
                self.spec.detection_range_m
            ):
                self._threats[c.icao] = _Threat(track, c)
        if not self._threats:
            return None
        if not len(perception.conflicts) and all(
            self._clear(own, icao, tracks, perception.d_safe_m) for icao in self._threats
        ):
            return self._done(own)
        points = self._points_ahead(own)
        if self.phase == AVOID and not self._changed(points):
            return None
        plan = self._plan(own, perception, points)
        t_cpa = {i: self._threats[i].conflict.t_cpa_s for i in points}
        self._frames.append(PlanFrame.of(own, points, t_cpa))
        return plan

    def drain_records(self) -> list[PlanRecordMessage]:
        """The ``/planner`` objects of the plans made since the last call
        (:func:`harness.plan.bbo_record.plan_message`)."""
        pairs = list(zip(self.records, self._frames, strict=False))[self._drained :]
        out = [
            plan_message(r, f, self._drained + k, self.spec.moving)
            for k, (r, f) in enumerate(pairs)
        ]
        self._drained += len(pairs)
        return out

    def summary(self) -> dict[str, float | None]:
        """Plans made, the last plan's cost, its gap to the DP optimum [%], the generations
        and cost-history length of the last plan, and the go-arounds."""
        if not self.records:
            return {"plans": 0.0, "best_cost_m": None, "gap_percent": None,
                    "generations": None, "go_arounds": float(self.go_arounds)}  # fmt: skip
        last = self.records[-1]
        gap = None if last.dp_cost is None else 100.0 * (last.cost / last.dp_cost - 1.0)
        return {
            "plans": float(len(self.records)),
            "best_cost_m": last.cost,
            "gap_percent": gap,
            "generations": float(self.spec.generations),
            "history_length": float(len(last.history)),
            "go_arounds": float(self.go_arounds),
        }

    # -- decisions ------------------------------------------------------------------------
    def _clear(
        self, own: AircraftState, icao: int, tracks: dict[int, Track], d_safe_m: float
    ) -> bool:
        threat = self._threats[icao]
        if icao in tracks:
            return clear_of(own, tracks[icao], d_safe_m)
        return own.t_s >= threat.conflict.t_cpa_s + self.spec.lost_track_margin_s

    def _done(self, own: AircraftState) -> Plan | None:
        was_avoiding = self.phase == AVOID
        self._threats.clear()
        self._planned.clear()
        if not was_avoiding:
            return None
        if self.approach is None:
            self.phase = CRUISE
            return None
        self.phase = GO_AROUND
        self.go_arounds += 1
        reason = "every threat clear after the avoidance"
        return Plan(own.t_s, GO_AROUND, GoAround(reason), note=f"{reason}: go around")

    def _points_ahead(self, own: AircraftState) -> dict[int, np.ndarray]:
        """The predicted conflict points (ENU [m]) of the threats ahead, within the range."""
        u = _course_unit(own)
        out = {}
        for icao, threat in self._threats.items():
            p = np.asarray(threat.conflict.intruder_cpa_enu_m, dtype=float)
            along = float((p[:2] - own.pos_enu_m[:2]) @ u)
            # A point closer than a zone radius is being passed: no path can change that.
            if threat.conflict.t_cpa_s > own.t_s and self.spec.zone_radius_m < along < (
                self.spec.range_m
            ):
                out[icao] = p
        return out

    def _changed(self, points: dict[int, np.ndarray]) -> bool:
        """A new conflict point ahead, or one moved; a point passed keeps the path flown."""
        if set(points) - set(self._planned):
            return True
        tol = self.spec.replan_tolerance_m
        return any(
            float(np.linalg.norm(p - self._planned[i])) > tol
            for i, p in points.items()
            if i in self._planned
        )

    # -- planning -------------------------------------------------------------------------
    def _plan(
        self, own: AircraftState, perception: Perception, points: dict[int, np.ndarray]
    ) -> Plan:
        if self._original is None:
            self._original = (own.t_s, own.alt_msl_m, float(own.vel_enu_mps[2]))
        problem = self._problem(own, perception, points)
        spec = self.spec
        zone_cost = path_cost_function(problem, moving=spec.moving)
        cost = _with_slope_limit(problem, zone_cost, spec.max_path_angle_deg)
        climbs = _ClimbVariables(problem, spec.max_path_angle_deg)

        def climb_cost(c: FloatArray) -> FloatArray:
            return cost(climbs.inner_altitudes_m(c))

        runs: list[tuple[bool, float, FloatArray, BboResult]] = []
        for i in range(spec.restarts):
            if i % 2 == 0:  # on the climbs: flyable paths
                run = self._search(climb_cost, -climbs.bound_m, climbs.bound_m)
                x = climbs.inner_altitudes_m(run.x[None, :])
            else:  # on the altitudes, the thesis's SIVs: reaches detours the climbs miss
                run = self._search(zone_cost, problem.lower_m, problem.upper_m)
                x = run.x[None, :]
            crosses = bool(zone_cost(x)[0] > _length_m(problem, x)[0] + 1e-6)
            runs.append((crosses, float(cost(x)[0]), x, run))
        # Safety first: a path clear of every zone, then the lowest slope-limited cost.
        _, best_cost, inner, result = min(runs, key=lambda r: (r[0], r[1]))
        altitudes = full_altitudes_m(problem, inner)[0]
        # The zone-only DP optimum is a lower bound of the slope-limited cost (the slope
        # term only adds), so the gap reported is an upper bound of the true gap.
        dp_cost = None if spec.moving else dp_optimum(problem, DP_STEP_M).cost
        self.records.append(
            PlanRecord(
                own.t_s,
                problem,
                altitudes,
                best_cost,
                result.history,
                dp_cost,
                tuple(r[1] for r in runs),
            )
        )
        self._planned = dict(points)
        self.phase = AVOID
        u = _course_unit(own)
        xs = problem.stations_m[1:]
        east_north = np.asarray(own.pos_enu_m[:2])[None, :] + xs[:, None] * u[None, :]
        up = own.pos_enu_m[2] + (altitudes[1:] - own.alt_msl_m)
        waypoints = np.column_stack([east_north, up])
        zones = ", ".join(
            f"{i:06X} at ({x:.0f}, {z:.0f}) m"
            for i, (x, z) in zip(sorted(points), problem.conflicts_m, strict=True)
        )
        note = (
            f"BBO path {len(self.records)} from {problem.start_alt_m:.0f} m to "
            f"{problem.goal_alt_m:.0f} m around {zones or 'no conflict point'}: cost "
            f"{best_cost:.0f} m" + ("" if dp_cost is None else f", DP optimum {dp_cost:.0f} m")
        )
        return Plan(own.t_s, AVOID, PathTarget(waypoints), note=note)

    def _search(
        self, cost: Callable[[FloatArray], FloatArray], lower: FloatArray, upper: FloatArray
    ) -> BboResult:
        """One BBO run from the planner's stream."""
        spec = self.spec
        return minimize(
            cost,
            lower,
            upper,
            population=spec.population,
            generations=spec.generations,
            mutation_max=spec.mutation_max,
            seed=self.rng,
        )

    def _problem(
        self, own: AircraftState, perception: Perception, points: dict[int, np.ndarray]
    ) -> PathProblem:
        spec = self.spec
        assert self._original is not None
        t0, alt0, climb0 = self._original
        speed = max(own.ground_speed_mps, 1.0)
        goal = alt0 + climb0 * (own.t_s - t0 + spec.range_m / speed)
        reach = spec.range_m * math.tan(math.radians(spec.max_path_angle_deg)) / 3.0
        goal = float(np.clip(goal, own.alt_msl_m - reach, own.alt_msl_m + reach))
        lowest = (self.approach.elevation_m if self.approach is not None else 0.0) + (
            spec.floor_height_m
        )
        floor = max(lowest, 0.5 * (own.alt_msl_m + goal) - 0.5 * spec.height_m)
        ceiling = floor + spec.height_m
        goal = float(np.clip(goal, floor, ceiling))
        start = float(np.clip(own.alt_msl_m, floor, ceiling))
        u = _course_unit(own)
        tracks = {t.icao: t for t in perception.tracks}
        centres, velocities = [], []
        for icao, p in sorted(points.items()):
            if spec.moving and icao in tracks:
                tr = tracks[icao]
                now = tr.pos_enu_m + tr.vel_enu_mps * (own.t_s - tr.t_s)
                centres.append(_in_plane(own, u, now))
                velocities.append([float(tr.vel_enu_mps[:2] @ u), float(tr.vel_enu_mps[2])])
            else:
                centres.append(_in_plane(own, u, p))
                velocities.append([0.0, 0.0])
        return PathProblem(
            start_alt_m=start,
            goal_alt_m=goal,
            conflicts_m=np.array(centres).reshape(-1, 2),
            intruder_vel_mps=np.array(velocities).reshape(-1, 2),
            waypoints=spec.waypoints,
            range_m=spec.range_m,
            floor_m=floor,
            ceiling_m=ceiling,
            threat_weight=spec.threat_weight,
            zone_radius_m=spec.zone_radius_m,
            ground_speed_mps=speed,
        )


def _course_unit(own: AircraftState) -> np.ndarray:
    """Unit vector (east, north) along the ownship's course."""
    return np.array([math.sin(own.course_rad), math.cos(own.course_rad)])


def _in_plane(own: AircraftState, u: np.ndarray, p_enu_m: np.ndarray) -> list[float]:
    """(along-track x [m], altitude MSL [m]) of an ENU point in the ownship's plane."""
    along = float((np.asarray(p_enu_m[:2]) - own.pos_enu_m[:2]) @ u)
    return [along, own.alt_msl_m + float(p_enu_m[2] - own.pos_enu_m[2])]


def _with_slope_limit(
    problem: PathProblem, cost: Callable[[FloatArray], FloatArray], max_path_angle_deg: float
) -> Callable[[FloatArray], FloatArray]:
    """``cost`` plus (J_t − 1) × the length of every segment steeper than the angle."""
    dx = float(problem.stations_m[1] - problem.stations_m[0])
    max_dz = dx * math.tan(math.radians(max_path_angle_deg))
    extra = problem.threat_weight - 1.0

    def limited(x: FloatArray) -> FloatArray:
        z = full_altitudes_m(problem, x)
        dz = np.diff(z, axis=1)
        steep = np.abs(dz) > max_dz
        length = np.sqrt(dx * dx + dz * dz)
        return np.asarray(cost(x)) + extra * np.sum(np.where(steep, length, 0.0), axis=1)

    return limited


def _length_m(problem: PathProblem, x: FloatArray) -> FloatArray:
    """Lengths of the paths with inner altitudes ``x`` (P, k − 2) [m], shape (P,)."""
    z = full_altitudes_m(problem, x)
    dx = np.diff(problem.stations_m)[None, :]
    return np.asarray(np.sqrt(dx * dx + np.diff(z, axis=1) ** 2).sum(axis=1))


class _ClimbVariables:
    """The decision variables of a plan: the climbs of the first k − 2 segments.

    A habitat's SIVs are the altitude changes [m] of the segments from the start, each
    within ± the largest climb ``max_path_angle_deg`` allows on a segment; the altitudes
    are their running sum, clipped to the range. Every segment but the last (onto the fixed
    goal) is flyable by construction.
    """

    def __init__(self, problem: PathProblem, max_path_angle_deg: float) -> None:
        dx = float(problem.stations_m[1] - problem.stations_m[0])
        self.problem = problem
        self.bound_m = np.full(problem.dimension, dx * math.tan(math.radians(max_path_angle_deg)))

    def inner_altitudes_m(self, climbs_m: FloatArray) -> FloatArray:
        """Inner altitudes [m], shape (P, k − 2), of climbs [m] of the same shape."""
        p = self.problem
        z = p.start_alt_m + np.cumsum(np.atleast_2d(climbs_m), axis=1)
        return np.asarray(np.clip(z, p.floor_m, p.ceiling_m))
