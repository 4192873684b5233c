"""Planning: what a sense-and-avoid planner is given, what it returns, and how it is built.

A planner author needs these: the :class:`Perception` a planner sees, the :class:`Plan` it
returns with one of its targets (:class:`HeadingTarget`, :class:`AltitudeProfile`,
:class:`PathTarget`, :class:`GoAround`, :class:`Rejoin`), the :class:`Planner` protocol it
meets, the :class:`AircraftState` its ``update`` is given (the ownship's own navigation
state) and the :class:`PlannerContext` its builder ``build(params, context)`` is given
(``docs/planners.md``), and the pilot's route (:class:`FlightRoute`, :class:`Route`,
:func:`route_of`, the :class:`HandsBack` protocol). The built-in planners are the
subpackages ``dgg``, ``bbo``, ``mdp`` and ``bands``, each imported only when a scenario names
it.
"""

from harness.plan.base import (
    AltitudeProfile,
    GoAround,
    HandsBack,
    HeadingTarget,
    PathTarget,
    Perception,
    Plan,
    Planner,
    PlannerContext,
    Rejoin,
)
from harness.plan.route import FlightRoute, Route, route_of
from harness.world.state import AircraftState

__all__ = [
    "AircraftState",
    "AltitudeProfile",
    "FlightRoute",
    "GoAround",
    "HandsBack",
    "HeadingTarget",
    "PathTarget",
    "Perception",
    "Plan",
    "Planner",
    "PlannerContext",
    "Rejoin",
    "Route",
    "route_of",
]
