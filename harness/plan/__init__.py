"""Planning: what a sense-and-avoid planner is given, what it returns, and how it is built.

A planner author needs these: the :class:`Perception` a planner sees, the :class:`Plan` it
returns with one of its targets (:class:`HeadingTarget`, :class:`AltitudeProfile`,
:class:`PathTarget`, :class:`GoAround`, :class:`Rejoin`), the :class:`Planner` protocol it
meets, the :class:`AircraftState` its ``update`` is given (the ownship's own navigation
state) and the :class:`PlannerContext` its builder ``build(params, context)`` is given
(``docs/planners.md``). The built-in planners are the subpackages ``dgg``, ``bbo``, ``mdp``
and ``bands``, each imported only when a scenario names it.
"""

from harness.plan.base import (
    AltitudeProfile,
    GoAround,
    HeadingTarget,
    PathTarget,
    Perception,
    Plan,
    Planner,
    PlannerContext,
    Rejoin,
)
from harness.world.state import AircraftState

__all__ = [
    "AircraftState",
    "AltitudeProfile",
    "GoAround",
    "HeadingTarget",
    "PathTarget",
    "Perception",
    "Plan",
    "Planner",
    "PlannerContext",
    "Rejoin",
]
