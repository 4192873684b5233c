"""The scenario sections of chapter 6's grid-MDP planners: ``planner: {type: mdp, ...}``
(2-D, ``harness.plan.mdp.planner2d``) and ``{type: mdp3d, ...}`` (3-D,
``harness.plan.mdp.planner3d``).

Both run in one of two modes. With their thesis fields (the 2-D planner's ``goal_enu_m``;
the 3-D planner's landing, an approach or landing references in the pilot) they fly chapter
6's set-ups as before; without them, in any encounter, each places its problem from the
ownship's route, performance and the predicted conflicts (``harness.plan.mdp.placement``,
``harness.plan.mdp.encounter``)."""

from typing import Annotated, Literal, Self

from pydantic import Field, model_validator

from harness.scenario.base import StrictModel as _Strict

_Cells = Annotated[int, Field(ge=2, le=400)]


class MdpRewardSpec(_Strict):
    """The reward of eqs. (65)–(66) and the discount, shared by both grid planners; None
    keeps the core's defaults (``harness.plan.mdp.problems``: ``REWARD_2D`` or ``REWARD_3D``,
    ``GAMMA``).

    Attributes
    ----------
    w_intruder : float | None
        w₁ of eq. (65) [1/m].
    w_goal : float | None
        w₂ of eq. (66) [1/m].
    d_safe_m : float | None
        d_safe of eq. (65) [m] (the 2-D planner's None takes the scenario's
        ``detect.d_safe_m``).
    sensing_range_m : float | None
        D_max of eq. (66) [m].
    goal_reward, collision_penalty : float | None
        Reward on entering the goal and the extra penalty inside d_safe of an intruder.
    gamma : float | None
        Discount factor γ [-].
    """

    w_intruder: Annotated[float, Field(ge=0.0)] | None = None
    w_goal: Annotated[float, Field(ge=0.0)] | None = None
    d_safe_m: Annotated[float, Field(gt=0.0)] | None = None
    sensing_range_m: Annotated[float, Field(gt=0.0)] | None = None
    goal_reward: float | None = None
    collision_penalty: Annotated[float, Field(ge=0.0)] | None = None
    gamma: Annotated[float, Field(gt=0.0, lt=1.0)] | None = None


class MdpSpec(MdpRewardSpec):
    """The chapter 6.1 grid-MDP planner (``harness.plan.mdp.planner2d``).

    Attributes
    ----------
    cells : tuple[int, int] | None
        Cells east and north of the scenario's grid (goal mode; None: the thesis's 40 × 40).
    cell_m : float | None
        Side of a square cell [m] (None: the thesis's 20 m with a goal; in an encounter,
        sized from the turn radius, ``harness.plan.mdp.placement.cell_2d_m``).
    area_origin_enu_m : tuple[float, float] | None
        ENU (east, north) of the grid's south-west corner [m] (goal mode; None: the origin);
        the area spans ``cells × cell_m`` from there.
    goal_enu_m : tuple[float, float] | None
        ENU (east, north) of the goal; its cell is the MDP's absorbing goal [m]. None: the
        encounter mode, the grid placed ahead along the route at each plan.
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
        Goal mode: rate at which the MDP is rebuilt from the latest tracks and re-solved
        while any threat is held [Hz]; a change of the conflict set re-solves at once. (The
        encounter mode re-solves only when the conflict set changes.)
    detection_range_m : float | None
        An intruder in conflict is acted on when its track is this close, horizontally [m];
        None: 2000 m with a goal, every conflict the detector predicts in an encounter.
    goal_reach_m : float
        The goal counts as reached within this horizontal distance [m].
    window_s : float
        Half-width of the time window around each threat's predicted conflict time over
        which its track is extrapolated into the MDP [s]; 0: the conflict point alone.
    window_points : int
        Points of that window (odd: the conflict point is one).
    miss_tolerance_m : float | None
        Encounter mode: a threat's predicted position at its planned conflict time that
        moves by more than this re-solves [m]; None: a quarter of d_safe.
    zone_margin : float
        Encounter mode: the MDP's zone radius is d_safe × (1 + zone_margin) [-] (the
        follower's fly-by turns cut the corners of the cells' path).
    """

    type: Literal["mdp"] = "mdp"
    cells: tuple[_Cells, _Cells] | None = None
    cell_m: Annotated[float, Field(gt=0.0, le=10000.0)] | None = None
    area_origin_enu_m: tuple[float, float] | None = None
    goal_enu_m: tuple[float, float] | None = None
    replan_hz: Annotated[float, Field(gt=0.0, le=100.0)] = 1.0
    detection_range_m: Annotated[float, Field(gt=0.0)] | None = None
    goal_reach_m: Annotated[float, Field(gt=0.0)] = 30.0
    window_s: Annotated[float, Field(ge=0.0, le=600.0)] = 0.0
    window_points: Annotated[int, Field(ge=1, le=51)] = 5
    miss_tolerance_m: Annotated[float, Field(gt=0.0)] | None = None
    zone_margin: Annotated[float, Field(ge=0.0, le=5.0)] = 0.35

    @model_validator(mode="after")
    def _grid_needs_a_goal(self) -> Self:
        """The scenario's grid (cells, area) belongs to the goal mode: without a goal the
        grid is placed along the route, and those fields would be ignored."""
        if self.goal_enu_m is None:
            given = [k for k in ("cells", "area_origin_enu_m") if getattr(self, k) is not None]
            if given:
                raise ValueError(
                    f"{', '.join(given)}: a grid placed by hand needs goal_enu_m; without a "
                    "goal the grid is placed ahead along the route (leave them out)"
                )
        return self

    @property
    def grid_cells(self) -> tuple[int, int]:
        """The goal mode's cells (the thesis's 40 × 40 unless given)."""
        return self.cells if self.cells is not None else (40, 40)

    @property
    def grid_cell_m(self) -> float:
        """The goal mode's cell side [m] (the thesis's 20 m unless given)."""
        return self.cell_m if self.cell_m is not None else 20.0

    @property
    def grid_origin_enu_m(self) -> tuple[float, float]:
        """The goal mode's south-west corner [m] (the origin unless given)."""
        return self.area_origin_enu_m if self.area_origin_enu_m is not None else (0.0, 0.0)


class Mdp3dSpec(MdpRewardSpec):
    """The chapter 6.2 3-D grid-MDP planner (``harness.plan.mdp.planner3d``).

    The grid is placed when the first threat is seen: its "north" (the fan's forward axis)
    is the ownship's course then, the ownship is in the middle of its first row,
    ``below_m`` above the grid's floor (never below ``floor_m``). That is the landing mode
    (the pilot flies an approach or landing references); in any other encounter the fan is
    placed at each plan along the route (``harness.plan.mdp.placement.place_3d``).

    Attributes
    ----------
    cells : tuple[int, int, int] | None
        Cells across, along and up (None: the thesis's 150 × 150 × 100 when landing, placed
        from the conflicts in an encounter).
    cell_m : tuple[float, float, float] | None
        Cell size across, along and up [m] (None: the thesis's 100 × 100 × 10 when landing,
        sized from the turn radius and the climb limit in an encounter).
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
        Landing mode: rate of the check of the path flown while a threat is held [Hz]: it
        is re-solved when it no longer keeps the clearance it was planned with from the
        threats' predicted positions (less half a cell); a change of the conflict set
        re-solves at once (the only re-solve of the encounter mode).
    detection_range_m : float | None
        An intruder in conflict is acted on when its track is this close [m]; None: 5000 m
        when landing, every conflict the detector predicts in an encounter.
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
        otherwise cut the widest part of a detour, where the conflict is. (In an encounter
        the fan's lateral move itself is ``max_cross_deg`` off the course.)
    miss_tolerance_m, zone_margin :
        As the 2-D planner's (encounter mode).
    """

    type: Literal["mdp3d"] = "mdp3d"
    cells: tuple[_Cells, _Cells, _Cells] | None = None
    cell_m: tuple[float, float, float] | None = None
    below_m: Annotated[float, Field(ge=0.0)] = 500.0
    floor_m: float = 0.0
    goal_ahead_m: Annotated[float, Field(gt=0.0)] = 2000.0
    w_cross: Annotated[float, Field(ge=0.0)] = 0.002
    w_vertical: Annotated[float, Field(ge=0.0)] = 0.0005
    replan_hz: Annotated[float, Field(gt=0.0, le=100.0)] = 1.0
    detection_range_m: Annotated[float, Field(gt=0.0)] | None = None
    window_s: Annotated[float, Field(ge=0.0, le=600.0)] = 3.0
    window_points: Annotated[int, Field(ge=1, le=51)] = 5
    rejoin_reach_m: Annotated[float, Field(ge=0.0)] = 50.0
    max_cross_deg: Annotated[float, Field(gt=0.0, le=45.0)] = 15.0
    hold_m: Annotated[float, Field(ge=0.0)] = 1000.0
    miss_tolerance_m: Annotated[float, Field(gt=0.0)] | None = None
    zone_margin: Annotated[float, Field(ge=0.0, le=5.0)] = 0.35
