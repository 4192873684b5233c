"""The chapter 5 BBO path planner: its scenario section and its builder.

Two modes share the optimiser (:mod:`harness.plan.bbo.optimiser`, eqs. 38–43) and eq. 21's
cost: on a landing approach, unless ``plane: horizontal`` is asked for, the thesis's planner
in the longitudinal plane (:mod:`harness.plan.bbo.planner`, every field defaulting to
:class:`~harness.plan.bbo.spec.LandingSpec`); in any other encounter the route mode
(:mod:`harness.plan.bbo.encounter`), which sizes its problem from the ownship and the
encounter (:mod:`harness.plan.bbo.placement`). Each module is imported when it is used.
"""

from typing import TYPE_CHECKING

from harness.plan.bbo.spec import BboSpec

if TYPE_CHECKING:
    from harness.plan.base import Planner, PlannerContext

__all__ = ["BboSpec", "build"]


def build(params: BboSpec, context: "PlannerContext") -> "Planner":
    """The BBO planner of a scenario section, drawing from the planner's own stream."""
    import numpy as np

    rng = context.rng if context.rng is not None else np.random.default_rng()
    if context.approach is not None and params.plane != "horizontal":
        from harness.plan.bbo.planner import BboPlanner

        return BboPlanner(params.landing(), rng, context.approach, context.frame)
    from harness.plan.bbo.encounter import RoutePlanner
    from harness.plan.bbo.placement import Performance
    from harness.plan.bbo.route_search import warm_up

    warm_up()  # the compiled kernels loaded (or compiled) here, not in the first plan
    performance = Performance.of(context.limits, context.max_heading_rate_radps)
    plane = params.plane or "horizontal"
    return RoutePlanner(params, rng, performance, context.start, plane, context.route)


build.Params = BboSpec  # type: ignore[attr-defined]
