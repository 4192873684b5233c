"""What the ownship's avoidance did: when each phase started and how far it turned."""

from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

import numpy as np


@dataclass(frozen=True)
class AvoidanceSummary:
    """The manoeuvres of a sense-and-avoid pilot over a run.

    Attributes
    ----------
    aircraft : str
        The ownship.
    planner : str
        The method as built: a built-in planner's type, a plug-in's name, ``none`` without
        one.
    plans : int
        Plans issued that were decisions: every plan but the revisions.
    phases : list[tuple[str, float]]
        Each decision's phase and when it was made [s], in order (DGG: ``avoid``, ``return``,
        ``resume``, possibly repeated).
    first_turn_deg : float | None
        The first heading plan's change from the initial heading, positive right [deg].
    details : dict[str, float | None]
        The planner's own figures (DGG: ``psi_star_deg``, the largest turn; ``rho``, the
        influence factor of eq. 26; ``avoidances``).
    planner_entry : str | None
        The ``module:attr`` of the builder the planner was built with (None without one).
    revisions : int
        Plans issued that only corrected the one in force (``Plan.revises``: a re-aimed
        intercept), flown and logged but not counted in ``plans`` or ``phases``.
    """

    aircraft: str
    planner: str
    plans: int
    phases: list[tuple[str, float]] = field(default_factory=list)
    first_turn_deg: float | None = None
    details: dict[str, float | None] = field(default_factory=dict)
    planner_entry: str | None = None
    revisions: int = 0

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> "AvoidanceSummary":
        """The summary from its JSON form (``/summary``'s ``avoidance[]``)."""
        return cls(
            aircraft=d["aircraft"],
            planner=d["planner"],
            plans=int(d["plans"]),
            phases=[(str(p), float(t)) for p, t in d.get("phases", [])],
            first_turn_deg=d.get("first_turn_deg"),
            details=dict(d.get("details", {})),
            planner_entry=d.get("planner_entry"),
            revisions=int(d.get("revisions", 0)),
        )

    def phase_start_s(self, phase: str) -> float | None:
        """When the first plan of a phase was made [s], None if none was."""
        return next((t for p, t in self.phases if p == phase), None)


@runtime_checkable
class AvoidingPilot(Protocol):
    """A pilot that reports its avoidance."""

    def avoidance_summary(self) -> AvoidanceSummary:
        """Its avoidance so far."""
        ...


@dataclass
class PlannerTiming:
    """Wall-clock cost of a planner over a run (kept out of the logged summary, which must
    repeat exactly for one seed).

    Attributes
    ----------
    calls : int
        Planner updates.
    plans : int
        Updates that made a plan.
    total_s : float
        Wall time of every update [s].
    plan_total_s : float
        Wall time of the updates that made a plan [s].
    plan_max_s : float
        The longest of those [s].
    plan_wall_s : list of float
        Wall time of each update that made a plan, in order [s].
    solve_wall_s, solve_cpu_s : list of float
        Wall and CPU time of each of the planner's own solves, for a planner that times them
        (a solve that makes no plan included) [s]; empty otherwise.
    """

    calls: int = 0
    plans: int = 0
    total_s: float = 0.0
    plan_total_s: float = 0.0
    plan_max_s: float = 0.0
    plan_wall_s: list[float] = field(default_factory=list)
    solve_wall_s: list[float] = field(default_factory=list)
    solve_cpu_s: list[float] = field(default_factory=list)

    def solves_line(self) -> str | None:
        """The solves' count, median and largest CPU and wall time, one line; None without."""
        if not self.solve_wall_s:
            return None
        cpu, wall = np.asarray(self.solve_cpu_s), np.asarray(self.solve_wall_s)
        return (
            f"{wall.size} solves: CPU median {np.median(cpu) * 1e3:.0f} ms, max "
            f"{cpu.max() * 1e3:.0f} ms; wall median {np.median(wall) * 1e3:.0f} ms, max "
            f"{wall.max() * 1e3:.0f} ms"
        )

    def add(self, wall_s: float, planned: bool) -> None:
        """Count one update that took ``wall_s`` [s]."""
        self.calls += 1
        self.total_s += wall_s
        if planned:
            self.plans += 1
            self.plan_total_s += wall_s
            self.plan_max_s = max(self.plan_max_s, wall_s)
            self.plan_wall_s.append(wall_s)


def avoidance_summaries(pilots: Iterable[object]) -> list[AvoidanceSummary]:
    """The avoidance record of every pilot that has one."""
    return [p.avoidance_summary() for p in pilots if isinstance(p, AvoidingPilot)]
