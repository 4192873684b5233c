"""The planner section of a sense-and-avoid ownship: ``planner: {type: NAME, ...}``.

One tagged section per planner; ``type`` picks it, and ``harness.plan.registry`` builds the
planner from it. A bare name (``planner: dgg``) stands for that planner with its defaults.
"""

from typing import Annotated, Literal

from pydantic import BeforeValidator, Discriminator, Field, Tag

from harness.scenario.base import StrictModel as _Strict


class NoPlannerSpec(_Strict):
    """No planner: the ownship flies its original plan whatever it perceives."""

    type: Literal["none"]


class DggSpec(_Strict):
    """Differential geometric guidance (thesis chapter 4.1, ``harness.plan.dgg``)."""

    type: Literal["dgg"]
    detection_range_m: Annotated[float, Field(gt=0.0)] = 10000.0
    rejoin_tolerance_m: Annotated[float, Field(gt=0.0)] = 50.0
    margin: Annotated[float, Field(gt=0.0, le=5.0)] = 1.0
    lag_correction: bool = True
    lost_track_margin_s: Annotated[float, Field(ge=0.0, le=600.0)] = 10.0
    go_around_below_m: Annotated[float, Field(ge=0.0, le=3000.0)] = 300.0
    final_approach_m: Annotated[float, Field(gt=0.0, le=50000.0)] = 10000.0


def _planner_kind(value: object) -> str:
    if isinstance(value, dict):
        return str(value.get("type", ""))
    return str(getattr(value, "type", ""))


def _bare_name(value: object) -> object:
    """``planner: dgg`` → ``planner: {type: dgg}``."""
    return {"type": value} if isinstance(value, str) else value


PlannerSpec = Annotated[
    Annotated[DggSpec, Tag("dgg")] | Annotated[NoPlannerSpec, Tag("none")],
    Discriminator(_planner_kind),
    BeforeValidator(_bare_name),
]
"""Every planner's section; ``type`` picks one (see ``harness/plan/registry.py``)."""
