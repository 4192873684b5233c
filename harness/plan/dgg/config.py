"""The DGG planner's parameters (a scenario's ``planner: {type: dgg}`` section, with the
pilot's heading-rate bound)."""

import math
from dataclasses import dataclass

from harness.plan.dgg.spec import DggSpec


@dataclass(frozen=True)
class DggConfig:
    """Parameters of the geometric guidance.

    Attributes
    ----------
    detection_range_m : float
        Detection distance R [m]: the avoidance starts when an intruder in conflict is
        this close.
    max_heading_rate_radps : float
        Largest heading rate of the manoeuvre [rad/s] (chapter 4: 2°/s).
    rejoin_tolerance_m : float
        Cross-track distance at which the ownship counts as back on its track [m].
    margin : float
        Multiplier on ψ* (1 = the thesis's geometry).
    lost_track_margin_s : float
        How long past its last predicted closest approach a threat whose track was lost
        is still avoided [s].
    go_around_below_m : float
        On final approach below this height above the runway, a conflict means a go-around
        instead of a turn [m] (0: never).
    final_approach_m : float
        How far before the threshold the final approach begins [m].
    """

    detection_range_m: float = 10000.0
    max_heading_rate_radps: float = math.radians(2.0)
    rejoin_tolerance_m: float = 50.0
    margin: float = 1.0
    lost_track_margin_s: float = 10.0
    go_around_below_m: float = 300.0
    final_approach_m: float = 10000.0

    @classmethod
    def from_spec(cls, spec: DggSpec, max_heading_rate_radps: float) -> "DggConfig":
        """The configuration of a scenario's ``planner: {type: dgg}`` section (every field
        but ``type`` and ``lag_correction``, which picks the planner's predictor), with the
        pilot's heading-rate bound [rad/s]."""
        fields = spec.model_dump(exclude=set(DGG_SPEC_ONLY))
        return cls(max_heading_rate_radps=max_heading_rate_radps, **fields)


DGG_SPEC_ONLY = ("type", "lag_correction")
"""Fields of the scenario's DGG section that are not :class:`DggConfig`'s."""
