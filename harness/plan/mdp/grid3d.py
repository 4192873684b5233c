"""The 3-D planner's grid: its frame along the course, and the MDP with the corridor cost
(:class:`~harness.plan.mdp.corridor.CorridorMdp`, here for the planner's users)."""

import math
from dataclasses import dataclass

import numpy as np

from harness.plan.mdp.corridor import CorridorMdp

__all__ = ["CorridorMdp", "GridFrame"]


@dataclass(frozen=True)
class GridFrame:
    """Where an episode's grid lies: its local axes (across, along, up) in ENU.

    Attributes
    ----------
    origin_enu_m : numpy.ndarray
        ENU of the local origin (the ownship when the grid was placed, up = 0), (3,) [m].
    course_rad : float
        The grid's "north" as a course (clockwise from north) [rad].
    """

    origin_enu_m: np.ndarray
    course_rad: float

    def _axes(self) -> tuple[np.ndarray, np.ndarray]:
        c, s = math.cos(self.course_rad), math.sin(self.course_rad)
        return np.array([c, -s]), np.array([s, c])  # right, forward (east, north)

    def to_local(self, p_enu_m: np.ndarray) -> np.ndarray:
        """ENU → (across, along, up) [m], shape (..., 3)."""
        p = np.asarray(p_enu_m, dtype=float)
        right, fwd = self._axes()
        d = p[..., :2] - self.origin_enu_m[:2]
        return np.stack([d @ right, d @ fwd, p[..., 2]], axis=-1)

    def to_enu(self, q_m: np.ndarray) -> np.ndarray:
        """(across, along, up) → ENU [m], shape (..., 3)."""
        q = np.asarray(q_m, dtype=float)
        right, fwd = self._axes()
        en = self.origin_enu_m[:2] + q[..., :1] * right + q[..., 1:2] * fwd
        return np.concatenate([en, q[..., 2:3]], axis=-1)

    def vector_to_local(self, v_enu: np.ndarray) -> np.ndarray:
        """An ENU vector in local axes, shape (3,)."""
        right, fwd = self._axes()
        v = np.asarray(v_enu, dtype=float)
        return np.array([v[:2] @ right, v[:2] @ fwd, v[2]])
