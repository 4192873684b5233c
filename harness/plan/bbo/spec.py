"""The scenario section of the chapter 5 BBO planner: ``planner: {type: bbo, ...}``."""

from typing import Annotated, Literal

from pydantic import Field

from harness.scenario.base import StrictModel as _Strict


class BboSpec(_Strict):
    """The chapter 5 BBO path planner (``harness.plan.bbo.planner``).

    Attributes
    ----------
    detection_range_m : float
        An intruder in conflict is acted on when its track is this close, horizontally [m].
    threat_weight : float
        J_t of eq. (21): the factor on a segment that crosses a safety zone [-], ≥ 1.
    zone_radius_m : float
        Radius of the safety zone around each predicted conflict point [m].
    waypoints : int
        k, the waypoints of a path, start and goal included (the thesis's 20).
    range_m, height_m : float
        Along-track length and height of the planning range (the thesis's 10000 × 1000 m).
    floor_height_m : float
        Lowest altitude of the range above the approach runway (above the origin without
        one) [m].
    max_path_angle_deg : float
        Segments steeper than this flight-path angle are weighted by J_t like a crossing
        (the follower's pitch and elevator limits cannot fly much steeper) [deg].
    population, generations : int
        BBO habitats and generations of one run (the thesis's 30 and 500).
    restarts : int
        Independent BBO runs per plan; the best is flown.
    mutation_max : float
        m_max of eq. (43) [probability per variable and generation].
    moving : bool
        Cost each segment against the intruders' predicted motion instead of fixed points.
    replan_tolerance_m : float
        Replan when a predicted conflict point moves by more than this [m].
    lost_track_margin_s : float
        A threat whose track is lost counts as clear this long after its predicted CPA [s].
    """

    type: Literal["bbo"] = "bbo"
    detection_range_m: Annotated[float, Field(gt=0.0)] = 5000.0
    threat_weight: Annotated[float, Field(ge=1.0, le=1000.0)] = 10.0
    zone_radius_m: Annotated[float, Field(gt=0.0, le=1000.0)] = 250.0
    waypoints: Annotated[int, Field(ge=3, le=200)] = 20
    range_m: Annotated[float, Field(gt=0.0, le=100000.0)] = 10000.0
    height_m: Annotated[float, Field(gt=0.0, le=10000.0)] = 1000.0
    floor_height_m: Annotated[float, Field(ge=0.0, le=10000.0)] = 100.0
    max_path_angle_deg: Annotated[float, Field(gt=0.0, le=45.0)] = 6.0
    population: Annotated[int, Field(ge=4, le=1000)] = 30
    generations: Annotated[int, Field(ge=1, le=100000)] = 500
    restarts: Annotated[int, Field(ge=1, le=100)] = 8
    mutation_max: Annotated[float, Field(ge=0.0, le=1.0)] = 0.005
    moving: bool = False
    replan_tolerance_m: Annotated[float, Field(gt=0.0)] = 300.0
    lost_track_margin_s: Annotated[float, Field(ge=0.0, le=600.0)] = 10.0
