"""How a scenario's run is judged: its pass criteria (``expect:``) and the NMAC it is judged by
(``metrics:``)."""

from typing import Annotated

from pydantic import Field

from harness.scenario.base import StrictModel as _Strict
from harness.scenario.control_expect import ControlExpect
from harness.scenario.runway import TouchdownExpect

__all__ = [
    "DetectionExpect",
    "Expect",
    "GoalExpect",
    "MetricsSpec",
    "NmacSpec",
    "RouteExpect",
    "Tracking",
]


class Tracking(_Strict):
    """Pass criteria on how well a pilot holds its targets.

    Errors are measured against the pilot's target whenever that target is steady (the
    commanded change is complete), starting ``settle_s`` after the run starts.
    """

    max_heading_error_deg: Annotated[float, Field(gt=0.0)] | None = None
    max_altitude_error_m: Annotated[float, Field(gt=0.0)] | None = None
    max_airspeed_error_mps: Annotated[float, Field(gt=0.0)] | None = None
    settle_s: Annotated[float, Field(ge=0.0)] = 5.0


class DetectionExpect(_Strict):
    """Pass criteria on the sensing side (scenarios with a ``link:`` section)."""

    all_conflicts_alerted: bool | None = None
    min_warning_time_s: Annotated[float, Field(ge=0.0)] | None = None
    no_false_alerts: bool | None = None
    no_link_loss: bool | None = None


class RouteExpect(_Strict):
    """Pass criteria on the ownship's return to its route: the line it started on (chapter 4), or
    its pilot's waypoints as flown."""

    max_final_cross_track_m: Annotated[float, Field(gt=0.0)] | None = None
    max_final_heading_error_deg: Annotated[float, Field(gt=0.0)] | None = None


class GoalExpect(_Strict):
    """Pass criterion: an aircraft comes within ``within_m`` of a goal point (horizontally)."""

    aircraft: str
    position_enu_m: tuple[float, float]
    within_m: Annotated[float, Field(gt=0.0)]


class Expect(_Strict):
    """Pass criteria checked by ``harness run --check`` and ``harness regress``."""

    min_separation_3d_m: Annotated[float, Field(ge=0.0)] | None = None
    min_horizontal_separation_m: Annotated[float, Field(ge=0.0)] | None = None
    max_min_separation_3d_m: Annotated[float, Field(ge=0.0)] | None = None
    no_nmac: bool | None = None
    max_loss_of_separation_s: Annotated[float, Field(ge=0.0)] | None = None
    completes: bool = True
    tracking: dict[str, Tracking] = Field(default={})
    control: dict[str, ControlExpect] = Field(default={})
    detection: DetectionExpect | None = None
    route: RouteExpect | None = None
    landed: bool | None = None
    touchdown: TouchdownExpect | None = None
    goal: GoalExpect | None = None


class NmacSpec(_Strict):
    """A near mid-air collision volume of the scenario's own: closer than ``horizontal_m``
    and ``vertical_m`` at once (the manned NMAC is 152.4 m and 30.48 m)."""

    horizontal_m: Annotated[float, Field(gt=0.0, le=10_000.0)]
    vertical_m: Annotated[float, Field(gt=0.0, le=10_000.0)]
    name: Annotated[str, Field(min_length=1, max_length=64)] = "the scenario's"


class MetricsSpec(_Strict):
    """How the run is judged: ``nmac`` replaces the manned NMAC (500 ft, 100 ft)."""

    nmac: NmacSpec | None = None
