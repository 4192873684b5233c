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
- **Start and goal.** The start is the present altitude; the goal is the descent
  profile's altitude at the end of the range: the original vertical plan, the altitude and
  flight-path slope when the first avoidance began, continued along that course (on an
  approach's glide path, the glide path itself; altitudes MSL, through the frame). It is
  kept within a third of the steepest planned climb over the range from the start (two
  thirds for a return, which has no zone to pass): with a goal on the glide path, a detour
  over a zone early in the range has to come down steeper than ``max_path_angle_deg``
  afterwards, and no flyable path is left.
- **Zones.** Each predicted conflict point is the intruder's predicted position at the CPA
  (``Conflict.intruder_cpa_enu_m``), projected on the plane (the planner replans when a
  point comes within the range or moves; a point being passed keeps the path flown); with
  ``moving`` the zones start at the intruders' present tracked positions and move with
  their tracked velocities projected on the plane (``harness.plan.bbo.path``).
- **Cost and search.** :func:`harness.plan.bbo.search.search_path`: the zone cost of
  eqs. 20–22 with — beyond the thesis — a slope limit, minimised by ``restarts`` BBO runs
  on two encodings; the path clear of every zone with the lowest cost.
- **The plan.** ``Plan(phase="avoid", target=PathTarget(...))`` with the k − 1 waypoints
  after the start in ENU (east, north) and their planned altitudes MSL
  (``PathTarget.altitudes_msl_m``), flown by the plan follower as altitudes.

Once every threat is clear (the closest approach behind and the range opening past D_safe,
:func:`harness.plan.dgg.geometry.clear_of`; a lost track once its predicted CPA is
``lost_track_margin_s`` behind):

- with traffic still ahead (a track ahead along the course within ``range_m``), the planner
  plans once the return to the descent profile — a BBO path with no zone, to the profile's
  altitude at the end of the range — so that the next intruder is met on the descent, where
  the original plan would meet it; the next conflict gets its own plan;
- with no traffic left ahead and no conflict predicted, an ownship on an approach goes
  around (``Plan(phase="go_around", target=GoAround(...))``): the approach guidance climbs
  to the pattern altitude, flies the circuit and lands — beyond the thesis, which stops at
  the climb. Without an approach the planner returns to ``cruise`` and the path is flown to
  its end.
"""

import math
from collections.abc import Iterable
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from harness.detect.conflicts import Conflict
from harness.plan.base import GoAround, PathTarget, Perception, Plan, PlanRecordMessage
from harness.plan.bbo.path import PathProblem, dp_optimum
from harness.plan.bbo.record import PlanFrame, plan_message
from harness.plan.bbo.search import search_path
from harness.plan.bbo.spec import LandingSpec
from harness.plan.clearance import clear_of
from harness.tracks.track import Track
from harness.world.frames import EnuFrame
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
    icaos : tuple[int, ...]
        The intruders whose zones the problem holds, in the order of
        ``problem.conflicts_m``; empty for a return to the descent profile.
    """

    t_s: float
    problem: PathProblem
    altitudes_m: np.ndarray
    cost: float
    history: np.ndarray
    dp_cost: float | None
    restart_costs: tuple[float, ...] = ()
    icaos: tuple[int, ...] = ()


@dataclass
class _Threat:
    track: Track
    conflict: Conflict


@dataclass
class BboPlanner:
    """The chapter 5 planner: BBO paths around the predicted conflicts, then a go-around.

    Parameters
    ----------
    spec : LandingSpec
        Its scenario section, the landing defaults filled in (``BboSpec.landing``).
    rng : numpy.random.Generator
        Its own random stream (from the run's seed).
    approach : Runway | None
        The runway the ownship flies an approach to, None without one.
    frame : EnuFrame | None
        The scenario's ENU frame: conflict points' altitudes come from it, and the path's
        waypoints carry the planned altitudes MSL (None: ENU heights are taken for
        altitudes, about 45 m wrong at 24 km from the origin).
    """

    spec: LandingSpec
    rng: np.random.Generator
    approach: Runway | None = None
    frame: EnuFrame | None = None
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
    _profile: "_Profile | None" = None  # the vertical plan when the first avoidance began
    _returned: bool = False  # the return to the profile after the last threat cleared is planned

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
        clear = all(self._clear(own, i, tracks, perception.d_safe_m) for i in self._threats)
        if clear and self.phase == AVOID and _traffic_ahead(own, perception.tracks, self.spec):
            # Traffic still ahead: back down to the descent profile, so that it is met where
            # the approach meets it; the go-around waits until no traffic is left ahead.
            if self._returned:
                return None
            plan = self._plan(own, perception, {})
            self._frames.append(PlanFrame.of(own, {}, {}))  # one frame per record
            return plan
        if clear and not len(perception.conflicts):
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
        (:func:`harness.plan.bbo.record.plan_message`)."""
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
        self._returned = False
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
        """A BBO path around ``points`` (none: the return to the descent profile)."""
        if self._profile is None:
            self._profile = _Profile.of(own)
        problem = self._problem(own, perception, points)
        spec = self.spec
        found = search_path(problem, spec, self.rng)
        # The zone-only DP optimum is a lower bound of the slope-limited cost (the slope
        # term only adds), so the gap reported is an upper bound of the true gap.
        dp_cost = None if spec.moving else dp_optimum(problem, DP_STEP_M).cost
        icaos = tuple(sorted(points))
        self.records.append(
            PlanRecord(
                own.t_s,
                problem,
                found.altitudes_m,
                found.cost,
                found.history,
                dp_cost,
                found.restart_costs,
                icaos,
            )
        )
        self._planned = dict(points)
        self._returned = not points
        self.phase = AVOID
        u = _course_unit(own)
        xs = problem.stations_m[1:]
        east_north = np.asarray(own.pos_enu_m[:2])[None, :] + xs[:, None] * u[None, :]
        # The plane's heights are altitudes MSL: the follower flies them as they are.
        target = PathTarget(east_north, altitudes_msl_m=found.altitudes_m[1:].copy())
        zones = ", ".join(
            f"{i:06X} at ({x:.0f}, {z:.0f}) m"
            for i, (x, z) in zip(icaos, problem.conflicts_m, strict=True)
        )
        what = f"around {zones}" if zones else "back to the descent profile"
        note = (
            f"BBO path {len(self.records)} from {problem.start_alt_m:.0f} m to "
            f"{problem.goal_alt_m:.0f} m {what}: cost {found.cost:.0f} m"
            + ("" if dp_cost is None else f", DP optimum {dp_cost:.0f} m")
        )
        return Plan(own.t_s, AVOID, target, note=note)

    def _problem(
        self, own: AircraftState, perception: Perception, points: dict[int, np.ndarray]
    ) -> PathProblem:
        spec = self.spec
        assert self._profile is not None
        speed = max(own.ground_speed_mps, 1.0)
        goal = self._profile.altitude_m(own, spec.range_m)
        # A detour needs a third of the steepest climb over the range; a return, with no
        # zone to pass, two thirds.
        share = 1.0 / 3.0 if points else 2.0 / 3.0
        reach = spec.range_m * math.tan(math.radians(spec.max_path_angle_deg)) * share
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
                centres.append(self._in_plane(own, u, now))
                velocities.append([float(tr.vel_enu_mps[:2] @ u), float(tr.vel_enu_mps[2])])
            else:
                centres.append(self._in_plane(own, u, p))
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

    def _in_plane(self, own: AircraftState, u: np.ndarray, p_enu_m: np.ndarray) -> list[float]:
        """(along-track x [m], altitude MSL [m]) of an ENU point in the ownship's plane."""
        along = float((np.asarray(p_enu_m[:2]) - own.pos_enu_m[:2]) @ u)
        if self.frame is not None:
            return [along, float(self.frame.to_geodetic(np.asarray(p_enu_m, float))[2])]
        return [along, own.alt_msl_m + float(p_enu_m[2] - own.pos_enu_m[2])]


def _course_unit(own: AircraftState) -> np.ndarray:
    """Unit vector (east, north) along the ownship's course."""
    return np.array([math.sin(own.course_rad), math.cos(own.course_rad)])


def _traffic_ahead(own: AircraftState, tracks: Iterable[Track], spec: LandingSpec) -> bool:
    """A track ahead of the ownship (along its course) within the planning range."""
    u = _course_unit(own)
    for t in tracks:
        rel = np.asarray(t.pos_enu_m[:2]) - own.pos_enu_m[:2]
        if float(rel @ u) > 0.0 and float(np.hypot(*rel)) <= spec.range_m:
            return True
    return False


@dataclass(frozen=True)
class _Profile:
    """The original vertical plan: the altitude and flight-path slope when the first
    avoidance began, along its course (on an approach's glide path, the glide path)."""

    start_en_m: np.ndarray  # (2,) [m]
    course_unit: np.ndarray  # (2,)
    alt_m: float
    slope: float  # [m/m]

    @classmethod
    def of(cls, own: AircraftState) -> "_Profile":
        slope = float(own.vel_enu_mps[2]) / max(own.ground_speed_mps, 1.0)
        return cls(np.array(own.pos_enu_m[:2], float), _course_unit(own), own.alt_msl_m, slope)

    def altitude_m(self, own: AircraftState, ahead_m: float) -> float:
        """The profile's altitude ``ahead_m`` beyond the ownship along the course [m]."""
        along = float((np.asarray(own.pos_enu_m[:2]) - self.start_en_m) @ self.course_unit)
        return self.alt_m + self.slope * (along + ahead_m)
