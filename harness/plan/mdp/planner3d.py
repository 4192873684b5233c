"""The chapter 6.2 planner in the loop: the 3-D grid MDP along the landing course.

- **The grid** (150 × 150 × 100 cells of 100 × 100 × 10 m, the 9-move forward fan of
  Fig. 6.8) is placed when the first threat is seen and kept while any threat is held. Its
  "north", the axis every move advances along, is the ownship's course at that moment (the
  runway-bound course of the landing references); the ownship is in the middle of its first
  row, ``below_m`` above its floor (never below ``floor_m``). Grid axes: across (right of the
  course), along, up.
- **The reference line** is the landing references ahead, from where the grid is placed:
  straight along the course, at the height the pilot's schedules would fly (their climb rate,
  ``reference_climb``, integrated at the present ground speed; without schedules, the
  present climb rate). The goal (the rejoin point) is on it
  ``goal_ahead_m`` beyond the farthest predicted conflict.
- **Threats and predicted positions** as the 2-D planner's (tracks only, never truth): each
  threat's track extrapolated at constant velocity to its closest approach to the ownship
  flying the reference line, and to ``window_points`` times over ± ``window_s`` around it.
- **The reward** is the core's (eqs. 65–66 with the goal, step cost and collision penalty of
  ``REWARD_3D``) plus a corridor term not in the thesis: ``−w_cross·|x − x_line| −
  w_vertical·|z − z_line(y)|`` per step, the cost of leaving the landing references. It
  decides between a lateral and a vertical detour: a crossing intruder is passed by a short
  lateral jog, a head-on one at a different level by changing altitude.
- **Solve**: the fan pass over the forward cone of the ownship's cell only (the cells a path
  from it can reach; ``GridMdp.solve_from``, the whole grid's solution there), into arrays
  kept from one solve to the next. The most likely path, its lateral offsets widened to
  ``max_cross_deg`` off the course and held ``hold_m`` past where they are needed
  (:func:`~harness.plan.mdp.path3d.widened`), cut to its horizontal and vertical corners
  (:func:`~harness.plan.mdp.path3d.corners_3d`), goes to the follower as a 3-D
  :class:`PathTarget` in ENU.
- **When**: a solve when the threat set changes; at ``replan_hz`` while a threat is held, a
  check of the path flown against the threats' predicted positions now, and a new solve
  only when it no longer keeps the clearance it was planned with (less half a cell).
- **Rejoin**: once every threat is clear, one more solve without intruders leads back to
  the line; at its end (within ``rejoin_reach_m`` of the rejoin point along the course) a
  :class:`Rejoin` plan hands the aircraft back to the landing references.

Phases: ``cruise`` (the landing references), ``avoid``, ``rejoin`` (back to the line).
"""

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from harness.detect.cpa import closest_approach
from harness.geometry import densified
from harness.plan.base import PathTarget, Perception, Plan, PlannerContext, Rejoin
from harness.plan.mdp import actions_3d
from harness.plan.mdp.encounter3d import EncounterMdp3dPlanner
from harness.plan.mdp.fan_solve import FanWorkspace
from harness.plan.mdp.grid3d import CorridorMdp, GridFrame
from harness.plan.mdp.path3d import corners_3d, widened
from harness.plan.mdp.problems import GAMMA, REWARD_3D
from harness.plan.mdp.record import MdpPlanRecord, drain
from harness.plan.mdp.spec import Mdp3dSpec
from harness.plan.mdp.threats import ThreatBook
from harness.world.state import AircraftState

CRUISE = "cruise"
AVOID = "avoid"
REJOIN = "rejoin"
PHASES = (CRUISE, AVOID, REJOIN)
DEFAULT_RANGE_M = 5000.0  # [m] the landing mode's acting range when the section gives none
THESIS_CELLS = (150, 150, 100)  # L1469
THESIS_CELL_M = (100.0, 100.0, 10.0)  # [m] L1469

__all__ = [
    "AVOID",
    "CRUISE",
    "PHASES",
    "REJOIN",
    "CorridorMdp",
    "EncounterMdp3dPlanner",
    "GridFrame",
    "Mdp3dPlanner",
    "MdpPlanRecord",
    "build",
    "widened",
]


@dataclass
class Mdp3dPlanner:
    """The chapter 6.2 planner (module docstring).

    Parameters
    ----------
    spec : Mdp3dSpec
        Its scenario section.
    """

    spec: Mdp3dSpec
    reference_climb: Callable[[float], float] | None = None
    name: str = "mdp3d"
    phases: tuple[str, ...] = PHASES
    phase: str = CRUISE
    records: list[MdpPlanRecord] = field(default_factory=list)
    solve_wall_s: list[float] = field(default_factory=list)
    solve_cpu_s: list[float] = field(default_factory=list)
    _threats: ThreatBook = field(default_factory=ThreatBook)
    _frame: GridFrame | None = None
    _line_z: np.ndarray = field(default_factory=lambda: np.zeros(1))  # (ny,) [m]
    _goal_along_m: float = 0.0
    _solved_for: frozenset[int] = frozenset()
    _last_solve_s: float = -math.inf
    _drained: int = 0
    _work: FanWorkspace | None = None
    _flown_local_m: np.ndarray | None = None  # the path sent, from where it was sent (K, 3)
    _planned_clearance_m: float = math.inf  # its clearance from the positions it was solved for
    checks: int = 0

    def __post_init__(self) -> None:
        """Load the compiled kernels now, on a 3 × 3 × 3 grid, so that the first solve in the
        loop does not pay for it (about 0.3 s of CPU measured)."""
        tiny = CorridorMdp(
            (3, 3, 3), (1.0, 1.0, 1.0), np.zeros(3), actions_3d(), (1, 2, 1),
            np.ones((1, 3)), REWARD_3D, GAMMA, 0.01, 0.01, 0.0, np.zeros(3),
        )  # fmt: skip
        tiny.most_likely_path(tiny.solve_from((1, 0, 1)).policy, (1, 0, 1), 3)

    def update(self, own: AircraftState, perception: Perception) -> Plan | None:
        """A path when the threats change or at the replanning rate; the rejoin at its end."""
        r = self.spec.detection_range_m
        self._threats.update(own, perception, DEFAULT_RANGE_M if r is None else r, horizontal=False)
        key = self._threats.key
        if self._frame is None:
            if not key:
                return None
            self._place(own)
        assert self._frame is not None
        if not key and self.phase == REJOIN:
            along = float(self._frame.to_local(own.pos_enu_m)[1])
            if along >= self._goal_along_m - self.spec.rejoin_reach_m:
                self._frame = None
                self._solved_for = frozenset()
                self._flown_local_m = None
                self.phase = CRUISE
                return Plan(own.t_s, CRUISE, Rejoin("avoidance over"), note="rejoin the references")
            return None
        changed = key != self._solved_for
        if changed:
            return self._plan(own, key)
        due = own.t_s - self._last_solve_s >= 1.0 / self.spec.replan_hz - 1e-9
        if not (due and key):
            return None
        # The periodic check: the path flown against the threats' predictions now. A new
        # solve only when it no longer keeps the clearance it was planned with.
        self._last_solve_s = own.t_s
        self.checks += 1
        intr = self.predicted_local_m(own)
        assert self._frame is not None
        if (
            self._path_clearance_m(self._frame.to_local(own.pos_enu_m), intr)
            >= min(self._planned_clearance_m, self._d_safe_m()) - 0.5 * self.cell_m[0]
        ):
            return None
        return self._plan(own, key, intr)

    def _d_safe_m(self) -> float:
        """The reward's d_safe (the planner's zone radius) [m]."""
        return REWARD_3D.d_safe_m if self.spec.d_safe_m is None else self.spec.d_safe_m

    def _path_clearance_m(self, own_local_m: np.ndarray, intruders_local_m: np.ndarray) -> float:
        """The least distance from the rest of the path sent (ahead of the ownship, points
        at most 10 m apart) to the predicted positions [m]; inf without either."""
        path = self._flown_local_m
        if path is None or not intruders_local_m.size:
            return math.inf
        dense = densified(path, 10.0)
        ahead = dense[dense[:, 1] >= own_local_m[1]]
        if not ahead.size:
            return math.inf
        d = np.linalg.norm(ahead[:, None, :] - intruders_local_m[None, :, :], axis=2)
        return float(d.min())

    def summary(self) -> dict[str, float | None]:
        """Solves, plans sent and the cells solved per solve (the solve times,
        ``solve_wall_s`` and ``solve_cpu_s``, vary run to run and stay out of the summary and
        the log, which are the same for the same seed: ``harness run`` prints them)."""
        cells = [r.cells_solved for r in self.records]
        return {
            "solves": float(len(self.records)),
            "checks": float(self.checks),
            "cells_solved_median": float(np.median(cells)) if cells else None,
            "plans_sent": float(sum(r.sent for r in self.records)),
        }

    def drain_records(self) -> list[dict[str, Any]]:
        """The records of the solves since the last call (logged on ``/planner``)."""
        out = drain(self.records, self._drained)
        self._drained = len(self.records)
        return out

    @property
    def cells(self) -> tuple[int, int, int]:
        """The grid's cells (the thesis's unless the section gives them)."""
        return self.spec.cells if self.spec.cells is not None else THESIS_CELLS

    @property
    def cell_m(self) -> tuple[float, float, float]:
        """The grid's cell size [m] (the thesis's unless the section gives it)."""
        return self.spec.cell_m if self.spec.cell_m is not None else THESIS_CELL_M

    # -- the grid ---------------------------------------------------------------------------
    def _place(self, own: AircraftState) -> None:
        """The episode's grid frame and reference line, from the ownship now."""
        p = np.asarray(own.pos_enu_m, dtype=float)
        self._frame = GridFrame(np.array([p[0], p[1], 0.0]), float(own.course_rad))
        gs = max(own.ground_speed_mps, 1.0)
        along = np.arange(self.cells[1]) * self.cell_m[1]
        t = own.t_s + along / gs
        if self.reference_climb is None:
            climb = np.full(along.shape, float(own.vel_enu_mps[2]))
        else:
            climb = np.array([self.reference_climb(float(x)) for x in t])
        dz = np.concatenate([[0.0], np.cumsum(0.5 * (climb[1:] + climb[:-1]) * np.diff(t))])
        self._line_z = float(p[2]) + dz
        self._goal_along_m = 0.0

    def _line_at(self, along_m: float) -> tuple[float, float]:
        """The reference line's height [m] and slope [-] at a distance along [m]."""
        cy = self.cell_m[1]
        k = int(np.clip(along_m // cy, 0, len(self._line_z) - 2))
        z = self._line_z
        slope = float(z[k + 1] - z[k]) / cy
        return float(z[k] + slope * (along_m - k * cy)), slope

    def predicted_local_m(self, own: AircraftState) -> np.ndarray:
        """Every threat's predicted positions in grid axes, shape (n × window_points, 3)."""
        frame = self._frame
        assert frame is not None
        q = frame.to_local(own.pos_enu_m)
        z, slope = self._line_at(float(q[1]))
        gs = max(own.ground_speed_mps, 1.0)
        v_line = np.array([0.0, gs, gs * slope])
        p_line = np.array([0.0, q[1], z])
        n = self.spec.window_points if self.spec.window_s > 0.0 else 1
        offsets = np.linspace(-self.spec.window_s, self.spec.window_s, n) if n > 1 else [0.0]
        out = []
        for tr in self._threats.sorted():
            v = frame.vector_to_local(tr.vel_enu_mps)
            p = frame.to_local(tr.pos_enu_m + tr.vel_enu_mps * (own.t_s - tr.t_s))
            cpa = closest_approach(p_line, v_line, p, v)
            tau = max(float(np.asarray(cpa.tau_s).reshape(-1)[0]), 0.0)
            for dt in offsets:
                out.append(p + v * max(tau + dt, 0.0))
        return np.array(out, dtype=float).reshape(-1, 3)

    def problem(self, own: AircraftState, intruders_local_m: np.ndarray) -> CorridorMdp:
        """The MDP now: the episode's grid, the predicted positions (grid axes) and the
        rejoin point on the reference line."""
        spec = self.spec
        frame = self._frame
        assert frame is not None
        nx, ny, nz = self.cells
        cx, cy, cz = self.cell_m
        z0 = float(self._line_z[0])
        # The floor: below_m under the ownship, lower if the line descends below that (with
        # ten cells to spare), never below floor_m.
        floor = max(spec.floor_m, min(z0 - spec.below_m, float(np.min(self._line_z)) - 10 * cz))
        k_own = max(int((z0 - floor) // cz), 0)
        origin = np.array([-(nx // 2) * cx, 0.0, z0 - k_own * cz])
        if intruders_local_m.size:
            far = float(np.max(intruders_local_m[:, 1])) + spec.goal_ahead_m
            self._goal_along_m = max(self._goal_along_m, far)
        along = float(frame.to_local(own.pos_enu_m)[1])
        self._goal_along_m = float(
            np.clip(self._goal_along_m, along + spec.goal_ahead_m, (ny - 2) * cy)
        )
        goal = np.array([0.0, self._goal_along_m, self._line_at(self._goal_along_m)[0]])
        reward = replace(
            REWARD_3D,
            **{
                k: v
                for k, v in {
                    "w_intruder": spec.w_intruder,
                    "w_goal": spec.w_goal,
                    "d_safe_m": spec.d_safe_m,
                    "sensing_range_m": spec.sensing_range_m,
                    "goal_reward": spec.goal_reward,
                    "collision_penalty": spec.collision_penalty,
                }.items()
                if v is not None
            },
        )
        probe = CorridorMdp(
            (nx, ny, nz),
            (cx, cy, cz),
            origin,
            actions_3d(),
            (0, 0, 0),
            intruders_local_m,
            reward,
            GAMMA if spec.gamma is None else spec.gamma,
            spec.w_cross,
            spec.w_vertical,
            0.0,
            self._line_z,
        )
        return replace(probe, goal=probe.cell_of(goal))

    def _plan(
        self,
        own: AircraftState,
        key: frozenset[int],
        predicted: np.ndarray | None = None,
    ) -> Plan:
        frame = self._frame
        assert frame is not None
        t0, c0 = time.perf_counter(), time.thread_time()
        if predicted is not None:
            intr = predicted
        else:
            intr = self.predicted_local_m(own) if key else np.zeros((0, 3))
        mdp = self.problem(own, intr)
        if self._work is None:
            self._work = FanWorkspace.for_states(mdp.n_states)
        start = mdp.cell_of(frame.to_local(own.pos_enu_m))
        # Only the cells a path from the ownship's cell can reach (the fan goes forward):
        # the same values and policy there as the whole grid's solve.
        solution = mdp.solve_from(start, self._work)
        cells = np.asarray(mdp.most_likely_path(solution.policy, start, mdp.shape[1]), dtype=int)
        solve_s, solve_cpu_s = time.perf_counter() - t0, time.thread_time() - c0
        self.solve_wall_s.append(solve_s)
        self.solve_cpu_s.append(solve_cpu_s)
        assert solution.region is not None
        region = solution.region
        n_cells = int(np.sum((region[:, 1] - region[:, 0]) * (region[:, 3] - region[:, 2])))
        pts = mdp.centre_m(cells)
        slope = math.tan(math.radians(self.spec.max_cross_deg))
        pts[:, 0] = widened(pts[:, 1], pts[:, 0], slope, self.spec.hold_m)
        wp = corners_3d(pts, np.asarray(mdp.cell_m))
        along = float(frame.to_local(own.pos_enu_m)[1])
        while len(wp) > 1 and wp[0, 1] - along < mdp.cell_m[1]:
            wp = wp[1:]  # corners not a cell ahead: flying to them means turning back
        wp[-1] = mdp.centre_m(mdp.goal)
        waypoints = frame.to_enu(wp)
        phase = AVOID if key else REJOIN
        self.records.append(
            MdpPlanRecord(
                own.t_s,
                phase,
                tuple(int(c) for c in start),
                frame.to_enu(intr),
                waypoints,
                frame.to_enu(mdp.centre_m(mdp.goal)),
                tuple(sorted(key)),
                n_cells,
                solve_s,
                solve_cpu_s,
                True,  # every solve is sent (the periodic check solves only when needed)
                decimals=2,
                problem=mdp.to_record(),
                frame=frame,
            )
        )
        self._solved_for = key
        self._last_solve_s = own.t_s
        self.phase = phase
        own_local = frame.to_local(own.pos_enu_m)
        self._flown_local_m = np.vstack([own_local, wp])
        self._planned_clearance_m = self._path_clearance_m(own_local, intr)
        via = " ".join(f"({x:.0f}, {y:.0f}, {z:.0f})" for x, y, z in waypoints)
        note = (
            f"MDP 3-D path from cell {start} around {len(key)} threat(s), "
            f"{n_cells} cells solved; waypoints {via}"
        )
        return Plan(own.t_s, phase, PathTarget(waypoints), note=note)


def build(params: Mdp3dSpec, context: PlannerContext) -> Mdp3dPlanner | EncounterMdp3dPlanner:
    """The 3-D grid-MDP planner of a scenario section (its ``type: mdp3d`` entry): the
    landing mode, with the climb of the pilot's landing references to rejoin, when the pilot
    flies an approach; else the encounter mode
    (``harness.plan.mdp.encounter3d``) with the follower's limits."""
    if context.approach is not None:
        return Mdp3dPlanner(params, context.reference_climb)
    planner = EncounterMdp3dPlanner.of(params, context.limits)
    planner.heading_rate_radps = context.max_heading_rate_radps
    planner.flight_route = context.route
    return planner


build.Params = Mdp3dSpec  # type: ignore[attr-defined]
