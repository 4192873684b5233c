"""Chapter 6's grid Markov decision process (2-D and 3-D): model, solvers and problems."""

from harness.plan.mdp.actions import ActionSet, actions_2d, actions_3d
from harness.plan.mdp.corridor import CorridorMdp
from harness.plan.mdp.grid import GridMdp, MdpError
from harness.plan.mdp.problems import (
    LAYOUT_2D,
    LAYOUT_3D,
    Layout,
    chapter6_2d,
    chapter6_3d,
    layout_3d_problem,
    thesis_2d_problem,
    thesis_3d_problem,
)
from harness.plan.mdp.reward import RewardSpec
from harness.plan.mdp.solve import METHODS, MdpSolution

__all__ = [
    "LAYOUT_2D",
    "LAYOUT_3D",
    "METHODS",
    "ActionSet",
    "CorridorMdp",
    "GridMdp",
    "Layout",
    "MdpError",
    "MdpSolution",
    "RewardSpec",
    "actions_2d",
    "actions_3d",
    "chapter6_2d",
    "chapter6_3d",
    "layout_3d_problem",
    "thesis_2d_problem",
    "thesis_3d_problem",
]
