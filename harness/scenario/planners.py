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


class BboSpec(_Strict):
    """The chapter 5 BBO path planner (``harness.plan.bbo_planner``).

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

    type: Literal["bbo"]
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


_Cells = Annotated[int, Field(ge=2, le=400)]


class MdpSpec(_Strict):
    """The chapter 6.1 grid-MDP planner (``harness.plan.mdp_planner``).

    Attributes
    ----------
    cells : tuple[int, int]
        Cells east and north of the grid (the thesis's 40 × 40).
    cell_m : float
        Side of a square cell [m] (the thesis's 20 m).
    area_origin_enu_m : tuple[float, float]
        ENU (east, north) of the grid's south-west corner [m]; the area spans
        ``cells × cell_m`` from there.
    goal_enu_m : tuple[float, float]
        ENU (east, north) of the goal; its cell is the MDP's absorbing goal [m].
    w_intruder : float | None
        w₁ of eq. (65) [1/m]; None keeps the core's default.
    w_goal : float | None
        w₂ of eq. (66) [1/m]; None keeps the core's default.
    d_safe_m : float | None
        d_safe of eq. (65) [m]; None takes the scenario's ``detect.d_safe_m``.
    sensing_range_m : float | None
        D_max of eq. (66) [m]; None keeps the core's default.
    goal_reward, collision_penalty : float | None
        Reward on entering the goal and the extra penalty inside d_safe of an intruder;
        None keeps the core's defaults.
    gamma : float | None
        Discount factor γ [-]; None keeps the core's default.
    replan_hz : float
        Rate at which the MDP is rebuilt from the latest tracks and re-solved while any
        threat is held [Hz]; a change of the conflict set re-solves at once.
    detection_range_m : float
        An intruder in conflict is acted on when its track is this close, horizontally [m].
    goal_reach_m : float
        The goal counts as reached within this horizontal distance [m].
    window_s : float
        Half-width of the time window around each threat's predicted conflict time over
        which its track is extrapolated into the MDP [s]; 0: the conflict point alone.
    window_points : int
        Points of that window (odd: the conflict point is one).
    """

    type: Literal["mdp"]
    cells: tuple[_Cells, _Cells] = (40, 40)
    cell_m: Annotated[float, Field(gt=0.0, le=10000.0)] = 20.0
    area_origin_enu_m: tuple[float, float] = (0.0, 0.0)
    goal_enu_m: tuple[float, float]
    w_intruder: Annotated[float, Field(ge=0.0)] | None = None
    w_goal: Annotated[float, Field(ge=0.0)] | None = None
    d_safe_m: Annotated[float, Field(gt=0.0)] | None = None
    sensing_range_m: Annotated[float, Field(gt=0.0)] | None = None
    goal_reward: float | None = None
    collision_penalty: Annotated[float, Field(ge=0.0)] | None = None
    gamma: Annotated[float, Field(gt=0.0, lt=1.0)] | None = None
    replan_hz: Annotated[float, Field(gt=0.0, le=100.0)] = 1.0
    detection_range_m: Annotated[float, Field(gt=0.0)] = 2000.0
    goal_reach_m: Annotated[float, Field(gt=0.0)] = 30.0
    window_s: Annotated[float, Field(ge=0.0, le=600.0)] = 0.0
    window_points: Annotated[int, Field(ge=1, le=51)] = 5


class Mdp3dSpec(_Strict):
    """The chapter 6.2 3-D grid-MDP planner (``harness.plan.mdp3d_planner``).

    The grid is placed when the first threat is seen: its "north" (the fan's forward axis)
    is the ownship's course then, the ownship is in the middle of its first row,
    ``below_m`` above the grid's floor (never below ``floor_m``).

    Attributes
    ----------
    cells : tuple[int, int, int]
        Cells across, along and up (the thesis's 150 × 150 × 100).
    cell_m : tuple[float, float, float]
        Cell size across, along and up [m] (the thesis's 100 × 100 × 10).
    below_m : float
        Height of the ownship above the grid's floor when it is placed [m].
    floor_m : float
        Lowest the floor may be, ENU up [m].
    goal_ahead_m : float
        The goal (the rejoin point on the reference line) lies this far along the course
        beyond the farthest predicted conflict [m].
    w_cross, w_vertical : float
        Cost per step per metre off the reference line across and up (the landing
        references' corridor; not in the thesis) [1/m].
    w_intruder, w_goal, d_safe_m, sensing_range_m, goal_reward, collision_penalty, gamma :
        The reward of eqs. (65)–(66) and the discount; None keeps ``REWARD_3D`` and
        ``GAMMA`` (``d_safe_m``: None takes ``REWARD_3D``'s).
    replan_hz : float
        Rate of the check of the path flown while a threat is held [Hz]: it is re-solved
        when it no longer keeps the clearance it was planned with from the threats'
        predicted positions (less half a cell); a change of the conflict set re-solves at
        once.
    detection_range_m : float
        An intruder in conflict is acted on when its track is this close [m].
    window_s : float
        Half-width of the window of predicted positions around each conflict time [s].
    window_points : int
        Points of that window.
    rejoin_reach_m : float
        The rejoin point counts as reached this far before it, along the course [m].
    max_cross_deg : float
        The path's lateral offsets are widened so that its legs leave the course by at most
        this angle (the MDP's diagonal moves are 45°, more than the aircraft turns in time
        at its roll-rate limit) [deg].
    hold_m : float
        Each lateral offset is held this far along before and after the cells that need it
        before it may shrink [m]: the follower's fly-by turns start a lead distance before
        a corner (about 1 km for 15° at 80 m/s with the RCAM's 3°/s roll rate) and would
        otherwise cut the widest part of a detour, where the conflict is.
    """

    type: Literal["mdp3d"]
    cells: tuple[_Cells, _Cells, _Cells] = (150, 150, 100)
    cell_m: tuple[float, float, float] = (100.0, 100.0, 10.0)
    below_m: Annotated[float, Field(ge=0.0)] = 500.0
    floor_m: float = 0.0
    goal_ahead_m: Annotated[float, Field(gt=0.0)] = 2000.0
    w_cross: Annotated[float, Field(ge=0.0)] = 0.002
    w_vertical: Annotated[float, Field(ge=0.0)] = 0.0005
    w_intruder: Annotated[float, Field(ge=0.0)] | None = None
    w_goal: Annotated[float, Field(ge=0.0)] | None = None
    d_safe_m: Annotated[float, Field(gt=0.0)] | None = None
    sensing_range_m: Annotated[float, Field(gt=0.0)] | None = None
    goal_reward: float | None = None
    collision_penalty: Annotated[float, Field(ge=0.0)] | None = None
    gamma: Annotated[float, Field(gt=0.0, lt=1.0)] | None = None
    replan_hz: Annotated[float, Field(gt=0.0, le=100.0)] = 1.0
    detection_range_m: Annotated[float, Field(gt=0.0)] = 5000.0
    window_s: Annotated[float, Field(ge=0.0, le=600.0)] = 3.0
    window_points: Annotated[int, Field(ge=1, le=51)] = 5
    rejoin_reach_m: Annotated[float, Field(ge=0.0)] = 50.0
    max_cross_deg: Annotated[float, Field(gt=0.0, le=45.0)] = 15.0
    hold_m: Annotated[float, Field(ge=0.0)] = 1000.0


def _planner_kind(value: object) -> str:
    if isinstance(value, dict):
        return str(value.get("type", ""))
    return str(getattr(value, "type", ""))


def _bare_name(value: object) -> object:
    """``planner: dgg`` → ``planner: {type: dgg}``."""
    return {"type": value} if isinstance(value, str) else value


PlannerSpec = Annotated[
    Annotated[DggSpec, Tag("dgg")]
    | Annotated[BboSpec, Tag("bbo")]
    | Annotated[MdpSpec, Tag("mdp")]
    | Annotated[Mdp3dSpec, Tag("mdp3d")]
    | Annotated[NoPlannerSpec, Tag("none")],
    Discriminator(_planner_kind),
    BeforeValidator(_bare_name),
]
"""Every planner's section; ``type`` picks one (see ``harness/plan/registry.py``)."""
