"""The scenario section of the DO-365 bands planner: ``planner: {type: bands, ...}``."""

from typing import Annotated, Literal

from pydantic import Field

from harness.plan.bands.volume import DMOD_M, HMD_M, LOOKAHEAD_S, TTHR_S, ZTHR_M
from harness.scenario.base import StrictModel as _Strict


class BandsSpec(_Strict):
    """DAA guidance bands (DO-365B, DAIDALUS) as a planner (``harness.plan.bands.planner``).

    Attributes
    ----------
    lookahead_s : float
        The bands' lookahead [s].
    detection_range_m : float
        Tracks farther than this, horizontally, are left out of the bands [m].
    dmod_m, hmd_m, zthr_m, tthr_s : float
        The well clear (``WCV_TAUMOD``, TCOA = 0): DMOD, HMD*, ZTHR [m] and TTHR [s]; DO-365B's
        0.66 NM, 0.66 NM, 450 ft and 35 s by default (a small-UAS well clear: 609.6, 609.6,
        76.2, 0).
    hold_s : float
        A resolution is kept at least this long before another replaces it, even when the
        bands reach it (hysteresis, DAIDALUS's 5 s) [s].
    buffer_deg : float
        How far beyond the band edge the resolution direction lies [deg].
    side_margin_deg : float
        The turn goes the shorter way from the present course unless the other side's
        escape is nearer the route by more than this [deg].
    max_vertical_speed_mps : float
        The vertical-speed bands and resolutions span ± this [m/s].
    vertical_buffer_mps : float
        How far beyond the band edge the resolution vertical speed lies [m/s].
    recovery : bool
        Inside a loss of well clear (or with every direction and vertical speed in
        conflict), fly the recovery guidance; False holds the present resolution.
    clear_for_s : float
        The route (its direction, level) must be conflict-free this long before the
        ownship is handed back to it [s].
    max_heading_rate_dps : float | None
        Largest heading rate of the planner's turns [deg/s]; None: the pilot's bound.
    rejoin_tolerance_m : float
        Back on the route's line within this cross-track distance [m].
    """

    type: Literal["bands"] = "bands"
    lookahead_s: Annotated[float, Field(gt=0.0, le=600.0)] = LOOKAHEAD_S
    detection_range_m: Annotated[float, Field(gt=0.0)] = 20000.0
    dmod_m: Annotated[float, Field(gt=0.0, le=20000.0)] = DMOD_M
    hmd_m: Annotated[float, Field(gt=0.0, le=20000.0)] = HMD_M
    zthr_m: Annotated[float, Field(gt=0.0, le=3000.0)] = ZTHR_M
    tthr_s: Annotated[float, Field(ge=0.0, le=300.0)] = TTHR_S
    hold_s: Annotated[float, Field(ge=0.0, le=120.0)] = 5.0
    buffer_deg: Annotated[float, Field(ge=0.0, le=45.0)] = 5.0
    side_margin_deg: Annotated[float, Field(ge=0.0, le=180.0)] = 20.0
    max_vertical_speed_mps: Annotated[float, Field(gt=0.0, le=50.0)] = 5.0
    vertical_buffer_mps: Annotated[float, Field(ge=0.0, le=10.0)] = 0.5
    recovery: bool = True
    clear_for_s: Annotated[float, Field(ge=0.0, le=600.0)] = 10.0
    max_heading_rate_dps: Annotated[float, Field(gt=0.0, le=20.0)] | None = None
    rejoin_tolerance_m: Annotated[float, Field(gt=0.0)] = 50.0


__all__ = ["BandsSpec"]
