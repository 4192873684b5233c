"""Whether an aircraft reached a goal point: its closest horizontal approach to it (truth)."""

import math
from dataclasses import dataclass

import numpy as np

from harness.world.state import AircraftState


@dataclass(frozen=True)
class GoalSummary:
    """An aircraft's approach to a goal point.

    Attributes
    ----------
    aircraft : str
        Aircraft id.
    goal_enu_m : tuple[float, float]
        The goal (east, north) [m].
    min_distance_m : float
        Closest horizontal distance to it [m].
    t_min_s : float
        When [s].
    within_m : float
        The distance that counts as reaching it [m].
    reached_s : float | None
        First time within ``within_m`` [s], None if never.
    """

    aircraft: str
    goal_enu_m: tuple[float, float]
    min_distance_m: float
    t_min_s: float
    within_m: float
    reached_s: float | None


class GoalMonitor:
    """Follows one aircraft's horizontal distance to a goal point.

    Parameters
    ----------
    aircraft : str
        Aircraft id.
    goal_enu_m : tuple[float, float]
        The goal (east, north) [m].
    within_m : float
        Distance that counts as reaching it [m].
    """

    def __init__(self, aircraft: str, goal_enu_m: tuple[float, float], within_m: float) -> None:
        self.aircraft = aircraft
        self.goal = np.asarray(goal_enu_m, dtype=float)
        self._goal_e, self._goal_n = float(self.goal[0]), float(self.goal[1])
        self.within_m = within_m
        self._min = float("inf")
        self._t_min = float("nan")
        self._reached: float | None = None

    def update(self, s: AircraftState) -> None:
        """Add one sample."""
        d = math.hypot(float(s.pos_enu_m[0]) - self._goal_e, float(s.pos_enu_m[1]) - self._goal_n)
        if d < self._min:
            self._min, self._t_min = d, s.t_s
        if self._reached is None and d <= self.within_m:
            self._reached = s.t_s

    def summary(self) -> GoalSummary:
        """The approach so far."""
        goal = (float(self.goal[0]), float(self.goal[1]))
        return GoalSummary(
            self.aircraft, goal, self._min, self._t_min, self.within_m, self._reached
        )
