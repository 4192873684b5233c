"""The 3-D planner's record of one solve: the summary's and the ``/planner`` log's, with the
MDP it solved (rebuilt by :meth:`~harness.plan.mdp.corridor.CorridorMdp.from_record`)."""

from dataclasses import dataclass
from typing import Any

import numpy as np

from harness.plan.mdp.grid3d import GridFrame

__all__ = ["Mdp3dPlanRecord"]


@dataclass(frozen=True)
class Mdp3dPlanRecord:
    """One solve, for the summary and the ``/planner`` log (see :meth:`message`)."""

    t_s: float
    phase: str
    start_cell: tuple[int, ...]
    intruders_enu_m: np.ndarray  # (n, 3)
    waypoints_enu_m: np.ndarray  # (W, 3)
    goal_enu_m: np.ndarray  # (3,)
    threats: tuple[int, ...]
    cells_solved: int  # the forward cone of the start cell
    solve_s: float  # wall time of building and solving (not logged)
    solve_cpu_s: float  # its CPU time, this thread's (not logged)
    sent: bool
    problem: dict[str, Any]  # the MDP solved, CorridorMdp.to_record() (grid axes)
    frame: GridFrame  # where the grid lies in ENU

    def message(self) -> dict[str, Any]:
        """A JSON-able record: everything but the wall times (``problem`` rebuilds the MDP
        solved, ``CorridorMdp.from_record``; ``frame`` places its grid axes in ENU)."""
        frame = {
            "origin_enu_m": self.frame.origin_enu_m.tolist(),
            "course_rad": self.frame.course_rad,
        }
        return {
            "t_s": self.t_s,
            "kind": "path",
            "phase": self.phase,
            "start_cell": [int(c) for c in self.start_cell],
            "intruders_enu_m": np.round(self.intruders_enu_m, 2).tolist(),
            "waypoints_enu_m": np.round(self.waypoints_enu_m, 2).tolist(),
            "goal_enu_m": np.round(self.goal_enu_m, 2).tolist(),
            "threats": [int(t) for t in self.threats],
            "cells_solved": int(self.cells_solved),
            "sent": self.sent,
            "problem": self.problem,
            "frame": frame,
        }
