"""Differential geometric guidance (thesis chapter 4): its scenario section and its builder.

The planner itself is :mod:`harness.plan.dgg.planner`, imported when a scenario builds one.
"""

from typing import TYPE_CHECKING

from harness.plan.dgg.spec import DggSpec

if TYPE_CHECKING:
    from harness.plan.base import Planner, PlannerContext

__all__ = ["DggSpec", "build"]


def build(params: DggSpec, context: "PlannerContext") -> "Planner":
    """The DGG planner of a scenario section, with the pilot's turn prediction when
    ``lag_correction`` asks for it."""
    from harness.plan.dgg.planner import DggConfig, DggPlanner

    config = DggConfig.from_spec(params, context.max_heading_rate_radps)
    profile = context.predictor.predict_course if params.lag_correction else None
    return DggPlanner(config, profile, context.approach, context.route)


build.Params = DggSpec  # type: ignore[attr-defined]
