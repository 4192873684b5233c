"""The 3-D planner's path geometry: a step in height asks for no turn, the corners keep the
path within half a cell, and a detour's widest offset is held beyond where it is needed."""

import numpy as np

from harness.plan.mdp.path3d import corners_3d, widened

CELL_M = np.array([100.0, 100.0, 10.0])


def _detour_with_steps() -> np.ndarray:
    """A lateral detour of 600 m out and back with a 20 m jitter (less than half a cell),
    descending in one-cell steps, (30, 3) [m]."""
    along = np.arange(30) * 100.0
    across = np.clip((along - 500.0) * 0.27, 0.0, 600.0) - np.clip((along - 2000.0) * 0.27, 0, 600)
    across += 20.0 * (np.arange(30) % 2)
    up = 500.0 - 10.0 * np.floor(along / 250.0)
    return np.column_stack([across, along, up])


def test_a_corner_kept_for_its_height_lies_on_the_straight_horizontal_leg() -> None:
    path = _detour_with_steps()
    c = corners_3d(path, CELL_M)
    assert len(c) > 4  # the height steps are kept
    heading = np.arctan2(np.diff(c[:, 0]), np.diff(c[:, 1]))
    turns = np.abs(np.diff(heading))
    # the horizontal polyline alone has few corners: out, across, back (and where it ends)
    assert np.count_nonzero(turns > 1e-9) <= 4
    # within half a cell of the path, horizontally and in height
    np.testing.assert_allclose(np.interp(path[:, 1], c[:, 1], c[:, 0]), path[:, 0], atol=50.0)
    np.testing.assert_allclose(np.interp(path[:, 1], c[:, 1], c[:, 2]), path[:, 2], atol=5.0)
    np.testing.assert_array_equal(c[[0, -1]], path[[0, -1]])


def test_the_widest_offset_is_held_past_the_cells_that_need_it() -> None:
    along = np.arange(0.0, 6000.0, 100.0)
    cross = np.where((along >= 2900) & (along <= 3100), -400.0, 0.0)
    slope = np.tan(np.radians(15.0))
    out = widened(along, cross, slope, hold_m=1000.0)
    assert np.all(np.abs(out) >= np.abs(cross) - 1e-9)
    held = (along >= 1900) & (along <= 4100)
    np.testing.assert_allclose(out[held], -400.0)
    assert np.all(out <= 0.0)  # one side only
    assert np.max(np.abs(np.diff(out[1:-1]))) / 100.0 <= slope + 1e-9
