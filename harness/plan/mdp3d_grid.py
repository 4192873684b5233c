"""The 3-D planner's grid: its frame along the course and the MDP with the corridor cost."""

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from harness.plan.mdp import GridMdp
from harness.plan.mdp.fan_numba import full_region

__all__ = ["CorridorMdp", "GridFrame"]


@njit(cache=True, nogil=True, fastmath=True)
def _subtract_corridor(
    ax: np.ndarray,
    az: np.ndarray,
    w_cross: float,
    w_vertical: float,
    line_x: float,
    line_z: np.ndarray,
    region: np.ndarray,
    out: np.ndarray,
) -> None:  # pragma: no cover - compiled; covered through CorridorMdp.state_reward
    """``out[s] -= w_cross·|x − line_x| + w_vertical·|z − line_z[iy]|`` over the region's
    cells (``region`` (ny, 4), ``line_z`` (ny,); ``w_vertical`` 0 leaves the height out)."""
    ny, nz = line_z.size, az.size
    for iy in range(ny):
        for ix in range(region[iy, 0], region[iy, 1]):
            c = w_cross * abs(ax[ix] - line_x)
            base = (ix * ny + iy) * nz
            for iz in range(region[iy, 2], region[iy, 3]):
                out[base + iz] -= c + w_vertical * abs(az[iz] - line_z[iy])


@dataclass(frozen=True, eq=False)
class CorridorMdp(GridMdp):
    """A :class:`GridMdp` whose cells also cost their distance from a reference line.

    Attributes
    ----------
    w_cross, w_vertical : float
        Cost per metre off the line across (axis 0) and up (axis 2) [1/m].
    line_x_m : float
        The line's across coordinate [m].
    line_z_m : numpy.ndarray | None
        Its height in each row along, shape (ny,) [m]; None: no vertical term.
    """

    w_cross: float = 0.0
    w_vertical: float = 0.0
    line_x_m: float = 0.0
    line_z_m: np.ndarray | None = None

    def state_reward(
        self, region: np.ndarray | None = None, out: np.ndarray | None = None
    ) -> np.ndarray:
        """The core's r(s) less the corridor cost (the goal keeps its reward), shape (S,);
        ``region`` and ``out`` as the core's."""
        r = super().state_reward(region, out)
        ax, _, az = self.axes_m()
        if region is None:
            region = full_region(np.asarray(self.shape, dtype=np.int64))
        line_z = self.line_z_m
        w_vertical = self.w_vertical
        if line_z is None:
            line_z, w_vertical = np.zeros(self.shape[1]), 0.0
        goal = self.goal_state
        keep = r[goal]
        _subtract_corridor(
            ax,
            az,
            self.w_cross,
            w_vertical,
            self.line_x_m,
            np.ascontiguousarray(line_z, dtype=np.float64),
            np.ascontiguousarray(region, dtype=np.int64),
            r,
        )
        r[goal] = keep
        return r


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
