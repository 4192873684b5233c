"""One record of one grid-MDP solve, for both planners: the summary's, the ``/planner`` log's
(``docs/log-format.md``) and the figures'.

Every record carries the same fields — when, the phase it began, the ownship's cell, the
predicted intruder positions, the corners sent, the goal, the threats, the cells solved,
whether it was sent and its ``index`` (its place among the planner's solves) — and, where
the planner has them, the policy's path of cells and its improvement rounds (the 2-D
planner), the MDP solved (``problem``, :meth:`~harness.plan.mdp.corridor.CorridorMdp.to_record`)
and the grid's frame (``frame``: where grid axes lie in ENU). Wall and CPU times stay out of
the log, which is the same for the same seed.
"""

from dataclasses import dataclass
from typing import Any

import numpy as np

from harness.plan.mdp.grid3d import GridFrame

__all__ = ["MdpPlanRecord", "drain"]


@dataclass(frozen=True)
class MdpPlanRecord:
    """One MDP solve (see the module docstring).

    Attributes
    ----------
    t_s : float
        When it was made [s].
    phase : str
        The phase it began.
    start_cell : tuple[int, ...]
        The ownship's cell.
    intruders_enu_m : numpy.ndarray
        Predicted intruder positions used, ENU, shape (n, d), d = 2 or 3 [m].
    waypoints_enu_m : numpy.ndarray
        The corners sent to the follower, ENU, shape (W, d) [m].
    goal_enu_m : numpy.ndarray
        The goal cell's centre, ENU, shape (d,) [m].
    threats : tuple[int, ...]
        The ICAO addresses planned around.
    cells_solved : int
        Cells whose values the solve computed (the whole grid, or a fan's forward cone).
    solve_s : float
        Wall time of placing, building and solving the MDP and cutting its path [s].
    solve_cpu_s : float
        Its CPU time, this thread's [s].
    sent : bool
        Whether it was sent as a new plan.
    decimals : int
        Decimals the positions are logged with (2-D planner 3, 3-D planner 2).
    iterations : int | None
        Policy-improvement rounds (a policy-iteration solve).
    path_cells : numpy.ndarray | None
        The policy's most likely path, shape (K, d) cell indices.
    problem : dict | None
        The MDP solved, as its ``to_record()`` (the 3-D planner's landing mode).
    frame : GridFrame | None
        Where the grid's axes lie in ENU (None: the grid's axes are ENU's).
    """

    t_s: float
    phase: str
    start_cell: tuple[int, ...]
    intruders_enu_m: np.ndarray
    waypoints_enu_m: np.ndarray
    goal_enu_m: np.ndarray
    threats: tuple[int, ...]
    cells_solved: int
    solve_s: float
    solve_cpu_s: float
    sent: bool
    decimals: int = 3
    iterations: int | None = None
    path_cells: np.ndarray | None = None
    problem: dict[str, Any] | None = None
    frame: GridFrame | None = None

    def message(self, index: int) -> dict[str, Any]:
        """A JSON-able record, the ``index``-th of its planner: everything but the times of
        the solve and the decimals."""
        k = self.decimals
        out: dict[str, Any] = {
            "t_s": self.t_s,
            "kind": "path",
            "index": int(index),
            "phase": self.phase,
            "start_cell": [int(c) for c in self.start_cell],
            "intruders_enu_m": np.round(self.intruders_enu_m, k).tolist(),
            "waypoints_enu_m": np.round(self.waypoints_enu_m, k).tolist(),
            "goal_enu_m": np.round(self.goal_enu_m, k).tolist(),
            "threats": [int(t) for t in self.threats],
            "cells_solved": int(self.cells_solved),
            "sent": self.sent,
        }
        if self.iterations is not None:
            out["iterations"] = int(self.iterations)
        if self.path_cells is not None:
            out["path_cells"] = np.asarray(self.path_cells).astype(int).tolist()
        if self.problem is not None:
            out["problem"] = self.problem
        if self.frame is not None:
            out["frame"] = {
                "origin_enu_m": self.frame.origin_enu_m.tolist(),
                "course_rad": self.frame.course_rad,
            }
        return out


def drain(records: list[MdpPlanRecord], start: int) -> list[dict[str, Any]]:
    """The messages of ``records[start:]``, each with its index in ``records``."""
    return [r.message(start + i) for i, r in enumerate(records[start:])]
