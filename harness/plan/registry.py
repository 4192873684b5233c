"""Planners by name: a scenario's ``planner: {type: NAME}`` picks the builder.

A builder gets the planner's scenario section and a :class:`PlannerContext` — the ownship's
id, its start state, the heading-rate bound of its manoeuvres, the pilot's
:class:`~harness.plan.base.ManoeuvrePredictor`, the approach runway and the planner's own
random stream — and returns the planner, or None for
``type: none``. A new planner adds its section to ``harness/scenario/planners.py`` and its
builder to :data:`PLANNERS`.
"""

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from harness.errors import ScenarioError
from harness.plan.base import ManoeuvrePredictor, Planner
from harness.plan.bbo_planner import BboPlanner
from harness.plan.dgg import DggConfig, DggPlanner
from harness.plan.mdp3d_planner import Mdp3dPlanner
from harness.plan.mdp_planner import MdpPlanner
from harness.scenario.planners import BboSpec, DggSpec, Mdp3dSpec, MdpSpec, PlannerSpec
from harness.world.frames import EnuFrame
from harness.world.runway import Runway
from harness.world.state import AircraftState


@dataclass(frozen=True)
class PlannerContext:
    """What a planner is built with, besides its own section.

    Attributes
    ----------
    aircraft_id : str
        The ownship.
    start : AircraftState
        The ownship's state at the start.
    max_heading_rate_radps : float
        Largest heading rate of its manoeuvres [rad/s].
    predictor : ManoeuvrePredictor
        The pilot's prediction of the course it would fly.
    approach : Runway | None
        The runway the pilot flies an approach to, None without one.
    rng : numpy.random.Generator | None
        The planner's own random stream, derived from the run's seed (None: a planner that
        needs one draws from a fresh unseeded generator).
    reference_climb : Callable[[float], float] | None
        The climb rate [m/s] the pilot's landing references fly at a time [s] (its
        schedules), None when it has none.
    frame : EnuFrame | None
        The scenario's ENU frame, for a planner that plans in altitude (None: ENU heights
        are taken for altitudes).
    """

    aircraft_id: str
    start: AircraftState
    max_heading_rate_radps: float
    predictor: ManoeuvrePredictor
    approach: Runway | None = None
    rng: np.random.Generator | None = None
    reference_climb: Callable[[float], float] | None = None
    frame: EnuFrame | None = None


PlannerBuilder = Callable[[Any, PlannerContext], Planner | None]


def _none(spec: Any, context: PlannerContext) -> None:
    return None


def _dgg(spec: Any, context: PlannerContext) -> Planner:
    assert isinstance(spec, DggSpec)
    config = DggConfig.from_spec(spec, context.max_heading_rate_radps)
    profile = context.predictor.predict_course if spec.lag_correction else None
    return DggPlanner(config, profile, context.approach)


def _bbo(spec: Any, context: PlannerContext) -> Planner:
    assert isinstance(spec, BboSpec)
    rng = context.rng if context.rng is not None else np.random.default_rng()
    return BboPlanner(spec, rng, context.approach, context.frame)


def _mdp(spec: Any, context: PlannerContext) -> Planner:
    assert isinstance(spec, MdpSpec)
    return MdpPlanner(spec)


def _mdp3d(spec: Any, context: PlannerContext) -> Planner:
    assert isinstance(spec, Mdp3dSpec)
    return Mdp3dPlanner(spec, context.reference_climb)


PLANNERS: dict[str, PlannerBuilder] = {
    "none": _none,
    "dgg": _dgg,
    "bbo": _bbo,
    "mdp": _mdp,
    "mdp3d": _mdp3d,
}


def build_planner(spec: PlannerSpec, context: PlannerContext) -> Planner | None:
    """The planner a scenario section asks for.

    Raises
    ------
    ScenarioError
        For a planner type with no builder; the message lists the known ones.
    """
    try:
        builder = PLANNERS[spec.type]
    except KeyError:
        raise ScenarioError(
            f"aircraft {context.aircraft_id!r}: unknown planner type {spec.type!r}, expected "
            f"one of {', '.join(sorted(PLANNERS))}"
        ) from None
    return builder(spec, context)
