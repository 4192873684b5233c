"""The scenario section of the chapter 5 BBO planner: ``planner: {type: bbo, ...}``.

Every field but ``type`` and ``plane`` may be left out. In an encounter (the route mode,
:mod:`harness.plan.bbo.placement`) a field left out is derived from the ownship's speed,
turn radius and climb limits and from the encounter (D_safe, the conflicts' predicted
positions); on a landing approach (the thesis's mode, :mod:`harness.plan.bbo.planner`) it
takes the value of :class:`LandingSpec`, the planner's defaults before the route mode
existed, so that the thesis scenario keeps its set-up.
"""

from typing import Annotated, Literal

from pydantic import Field

from harness.scenario.base import StrictModel as _Strict

Plane = Literal["horizontal", "vertical"]


class BboSpec(_Strict):
    """The chapter 5 BBO path planner (``harness.plan.bbo``).

    Attributes
    ----------
    plane : {"horizontal", "vertical"} | None
        The plane of the waypoint offsets: cross-track offsets (``horizontal``) or altitude
        offsets (``vertical``) along the route. None: vertical on a landing approach (the
        thesis's planner), horizontal otherwise.
    detection_range_m : float | None
        An intruder in conflict is acted on when its track is this close, horizontally [m].
        Route mode, None: every conflict the detector reports (its lookahead bounds them).
    threat_weight : float | None
        J_t of eq. (21): the factor on a segment that crosses a safety zone [-], ≥ 1.
    zone_radius_m : float | None
        Radius of the safety zone around each predicted conflict point [m]. Route mode,
        None: D_safe × ``ZONE_MARGIN`` of :mod:`harness.plan.bbo.placement`.
    waypoints : int | None
        k, the waypoints of a path, start and goal included (the thesis's 20). Route mode,
        None: from the length of the problem and the turn radius.
    range_m : float | None
        Along-track length of the planning range (the thesis's 10000 m) [m]. Route mode,
        None: beyond the farthest predicted conflict point by the zone and two turn radii.
    height_m : float | None
        Landing: height of the planning range (the thesis's 1000 m) [m]. Route mode: the
        largest offset from the route either side [m]; None: from the zone and the turn
        radius (horizontal) or the climb limit over the range (vertical).
    floor_height_m : float | None
        Lowest altitude of a path above the approach runway (above the origin without
        one) [m].
    max_path_angle_deg : float | None
        Segments steeper than this flight-path angle are weighted by J_t like a crossing
        (the follower's pitch and elevator limits cannot fly much steeper) [deg]. Route
        mode, vertical: None is the smaller of 6° and half the pitch limits.
    population : int | None
        BBO habitats of one run (the thesis's 30).
    generations : int | None
        Generations of one run (the thesis's 500). Route mode, None: sized to the number
        of variables.
    restarts : int | None
        Independent BBO runs per plan; the best is flown. Route mode, None: 3 (alternating
        the two encodings).
    mutation_max : float | None
        m_max of eq. (43) [probability per variable and generation].
    moving : bool | None
        Cost each segment against the intruders' predicted motion instead of fixed points.
        None: true in the route mode (in a crossing the point of closest approach moves
        with the path), false on a landing.
    replan_tolerance_m : float | None
        Replan when a predicted conflict point moves by more than this [m]. Route mode,
        None: D_safe × ``REPLAN_FRACTION``.
    lost_track_margin_s : float | None
        A threat whose track is lost counts as clear this long after its predicted CPA [s].
    """

    type: Literal["bbo"] = "bbo"
    plane: Plane | None = None
    detection_range_m: Annotated[float, Field(gt=0.0)] | None = None
    threat_weight: Annotated[float, Field(ge=1.0, le=1000.0)] | None = None
    zone_radius_m: Annotated[float, Field(gt=0.0, le=100000.0)] | None = None
    waypoints: Annotated[int, Field(ge=3, le=200)] | None = None
    range_m: Annotated[float, Field(gt=0.0, le=1000000.0)] | None = None
    height_m: Annotated[float, Field(gt=0.0, le=100000.0)] | None = None
    floor_height_m: Annotated[float, Field(ge=0.0, le=10000.0)] | None = None
    max_path_angle_deg: Annotated[float, Field(gt=0.0, le=45.0)] | None = None
    population: Annotated[int, Field(ge=4, le=1000)] | None = None
    generations: Annotated[int, Field(ge=1, le=100000)] | None = None
    restarts: Annotated[int, Field(ge=1, le=100)] | None = None
    mutation_max: Annotated[float, Field(ge=0.0, le=1.0)] | None = None
    moving: bool | None = None
    replan_tolerance_m: Annotated[float, Field(gt=0.0)] | None = None
    lost_track_margin_s: Annotated[float, Field(ge=0.0, le=600.0)] | None = None

    def landing(self) -> "LandingSpec":
        """The landing planner's settings: the fields given, the landing defaults for the
        rest."""
        given = {k: v for k, v in self.model_dump().items() if v is not None}
        given.pop("plane", None)
        return LandingSpec.model_validate(given)


class LandingSpec(BboSpec):
    """The settings of the landing planner (:class:`harness.plan.bbo.planner.BboPlanner`):
    :class:`BboSpec` with every number filled in (the values below when not given)."""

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
