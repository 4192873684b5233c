"""The chapter 5 BBO path planner: its scenario section and its builder.

The optimiser is :mod:`harness.plan.bbo.optimiser`, the path problem
:mod:`harness.plan.bbo.path`, the planner :mod:`harness.plan.bbo.planner`; each is imported
when it is used.
"""

from typing import TYPE_CHECKING

from harness.plan.bbo.spec import BboSpec

if TYPE_CHECKING:
    from harness.plan.base import Planner, PlannerContext

__all__ = ["BboSpec", "build"]


def build(params: BboSpec, context: "PlannerContext") -> "Planner":
    """The BBO planner of a scenario section, drawing from the planner's own stream."""
    import numpy as np

    from harness.plan.bbo.planner import BboPlanner

    rng = context.rng if context.rng is not None else np.random.default_rng()
    return BboPlanner(params, rng, context.approach, context.frame)


build.Params = BboSpec  # type: ignore[attr-defined]
