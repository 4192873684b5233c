"""The encounter mode's placement: cells from the turn radius, the grid ahead along the route
over the conflicts, the goal on the route beyond them, intruders judged where they will be."""

import math

import numpy as np
import pytest

from harness.plan.mdp.actions import actions_2d
from harness.plan.mdp.placement import (
    cell_2d_m,
    climb_angle_rad,
    fan_cells_m,
    place_2d,
    place_3d,
    turn_radius_m,
)
from harness.plan.mdp.problems import GAMMA, REWARD_2D
from harness.plan.mdp.timed import TimedGridMdp, reach_time_2d_s
from harness.units import G_MPS2
from harness.world.limits import load_limits


def test_the_cell_holds_the_turns_of_one_diagonal_move() -> None:
    limits = load_limits("rcam")
    r = turn_radius_m(150.0, limits)
    assert r == pytest.approx(150.0**2 / (G_MPS2 * math.tan(math.radians(25.0))))
    cell = cell_2d_m(r)
    # a one-cell diagonal leg holds the two 45° fly-by leads, R·tan(22.5°) each
    assert math.sqrt(2.0) * cell == pytest.approx(2.0 * r * math.tan(math.pi / 8.0))
    cx, cy, cz = fan_cells_m(r, math.radians(15.0), climb_angle_rad(limits))
    assert cy / math.cos(math.radians(15.0)) == pytest.approx(2.0 * r * math.tan(math.radians(7.5)))
    assert cx / cy == pytest.approx(math.tan(math.radians(15.0)))
    assert cz / cy == pytest.approx(0.1)
    assert turn_radius_m(150.0, None) == pytest.approx(r)  # 25° without limits too


def test_the_grid_lies_ahead_along_the_route_with_the_goal_beyond_the_conflicts() -> None:
    cell, zone = 2000.0, 2200.0
    own = np.array([300.0, 1000.0])
    conflicts = np.array([[1500.0, 17000.0], [-400.0, 12000.0]])
    g = place_2d(own, conflicts, zone, cell)
    nx, ny = g.shape
    assert g.origin_m[1] == pytest.approx(own[1])  # row 0 is the ownship's
    centre = g.centre_m((nx // 2, 0))
    assert centre[0] == pytest.approx(0.0)  # columns centred on the route
    goal = g.centre_m(g.goal)
    assert goal[0] == pytest.approx(0.0)  # the goal is on the route ...
    assert goal[1] > conflicts[:, 1].max() + zone  # ... beyond the conflicts and their zone
    half = nx // 2
    assert half * cell >= 1500.0 + zone  # the widest conflict's zone is inside
    assert g.goal[1] < ny - 1  # a row beyond the goal


def test_the_fan_holds_the_route_height_and_the_ownship() -> None:
    cell = (335.0, 1250.0, 125.0)
    g = place_3d(np.array([0.0, 0.0, 3050.0]), np.array([[0.0, 17000.0, 3000.0]]), 2500.0,
                 cell, 3000.0, 0.0)  # fmt: skip
    goal = g.centre_m(g.goal)
    assert goal[2] == pytest.approx(3000.0) and goal[0] == pytest.approx(0.0)
    top = g.origin_m[2] + (g.shape[2] - 1) * cell[2]
    assert g.origin_m[2] <= 3000.0 - 4 * cell[2] + 1e-9 and top >= 3050.0 + 4 * cell[2] - 1e-9
    # the return from the widest offset fits before the goal's row
    assert g.goal[1] - math.ceil((17000.0 + 2500.0) / cell[1]) >= g.shape[0] // 2


def test_a_moving_intruder_is_judged_where_it_will_be() -> None:
    """A crossing intruder that passes the route's conflict row before the ownship gets
    there leaves the route cell clear; the static MDP would block it."""
    cell = 100.0
    shape = (11, 21)
    origin = np.array([-500.0, 0.0])
    x = origin[0] + cell * np.arange(shape[0])
    y = origin[1] + cell * np.arange(shape[1])
    speed = 50.0
    times = reach_time_2d_s(x, y, np.zeros(2), speed)
    # crossing east at 20 m/s, on the row y = 1000 m at x = 0 when t = 10 s; the ownship
    # gets there at 20 s, when the intruder is 200 m east
    pos = np.array([[-200.0, 1000.0, 0.0]])
    vel = np.array([[20.0, 0.0, 0.0]])
    spec = REWARD_2D
    mdp = TimedGridMdp(shape=shape, cell_m=(cell, cell), origin_m=origin, actions=actions_2d(),
                       goal=(5, 20), intruders_m=np.array([[0.0, 1000.0]]), reward_spec=spec,
                       gamma=GAMMA, moving_pos_m=pos, moving_vel_mps=vel, reach_time_s=times,
                       half_window_s=1.0)  # fmt: skip
    r = mdp.state_reward().reshape(shape)
    assert r[5, 10] > -spec.collision_penalty / 2  # the route's cell: the intruder has gone
    # the zone is east, where the intruder is when the ownship would get there (≥ 20 s)
    assert x[int(np.argmin(r[:, 10]))] == pytest.approx(200.0)
    assert r[:, 10].min() < -spec.collision_penalty / 2
