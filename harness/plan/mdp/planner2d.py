"""The chapter 6.1 planner in the loop: a grid MDP around the predicted conflicts, re-solved.

On every perception the planner takes the conflicts of ``perception.conflicts`` whose tracks
are within ``detection_range_m`` (never intruder truth) as threats, and keeps a threat until
it is clear (its closest approach behind and the range opening past d_safe,
:func:`harness.plan.dgg.geometry.clear_of`; a lost track once its predicted time of closest
approach is behind): an intruder the avoidance has taken out of conflict stays in the MDP,
or the next path would lead straight back into it.

- **The MDP.** ``harness.plan.mdp``'s :class:`GridMdp` on the scenario's grid (the thesis's
  40 × 40 cells of 20 m), its eight actions and kernel (eq. 63), the reward of eqs. (65)–(66)
  with the goal cell absorbing.
- **Predicted intruder positions** (the thesis's "currently predicted conflict position",
  L1437). For each threat, its track extrapolated at constant velocity to the time of its
  closest approach to the ownship flying straight from its present position to the goal
  at its present ground speed: the conflict point of the original route from here, which
  does not move with the avoidance manoeuvre itself (the CPA against the ownship's present
  velocity would, and the path would chase it). The MDP is static, the intruder is not:
  with ``window_s`` > 0 the track is also extrapolated to ``window_points`` times around
  that one, so the zones cover the stretch the intruder flies while the ownship crosses
  (a path then passes behind a crossing intruder, not just around where it will be at
  one instant). Each point enters eqs. (65) and the collision penalty as an intruder.
- **When it solves.** When the threat set changes (an intruder new or clear), and at
  ``replan_hz`` while a threat is held or a path is flown. A solve is sent as a plan when
  the phase changes, or when the threats changed or the path flown is no longer good (the
  ownship more than two cells off it, or its rest within d_safe plus a cell of a predicted
  position) and the new corners are not the rest of the old ones.
- **The plan.** The most likely path of the policy from the ownship's cell (the intended
  move of each action) is simplified to its corners by Ramer–Douglas–Peucker with a
  tolerance of half a cell (an E, NE, E, NE staircase is one straight leg); corners less
  than a cell ahead along the course are dropped (flying to them means turning back), the
  last is the goal itself; the corners, as a 2-D
  :class:`~harness.plan.base.PathTarget`, go to the plan follower, whose fly-by turns are
  the roll-limited heading smoothing of eqs. (75)–(78).

Phases: ``cruise`` (no threat: flying the original route or the last path), ``avoid`` (a
path around the threats) and ``goal`` (the goal reached). When the last threat is clear the
planner plans once more, with no intruder: the straight path to the goal (``cruise``).
"""

import math
import time
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from harness.geometry import densified
from harness.plan.base import PathTarget, Perception, Plan, PlannerContext
from harness.plan.mdp import GridMdp, RewardSpec, actions_2d
from harness.plan.mdp.encounter2d import EncounterMdpPlanner
from harness.plan.mdp.path2d import corners
from harness.plan.mdp.problems import GAMMA, REWARD_2D
from harness.plan.mdp.record import MdpPlanRecord, drain
from harness.plan.mdp.spec import MdpSpec
from harness.plan.mdp.threats import ThreatBook, line_cpa_points
from harness.world.state import AircraftState

CRUISE = "cruise"  # no threat held
AVOID = "avoid"  # flying the MDP path around the threats
GOAL = "goal"  # the goal reached
PHASES = (CRUISE, AVOID, GOAL)
_SAME_WAYPOINT_M = 1.0  # [m] waypoints this close are the same
DEFAULT_RANGE_M = 2000.0  # [m] the goal mode's acting range when the section gives none

__all__ = [
    "AVOID",
    "CRUISE",
    "GOAL",
    "PHASES",
    "EncounterMdpPlanner",
    "MdpPlanRecord",
    "MdpPlanner",
    "build",
    "corners",
]


@dataclass
class MdpPlanner:
    """The chapter 6.1 planner: grid-MDP paths to the goal around the predicted conflicts.

    Parameters
    ----------
    spec : MdpSpec
        Its scenario section.
    """

    spec: MdpSpec
    name: str = "mdp"
    phases: tuple[str, ...] = PHASES
    phase: str = CRUISE
    records: list[MdpPlanRecord] = field(default_factory=list)
    goal_reached_s: float | None = None
    solve_wall_s: list[float] = field(default_factory=list)
    solve_cpu_s: list[float] = field(default_factory=list)
    _threats: ThreatBook = field(default_factory=ThreatBook)
    _solved_for: frozenset[int] | None = None
    _last_solve_s: float = -math.inf
    _flown: np.ndarray | None = None  # waypoints of the path being flown, (W, 2)
    _sent_for: frozenset[int] | None = None  # the threats the path flown was planned for
    _start: np.ndarray | None = None  # where the path flown began, (2,)
    _drained: int = 0

    def update(self, own: AircraftState, perception: Perception) -> Plan | None:
        """A new path when the threats change or at the replanning rate."""
        if self.phase == GOAL:
            return None
        goal = self._goal()
        if float(np.hypot(*(own.pos_enu_m[:2] - goal))) <= self.spec.goal_reach_m:
            self.phase = GOAL
            self.goal_reached_s = own.t_s
            return None
        self._threats.update(own, perception, self._range_m(), horizontal=True)
        key = self._threats.key
        changed = key != self._solved_for
        due = (bool(key) or self._flown is not None) and (
            own.t_s - self._last_solve_s >= 1.0 / self.spec.replan_hz - 1e-9
        )
        if not changed and not due:
            return None
        if not key and self._solved_for is None:
            self._solved_for = key  # nothing to avoid from the start: fly the route
            return None
        return self._plan(own, perception, key)

    def summary(self) -> dict[str, float | None]:
        """Solves, plans sent, the largest iteration count and when the goal was reached."""
        return {
            "solves": float(len(self.records)),
            "plans_sent": float(sum(r.sent for r in self.records)),
            "max_iterations": float(max((r.iterations or 0 for r in self.records), default=0)),
            "goal_reached_s": self.goal_reached_s,
        }

    def drain_records(self) -> list[dict[str, Any]]:
        """The records of the solves since the last call (logged on ``/planner``)."""
        out = drain(self.records, self._drained)
        self._drained = len(self.records)
        return out

    def _goal(self) -> np.ndarray:
        """The scenario's goal, ENU (east, north), shape (2,) [m]."""
        assert self.spec.goal_enu_m is not None
        return np.asarray(self.spec.goal_enu_m, dtype=float)

    def _range_m(self) -> float:
        """The acting range [m] (2000 m unless the section gives one)."""
        r = self.spec.detection_range_m
        return DEFAULT_RANGE_M if r is None else r

    def predicted_positions_m(self, own: AircraftState) -> np.ndarray:
        """Each threat's track extrapolated to its closest approach to the ownship flying
        straight to the goal at its ground speed, and with ``window_s`` > 0 also at
        ``window_points`` times spread evenly over ± ``window_s`` around it (the stretch of
        track the intruder flies while the ownship crosses), east and north, shape
        (n × window_points, 2) [m], threats in ICAO order."""
        goal = self._goal()
        pos = np.asarray(own.pos_enu_m[:2], dtype=float)
        to_goal = goal - pos
        dist = float(np.hypot(*to_goal))
        speed = max(own.ground_speed_mps, 1.0)
        v_own = to_goal / max(dist, 1e-6) * speed
        n = self.spec.window_points if self.spec.window_s > 0.0 else 1
        offsets = np.linspace(-self.spec.window_s, self.spec.window_s, n) if n > 1 else [0.0]
        points, _ = line_cpa_points(
            self._threats.sorted(), own.t_s, pos, v_own, list(offsets), dist / speed
        )
        return points

    # -- planning ---------------------------------------------------------------------------
    def problem(self, own: AircraftState, d_safe_m: float) -> GridMdp:
        """The MDP of the present situation: the scenario's grid, the predicted intruder
        positions and the goal (``thesis_2d_problem()`` is the shipped scenario's first)."""
        spec = self.spec
        cell = spec.grid_cell_m
        origin = np.asarray(spec.grid_origin_enu_m, dtype=float) + 0.5 * cell
        probe = GridMdp(
            shape=tuple(spec.grid_cells),
            cell_m=(cell, cell),
            origin_m=origin,
            actions=actions_2d(),
            goal=(0, 0),
            intruders_m=self.predicted_positions_m(own),
            reward_spec=_reward(REWARD_2D, spec, d_safe_m),
            gamma=GAMMA if spec.gamma is None else spec.gamma,
        )
        return replace(probe, goal=probe.cell_of(self._goal()))

    def _plan(self, own: AircraftState, perception: Perception, key: frozenset[int]) -> Plan | None:
        t0, c0 = time.perf_counter(), time.thread_time()
        mdp = self.problem(own, perception.d_safe_m)
        solution = mdp.solve("policy_iteration")
        start = mdp.cell_of(np.asarray(own.pos_enu_m[:2], dtype=float))
        cells = np.asarray(mdp.most_likely_path(solution.policy, start), dtype=int)
        solve_s, solve_cpu_s = time.perf_counter() - t0, time.thread_time() - c0
        self.solve_wall_s.append(solve_s)
        self.solve_cpu_s.append(solve_cpu_s)
        cell = self.spec.grid_cell_m
        centres = np.array([mdp.centre_m(tuple(c)) for c in cells], dtype=float)
        waypoints = corners(centres, 0.5 * cell)
        # Corners not at least a cell ahead along the course (the ownship's own cell centre,
        # one it is passing) would make the follower turn back: the path starts after them.
        course = np.array([math.sin(own.course_rad), math.cos(own.course_rad)])
        while len(waypoints) > 1 and float((waypoints[0] - own.pos_enu_m[:2]) @ course) < cell:
            waypoints = waypoints[1:]
        waypoints[-1] = self._goal()
        phase = AVOID if key else CRUISE
        on_path = self._near_flown(own)
        clear = on_path and self._flown_clear(own, mdp.intruders_m, mdp.reward_spec.d_safe_m)
        same = on_path and self._same_as_flown(waypoints)
        sent = phase != self.phase or ((key != self._sent_for or not clear) and not same)
        self.records.append(
            MdpPlanRecord(
                own.t_s,
                phase,
                tuple(int(c) for c in start),
                np.asarray(mdp.intruders_m, dtype=float).reshape(-1, 2),
                waypoints,
                mdp.centre_m(mdp.goal),
                tuple(sorted(key)),
                mdp.n_states,
                solve_s,
                solve_cpu_s,
                sent,
                iterations=solution.iterations,
                path_cells=cells,
            )
        )
        self._solved_for = key
        self._last_solve_s = own.t_s
        if not sent:
            return None
        self._flown = waypoints
        self._start = np.asarray(own.pos_enu_m[:2], dtype=float)
        self._sent_for = key
        self.phase = phase
        via = " ".join(f"({x:.0f}, {y:.0f})" for x, y in waypoints)
        note = (
            f"MDP path {sum(r.sent for r in self.records)} from cell {start} around "
            f"{len(key)} predicted conflict(s), {solution.iterations} policy iterations; "
            f"waypoints {via}"
        )
        return Plan(own.t_s, phase, PathTarget(waypoints.copy()), note=note)

    def _flown_dense(self) -> np.ndarray:
        """The path being flown from where it began, points about 5 m apart, (M, 2) [m]."""
        assert self._flown is not None and self._start is not None
        return densified(np.vstack([self._start, self._flown]), 5.0)

    def _near_flown(self, own: AircraftState) -> bool:
        """The ownship is within two cells of the path being flown (not off it, a waypoint
        missed, or past its end)."""
        if self._flown is None or self._start is None:
            return False
        dense = self._flown_dense()
        near = float(np.min(np.hypot(*(dense - own.pos_enu_m[:2]).T)))
        past_end = float(np.hypot(*(dense[-1] - own.pos_enu_m[:2]))) <= near + 1e-9
        cell = self.spec.grid_cell_m
        return near <= 2.0 * cell and not (past_end and near > cell)

    def _flown_clear(self, own: AircraftState, intruders_m: np.ndarray, d_safe_m: float) -> bool:
        """The rest of the path being flown keeps d_safe plus a cell from every predicted
        intruder position (then a new solve is not sent: the follower keeps its path)."""
        dense = self._flown_dense()
        k = int(np.argmin(np.hypot(*(dense - own.pos_enu_m[:2]).T)))
        ahead = dense[k:]
        margin = d_safe_m + self.spec.grid_cell_m
        return all(float(np.min(np.hypot(*(ahead - c).T))) >= margin for c in intruders_m)

    def _same_as_flown(self, waypoints: np.ndarray) -> bool:
        """The new corners are the last ones of the path being flown."""
        flown = self._flown
        if flown is None or len(waypoints) > len(flown):
            return False
        tail = flown[len(flown) - len(waypoints) :]
        return bool(np.all(np.hypot(*(tail - waypoints).T) < _SAME_WAYPOINT_M))


def _reward(base: RewardSpec, spec: MdpSpec, d_safe_m: float) -> RewardSpec:
    """The core's default reward with the scenario's values where it gives them."""
    given = {
        "w_intruder": spec.w_intruder,
        "w_goal": spec.w_goal,
        "sensing_range_m": spec.sensing_range_m,
        "goal_reward": spec.goal_reward,
        "collision_penalty": spec.collision_penalty,
    }
    d_safe = spec.d_safe_m if spec.d_safe_m is not None else d_safe_m
    return replace(base, d_safe_m=d_safe, **{k: v for k, v in given.items() if v is not None})


def build(params: MdpSpec, context: PlannerContext) -> MdpPlanner | EncounterMdpPlanner:
    """The 2-D grid-MDP planner of a scenario section (its ``type: mdp`` entry): the goal
    mode with a goal, else the encounter mode (``harness.plan.mdp.encounter2d``) with the
    follower's limits."""
    if params.goal_enu_m is not None:
        return MdpPlanner(params)
    planner = EncounterMdpPlanner.of(params, context.limits)
    planner.heading_rate_radps = context.max_heading_rate_radps
    planner.flight_route = context.route
    planner.hold_return = True
    return planner


build.Params = MdpSpec  # type: ignore[attr-defined]
