"""The scenario's ``runways:`` entries and the landing criteria of ``expect:``."""

from typing import Annotated

from pydantic import Field, field_validator, model_validator

from harness.scenario.base import StrictModel as _Strict
from harness.scenario.position import GeodeticPosition, Position

RUNWAY_ID_PATTERN = r"^[A-Za-z0-9][A-Za-z0-9_-]{0,15}$"
ELEVATION_TOLERANCE_M = 1.0  # [m] a threshold's own height may differ this much from elevation_m
_EARTH_RADIUS_M = 6.371e6  # [m] mean radius, for the ENU plane's drop below the level surface


class RunwaySpec(_Strict):
    """One runway: a rectangle on flat ground, from its threshold along its heading.

    The threshold is the centre of the runway's start; ``heading_deg`` is the direction of
    landing (true). ``elevation_m`` is the runway's height above mean sea level, which is also
    the height of the simulated terrain (one elevation per scenario). The threshold's own
    height (``enu_m``'s up plus the origin's altitude, or ``alt_msl_m``) must agree with it.
    Touchdowns on it are judged hard when the sink rate exceeds ``crash_sink_rate_mps`` or the
    bank or pitch leave their ranges: the run then ends as crashed.
    """

    id: Annotated[str, Field(pattern=RUNWAY_ID_PATTERN)]
    threshold: Position
    heading_deg: Annotated[float, Field(ge=0.0, lt=360.0)]
    elevation_m: Annotated[float, Field(ge=-500.0, le=9000.0)]
    length_m: Annotated[float, Field(gt=0.0, le=10000.0)]
    width_m: Annotated[float, Field(gt=0.0, le=200.0)]
    aim_point_m: Annotated[float, Field(ge=0.0)] = 300.0
    crash_sink_rate_mps: Annotated[float, Field(gt=0.0, le=20.0)] = 3.0
    crash_bank_deg: Annotated[float, Field(gt=0.0, le=90.0)] = 10.0
    crash_pitch_min_deg: Annotated[float, Field(ge=-90.0, le=90.0)] = -5.0
    crash_pitch_max_deg: Annotated[float, Field(ge=-90.0, le=90.0)] = 15.0

    @model_validator(mode="after")
    def _inside(self) -> "RunwaySpec":
        if self.aim_point_m >= self.length_m:
            raise ValueError(
                f"aim_point_m = {self.aim_point_m:g} must lie on the runway "
                f"(less than length_m = {self.length_m:g})"
            )
        if self.crash_pitch_min_deg >= self.crash_pitch_max_deg:
            raise ValueError("crash_pitch_min_deg must be less than crash_pitch_max_deg")
        if isinstance(self.threshold, GeodeticPosition):
            gap = self.threshold.alt_msl_m - self.elevation_m
            if abs(gap) > ELEVATION_TOLERANCE_M:
                raise ValueError(
                    f"threshold alt_msl_m = {self.threshold.alt_msl_m:g} differs from "
                    f"elevation_m = {self.elevation_m:g} by {gap:+.1f} m"
                )
        return self


class TouchdownExpect(_Strict):
    """Bounds on the ownship's touchdown (``expect.touchdown``); each is optional.

    ``max_aim_point_distance_m`` bounds the distance from the aim point either way, along the
    runway; ``beyond_threshold_m`` [near, far] where along the runway from its threshold the
    touchdown must be (an autoland box: FAA AC 120-28D's 200–2700 ft is [61, 823]);
    ``max_centreline_offset_m`` the distance from the centreline.
    """

    max_sink_rate_mps: Annotated[float, Field(gt=0.0)] | None = None
    max_aim_point_distance_m: Annotated[float, Field(gt=0.0)] | None = None
    beyond_threshold_m: tuple[float, float] | None = None

    @field_validator("beyond_threshold_m")
    @classmethod
    def _ordered(cls, v: tuple[float, float] | None) -> tuple[float, float] | None:
        if v is not None and not v[0] < v[1]:
            raise ValueError(f"give [near, far] with near < far; got [{v[0]:g}, {v[1]:g}]")
        return v

    max_centreline_offset_m: Annotated[float, Field(gt=0.0)] | None = None
    max_bank_deg: Annotated[float, Field(gt=0.0)] | None = None
    runway: Annotated[str, Field(pattern=RUNWAY_ID_PATTERN)] | None = None


def check_runways(
    runways: list[RunwaySpec], origin_alt_m: float, approach_runways: dict[str, str]
) -> None:
    """Cross-checks of the ``runways:`` section against the rest of the scenario.

    Parameters
    ----------
    runways : list[RunwaySpec]
        The runways.
    origin_alt_m : float
        The scenario origin's altitude [m] (ENU up is height above it).
    approach_runways : dict[str, str]
        Aircraft id → the runway its pilot's approach names.

    Raises
    ------
    ValueError
        Repeated ids, runways at different elevations, an ENU threshold whose height
        disagrees with ``elevation_m``, or an approach naming no runway.
    """
    ids = [r.id for r in runways]
    dupes = sorted({i for i in ids if ids.count(i) > 1})
    if dupes:
        raise ValueError(f"runway ids must be unique, repeated: {', '.join(dupes)}")
    for r in runways:
        if not isinstance(r.threshold, GeodeticPosition):
            e, n, u = r.threshold.enu_m
            # The ENU plane rises above the level surface by d²/2R away from the origin.
            up = u + origin_alt_m + (e * e + n * n) / (2.0 * _EARTH_RADIUS_M)
            if abs(up - r.elevation_m) > ELEVATION_TOLERANCE_M:
                raise ValueError(
                    f"runway {r.id!r}: threshold enu_m up {r.threshold.enu_m[2]:g} m above the "
                    f"origin is {up:.1f} m MSL, but elevation_m = {r.elevation_m:g}"
                )
    if (
        runways
        and max(r.elevation_m for r in runways) - min(r.elevation_m for r in runways)
        > ELEVATION_TOLERANCE_M
    ):
        raise ValueError(
            "all runways of a scenario must share one elevation (the terrain is flat at it), got "
            + ", ".join(f"{r.id} {r.elevation_m:g} m" for r in runways)
        )
    for aid, rwy in approach_runways.items():
        if rwy not in ids:
            raise ValueError(
                f"aircraft {aid!r}: approach runway {rwy!r} is not in runways: "
                f"(expected one of {', '.join(ids) or 'none: the scenario has no runways'})"
            )
