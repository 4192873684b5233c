"""Chapter 5's longitudinal path cost, eqs. (20)–(22), compiled over habitats, and its DP optimum.

The path
--------
A path is ``k`` waypoints in the along-track/altitude plane (x along the track, z up, the
thesis's Step 1 frame with (0, 0) at the bottom left of the range): a fixed start at
``(0, start_alt_m)``, a fixed goal at ``(range_m, goal_alt_m)`` and ``k − 2`` inner waypoints
at fixed, equally spaced stations ``x_i = i · range_m / (k − 1)``. The decision variables
(one habitat's SIVs) are the inner altitudes, bounded by the range's floor and ceiling. The
thesis (Step 1–2, L999–L1003) gives a 10000 m × 1000 m range in 500 m × 50 m cells and
k = 20 waypoints but not how 20 waypoints sit on 21 grid columns, nor whether a waypoint is
(x, z) or only z; here a waypoint is an altitude at its station, the path is x-monotone, and
the altitudes are continuous (the 50 m cells only fix the frame and the bounds).

The cost
--------
The path cost is the sum over segments of eq. (20)/(21): the segment's Euclidean length,
eq. (22) (2-D here), multiplied by the threat weight ``J_t`` when it crosses a safety zone — a
circle of radius ``R_zone`` around a predicted conflict point. "Crosses" means that some point
of the segment is closer than ``R_zone`` to the centre (a tangent segment does not cross); a
segment crossing several zones is weighted by ``J_t`` once. The thesis gives neither ``J_t``
nor ``R_zone`` (reference §0.3). Defaults: ``J_t = 10``, so that crossing is never worth it
while a detour exists (a crossing segment of ≈ 530 m would cost ≈ 5 km, far more than any
detour within the range); ``R_zone = 150 m`` (≈ 500 ft, the NMAC horizontal radius): the
thesis's only D_safe, 1852 m, is wider than the 1000 m range itself.

Moving intruders (``moving=True``): the UAV flies the path at a constant ground speed from the
start at t = 0; the centre of each zone moves at its intruder's constant velocity from its
position at t = 0. A segment is weighted when the UAV, flying it, comes closer than ``R_zone``
to an intruder: the minimum over the segment's time interval of the relative distance, with
eq. (16)'s τ (as in :func:`harness.geometry.tau_from_products_s`, the same co-moving
threshold) clipped to the interval. The static cost is the same computation with the
intruders at rest, over the segment's parameter instead of time. Both are one compiled pass
over paths × segments × zones (:func:`harness.plan.bbo.kernel.path_cost_kernel`); the DP's
stage costs, over grids of altitude pairs, are the numpy form of the same static formula.

The DP optimum
--------------
The cost is a sum over consecutive waypoint pairs, so with the altitudes restricted to a grid
dynamic programming over stations finds the exact optimum of the discretised problem
(:func:`dp_optimum`; static zones only: the moving cost depends on the time, hence on the
whole path flown before).
"""

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from harness.geometry import tau_from_products_s
from harness.plan.bbo.kernel import path_cost_kernel

__all__ = [
    "DpOptimum",
    "PathProblem",
    "chapter5_problem",
    "dp_optimum",
    "full_altitudes_m",
    "path_cost",
    "path_cost_function",
]

FloatArray = NDArray[np.float64]

THREAT_WEIGHT = 10.0  # J_t of eq. (21), not given by the thesis (see the module docstring)
ZONE_RADIUS_M = 150.0  # [m] radius of a safety zone, not given by the thesis
GROUND_SPEED_MPS = 80.0  # [m/s] the chapter 5 UAV's airspeed (Table 5.3), still air


def _empty_points() -> FloatArray:
    return np.zeros((0, 2))


@dataclass(frozen=True)
class PathProblem:
    """One longitudinal path-planning problem of chapter 5.

    Attributes
    ----------
    start_alt_m, goal_alt_m : float
        Altitudes of the fixed start (x = 0) and goal (x = ``range_m``) [m].
    conflicts_m : numpy.ndarray
        Centres of the safety zones, (along-track x, altitude z), shape (C, 2) [m]: the
        predicted conflict points, or with ``moving=True`` the intruders' positions at t = 0.
    intruder_vel_mps : numpy.ndarray
        Velocities of the zone centres (x, z), shape (C, 2) [m/s]; used only with
        ``moving=True``. Default: at rest.
    waypoints : int
        k, waypoints including start and goal (≥ 3); the thesis's 20.
    range_m : float
        Along-track extent of the range [m]; the thesis's 10000 m.
    floor_m, ceiling_m : float
        Altitude bounds of the inner waypoints [m]; the thesis's 0 and 1000 m.
    threat_weight : float
        J_t of eq. (21) [-], ≥ 1.
    zone_radius_m : float
        Radius of each safety zone [m].
    ground_speed_mps : float
        Constant ground speed along the path [m/s], for ``moving=True``.
    """

    start_alt_m: float
    goal_alt_m: float
    conflicts_m: FloatArray = field(default_factory=_empty_points)
    intruder_vel_mps: FloatArray | None = None
    waypoints: int = 20
    range_m: float = 10000.0
    floor_m: float = 0.0
    ceiling_m: float = 1000.0
    threat_weight: float = THREAT_WEIGHT
    zone_radius_m: float = ZONE_RADIUS_M
    ground_speed_mps: float = GROUND_SPEED_MPS

    def __post_init__(self) -> None:
        c = np.asarray(self.conflicts_m, dtype=np.float64).reshape(-1, 2)
        v = (
            np.zeros_like(c)
            if self.intruder_vel_mps is None
            else np.asarray(self.intruder_vel_mps, dtype=np.float64).reshape(-1, 2)
        )
        if v.shape != c.shape:
            raise ValueError(
                f"intruder_vel_mps must have the shape of conflicts_m {c.shape}; got {v.shape}"
            )
        if self.waypoints < 3 or not self.floor_m < self.ceiling_m or self.threat_weight < 1.0:
            raise ValueError(
                f"expected waypoints ≥ 3, floor < ceiling, threat_weight ≥ 1; got "
                f"{self.waypoints}, {self.floor_m}, {self.ceiling_m}, {self.threat_weight}"
            )
        object.__setattr__(self, "conflicts_m", c)
        object.__setattr__(self, "intruder_vel_mps", v)
        stations = np.linspace(0.0, self.range_m, self.waypoints)
        stations.setflags(write=False)
        object.__setattr__(self, "_stations_m", stations)

    @property
    def stations_m(self) -> FloatArray:
        """Along-track positions of all k waypoints [m], shape (k,) (read-only)."""
        stations: FloatArray = self.__dict__["_stations_m"]
        return stations

    @property
    def dimension(self) -> int:
        """Number of decision variables, k − 2."""
        return self.waypoints - 2

    @property
    def lower_m(self) -> FloatArray:
        """Lower bounds of the decision variables [m], shape (k − 2,)."""
        return np.full(self.dimension, self.floor_m)

    @property
    def upper_m(self) -> FloatArray:
        """Upper bounds of the decision variables [m], shape (k − 2,)."""
        return np.full(self.dimension, self.ceiling_m)


def chapter5_problem(conflicts: int = 3) -> PathProblem:
    """The chapter-5-sized benchmark instance: a 10 km × 1 km range, k = 20, 1–3 conflicts.

    The thesis gives no geometry (reference §1.6); this go-around climbs from 300 m to the
    900 m pattern altitude with the predicted conflicts on and near the straight climb.

    Parameters
    ----------
    conflicts : int
        How many of the three conflict points (2000, 420), (5000, 580), (8000, 800) m to use.

    Returns
    -------
    PathProblem
        The instance, static zones.
    """
    points = np.array([[2000.0, 420.0], [5000.0, 580.0], [8000.0, 800.0]])
    return PathProblem(start_alt_m=300.0, goal_alt_m=900.0, conflicts_m=points[:conflicts])


def full_altitudes_m(problem: PathProblem, x: ArrayLike) -> FloatArray:
    """All k altitudes of the paths, start and goal included.

    Parameters
    ----------
    problem : PathProblem
        The problem.
    x : array_like
        Inner altitudes [m], shape (P, k − 2) or (k − 2,).

    Returns
    -------
    numpy.ndarray
        Altitudes [m], shape (P, k).
    """
    z = np.atleast_2d(np.asarray(x, dtype=np.float64))
    if z.shape[1] != problem.dimension:
        raise ValueError(f"expected (P, {problem.dimension}) altitudes; got {z.shape}")
    full = np.empty((z.shape[0], problem.waypoints))
    full[:, 0] = problem.start_alt_m
    full[:, 1:-1] = z
    full[:, -1] = problem.goal_alt_m
    return full


def _min_distance2(
    r0x: FloatArray, r0z: FloatArray, vx: FloatArray, vz: FloatArray, t_end: FloatArray | float
) -> FloatArray:
    """Squared minimum over s ∈ [0, t_end] of |r0 + v s|², elementwise (any broadcast shape)."""
    rv = r0x * vx + r0z * vz
    vv = np.broadcast_to(vx * vx + vz * vz, rv.shape)
    s = tau_from_products_s(rv, vv)  # eq. (16)
    np.clip(s, 0.0, t_end, out=s)  # the closest point within the segment
    dx = r0x + vx * s
    dz = r0z + vz * s
    return np.asarray(dx * dx + dz * dz)


def _segment_costs(problem: PathProblem, x0: Any, z0: Any, x1: Any, z1: Any) -> FloatArray:
    """Eqs. (20)–(22) for static zones: segment lengths, × J_t where a zone is crossed.

    ``x0, z0`` and ``x1, z1`` are the segments' ends [m], float arrays (or floats) that
    broadcast together to the result's shape.
    """
    dx, dz = x1 - x0, z1 - z0
    length = np.sqrt(dx * dx + dz * dz)  # eq. (22)
    if not len(problem.conflicts_m):
        return np.asarray(length)
    # All zones at once on a leading axis: one pass of numpy calls, not one per zone.
    cx, cz = _zone_axis(problem.conflicts_m, np.ndim(length))
    d2 = _min_distance2(x0 - cx, z0 - cz, dx, dz, 1.0)
    crossed = (d2 < problem.zone_radius_m**2).any(axis=0)
    return np.where(crossed, problem.threat_weight * length, length)  # eqs. (20), (21)


def _zone_axis(points: FloatArray, ndim: int) -> tuple[FloatArray, FloatArray]:
    """The two columns of ``points`` (C, 2) reshaped to (C,) + (1,) * ndim for broadcasting."""
    shape = (points.shape[0],) + (1,) * ndim
    return points[:, 0].reshape(shape), points[:, 1].reshape(shape)


def path_cost(problem: PathProblem, x: ArrayLike, *, moving: bool = False) -> FloatArray:
    """Chapter 5 path cost, eqs. (20)–(22) summed over the k − 1 segments, of P paths.

    Parameters
    ----------
    problem : PathProblem
        The problem.
    x : array_like
        Inner altitudes [m], shape (P, k − 2) (a single (k − 2,) path is P = 1).
    moving : bool
        Cost each segment against the intruders where they are when the UAV flies it
        (constant ground speed from the start at t = 0) instead of static zones.

    Returns
    -------
    numpy.ndarray
        Costs [m, weighted], shape (P,).
    """
    return path_cost_function(problem, moving=moving)(np.atleast_2d(np.asarray(x)))


def path_cost_function(
    problem: PathProblem, *, moving: bool = False
) -> Callable[[FloatArray], FloatArray]:
    """The cost of ``problem`` as a function of a population, for
    :func:`harness.plan.bbo.optimiser.minimize`.

    Parameters
    ----------
    problem : PathProblem
        The problem.
    moving : bool
        As in :func:`path_cost`.

    Returns
    -------
    callable
        ``cost(X)`` with X of shape (P, k − 2) [m] returning shape (P,): one call of the
        compiled :func:`harness.plan.bbo.kernel.path_cost_kernel`, no numpy temporaries.
    """

    # Everything the kernel reads, unpacked once: a call is then one compiled pass.
    stations = np.ascontiguousarray(problem.stations_m)
    centres = np.ascontiguousarray(problem.conflicts_m)
    velocities = np.ascontiguousarray(problem.intruder_vel_mps)
    args = (
        float(problem.start_alt_m),
        float(problem.goal_alt_m),
        centres,
        velocities,
        float(problem.zone_radius_m),
        float(problem.threat_weight),
        float(problem.ground_speed_mps),
        bool(moving),
    )

    dimension = problem.dimension

    def cost(x: FloatArray) -> FloatArray:
        z = np.ascontiguousarray(x, dtype=np.float64)  # no copy for minimize's populations
        if z.ndim != 2 or z.shape[1] != dimension:  # the kernel does not check its bounds
            raise ValueError(f"expected (P, {dimension}) altitudes; got {z.shape}")
        out = np.empty(z.shape[0])
        path_cost_kernel(stations, z, *args, out)
        return out

    return cost


@dataclass(frozen=True, slots=True)
class DpOptimum:
    """The exact optimum of the path problem with altitudes on a grid.

    Attributes
    ----------
    x : numpy.ndarray
        Optimal inner altitudes [m], shape (k − 2,).
    cost : float
        Their cost, :func:`path_cost` of ``x`` [m, weighted].
    altitude_step_m : float
        Grid step of the altitudes [m].
    """

    x: FloatArray
    cost: float
    altitude_step_m: float


def dp_optimum(problem: PathProblem, altitude_step_m: float) -> DpOptimum:
    """Dynamic programming over stations: the optimum with altitudes on a grid (static zones).

    Parameters
    ----------
    problem : PathProblem
        The problem (``intruder_vel_mps`` is ignored: zones at ``conflicts_m``).
    altitude_step_m : float
        Step of the altitude grid from ``floor_m`` to ``ceiling_m`` [m] (> 0); the ceiling is
        included when the step divides the height.

    Returns
    -------
    DpOptimum
        The optimal grid path and its cost.
    """
    if altitude_step_m <= 0:
        raise ValueError(f"altitude_step_m must be > 0; got {altitude_step_m}")
    n = int(np.floor((problem.ceiling_m - problem.floor_m) / altitude_step_m + 1e-9)) + 1
    grid = problem.floor_m + altitude_step_m * np.arange(n)
    xs = problem.stations_m
    k = problem.waypoints
    # Cost-to-come at station 1 from the fixed start, then one (n, n) relaxation per stage.
    value = _segment_costs(problem, xs[0], np.float64(problem.start_alt_m), xs[1], grid)
    back = np.empty((k - 3, n), dtype=np.intp)
    for i in range(1, k - 2):
        stage = _segment_costs(problem, xs[i], grid[:, None], xs[i + 1], grid[None, :])
        total = value[:, None] + stage
        back[i - 1] = np.argmin(total, axis=0)
        value = total[back[i - 1], np.arange(n)]
    last = _segment_costs(problem, xs[k - 2], grid, xs[k - 1], np.float64(problem.goal_alt_m))
    idx = int(np.argmin(value + last))
    path = [idx]
    for i in range(k - 4, -1, -1):
        idx = int(back[i, idx])
        path.append(idx)
    x = grid[np.array(path[::-1])]
    return DpOptimum(x=x, cost=float(path_cost(problem, x)[0]), altitude_step_m=altitude_step_m)
