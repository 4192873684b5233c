"""The ``expect.control`` criteria: bounds on a flight controller's run statistics.

Each field bounds one :class:`harness.metrics.control.ControlSummary` figure; absent fields
are not checked. ``min_*`` fields are lower bounds, every other field an upper bound.
"""

from typing import Annotated

from pydantic import Field

from harness.scenario.base import StrictModel as _Strict

_Pos = Annotated[float, Field(gt=0.0)]
_NonNeg = Annotated[float, Field(ge=0.0)]


class ControlExpect(_Strict):
    """Pass criteria on one aircraft's flight control (checked by ``harness/metrics/control.py``).

    Actuator bounds apply to the controller's demands before clipping: keeping them inside
    the aircraft's limits means no saturation.
    """

    min_elevator_deg: float | None = None
    max_elevator_deg: float | None = None
    min_throttle_deg: float | None = None
    max_throttle_deg: float | None = None
    min_throttle_norm: float | None = None
    max_throttle_norm: float | None = None
    max_aileron_deg: _Pos | None = None
    max_rudder_deg: _Pos | None = None
    max_saturated_fraction: Annotated[float, Field(ge=0.0, le=1.0)] | None = None
    min_pitch_deg: float | None = None
    max_pitch_deg: float | None = None
    max_pitch_rate_dps: _Pos | None = None
    min_airspeed_mps: _NonNeg | None = None
    max_airspeed_mps: _Pos | None = None
    max_roll_deg: _Pos | None = None
    max_roll_rate_dps: _Pos | None = None
    max_pitch_error_rms_deg: _Pos | None = None
    max_pitch_error_deg: _Pos | None = None
    max_altitude_error_rms_m: _Pos | None = None
    max_altitude_error_m: _Pos | None = None
    max_heading_error_rms_deg: _Pos | None = None
    max_heading_error_deg: _Pos | None = None
    max_roll_error_rms_deg: _Pos | None = None
    max_roll_error_deg: _Pos | None = None
    max_settled_heading_error_deg: _Pos | None = None
