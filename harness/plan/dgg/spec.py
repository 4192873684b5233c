"""The scenario section of differential geometric guidance: ``planner: {type: dgg, ...}``."""

from typing import Annotated, Literal

from pydantic import Field

from harness.scenario.base import StrictModel as _Strict


class DggSpec(_Strict):
    """Differential geometric guidance (thesis chapter 4.1, ``harness.plan.dgg.planner``)."""

    type: Literal["dgg"] = "dgg"
    detection_range_m: Annotated[float, Field(gt=0.0)] = 10000.0
    rejoin_tolerance_m: Annotated[float, Field(gt=0.0)] = 50.0
    margin: Annotated[float, Field(gt=0.0, le=5.0)] = 1.0
    lag_correction: bool = True
    lost_track_margin_s: Annotated[float, Field(ge=0.0, le=600.0)] = 10.0
    go_around_below_m: Annotated[float, Field(ge=0.0, le=3000.0)] = 300.0
    final_approach_m: Annotated[float, Field(gt=0.0, le=50000.0)] = 10000.0
