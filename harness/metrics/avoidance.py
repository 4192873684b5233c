"""What the ownship's avoidance did: when each phase started and how far it turned."""

import math
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Protocol, runtime_checkable


@dataclass(frozen=True)
class AvoidanceSummary:
    """The manoeuvres of a sense-and-avoid pilot over a run.

    Attributes
    ----------
    aircraft : str
        The ownship.
    planner : str
        Planner name.
    plans : int
        Plans issued.
    t_avoid_s, t_return_s, t_resume_s : float | None
        When the first turn, the turn back and the rejoin began [s].
    first_turn_deg : float | None
        The first plan's heading change, positive right [deg].
    psi_star_deg : float | None
        The largest turn ψ* commanded [deg].
    rho : float | None
        The influence factor ρ of the relative velocity (eq. 26).
    """

    aircraft: str
    planner: str
    plans: int
    t_avoid_s: float | None
    t_return_s: float | None
    t_resume_s: float | None
    first_turn_deg: float | None
    psi_star_deg: float | None
    rho: float | None


@runtime_checkable
class AvoidingPilot(Protocol):
    """A pilot that reports its avoidance."""

    def avoidance_summary(self) -> AvoidanceSummary:
        """Its avoidance so far."""
        ...


def avoidance_summaries(pilots: Iterable[object]) -> list[AvoidanceSummary]:
    """The avoidance record of every pilot that has one."""
    return [p.avoidance_summary() for p in pilots if isinstance(p, AvoidingPilot)]


def degrees_or_none(x: float | None) -> float | None:
    """Radians to degrees, keeping None."""
    return None if x is None else math.degrees(x)
