"""The instantaneous bands on encounters whose answer is known in closed form, their
refinement, and their input checks."""

import math
import re

import numpy as np
import pytest

from harness.plan.bands import DO_365B, compute, recovery
from harness.plan.bands.guidance import conflicts, vertical_velocities
from harness.plan.bands.volume import WellClearVolume

TWO_PI = 2.0 * math.pi
FPM = 0.3048 / 60.0  # [m/s per ft/min]
OWN_P = np.zeros(3)
NORTH_100 = np.array([0.0, 100.0, 0.0])  # [m/s] the ownship flying north


def test_head_on_the_own_course_is_in_a_band_and_the_reverse_is_free() -> None:
    # Head-on at one altitude, 10 km apart, closing at 200 m/s: loss of well clear within 60 s.
    b = compute(OWN_P, NORTH_100, [[0.0, 10000.0, 0.0]], [[0.0, -100.0, 0.0]])
    assert b.loss_s[0] is not None and 0.0 < b.loss_s[0][0] < 60.0
    assert b.direction_in_conflict(0.0)
    assert not b.direction_in_conflict(math.pi)
    # Level flight into a co-altitude intruder: every vertical speed within ±6000 ft/min that
    # keeps the 450 ft inside the loss window is in conflict, the present one (0) among them.
    assert b.vertical_speed_in_conflict(0.0)
    assert not b.vertical_speed_in_conflict(6000.0 * FPM) or not b.vertical_speed_in_conflict(
        -6000.0 * FPM
    )


def test_a_band_across_north_is_split_in_two_with_the_analytic_edges() -> None:
    # A stationary intruder 5 km north: a direction θ misses it by R |sin θ|, so the band is
    # |θ| < asin(DMOD / R) (its τ_mod entry, about 35 s, lies within the lookahead).
    r = 5000.0
    b = compute(OWN_P, NORTH_100, [[0.0, r, 0.0]], [[0.0, 0.0, 0.0]])
    edge = math.asin(DO_365B.dmod_m / r)
    assert len(b.direction_rad) == 2
    (lo0, hi0), (lo1, hi1) = b.direction_rad
    assert lo0 == 0.0 and hi1 == TWO_PI
    assert hi0 == pytest.approx(edge, abs=1e-4)
    assert lo1 == pytest.approx(TWO_PI - edge, abs=1e-4)
    assert b.direction_in_conflict(-0.01) and b.direction_in_conflict(0.01)
    assert not b.direction_in_conflict(edge + 0.01)


def test_a_parallel_track_well_clear_has_no_bands() -> None:
    # Side by side 5 km apart at one speed: never closer, no band and no loss.
    b = compute(OWN_P, NORTH_100, [[5000.0, 0.0, 0.0]], NORTH_100[None, :])
    assert b.direction_rad == [] and b.vertical_speed_mps == []
    assert b.loss_s == [None]


def test_an_intruder_already_inside_loses_well_clear_now_and_recovery_is_offered() -> None:
    # 300 m ahead at one altitude, closing: inside DMOD already.
    p, v = [[0.0, 300.0, 0.0]], [[0.0, -50.0, 0.0]]
    b = compute(OWN_P, NORTH_100, p, v)
    assert b.loss_s[0] is not None and b.loss_s[0][0] == 0.0
    assert b.in_loss and b.every_direction
    rec = recovery(OWN_P, NORTH_100, p, v)
    assert rec.direction_rad or rec.vertical_speed_mps
    # Every recovery direction is out of the loss within 3 s (the stability time) of the
    # soonest, and the soonest is no later than flying on (here: straight through, 10.1 s).
    assert rec.direction_recovery_s <= b.loss_s[0][1] + 1e-9
    for lo, hi in rec.direction_rad:
        for course in np.linspace(lo, hi, 7):
            own_v = np.array([100.0 * math.sin(course), 100.0 * math.cos(course), 0.0])
            loss = compute(OWN_P, own_v, p, v).loss_s[0]
            assert loss is None or loss[1] <= rec.direction_recovery_s + 3.0 + 1e-6


def random_encounters(n: int, seed: int) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """``n`` ownship velocities and two intruders each, converging within a minute."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        own_v = np.array([*rng.normal(0.0, 60.0, 2), rng.normal(0.0, 3.0)])
        meet = rng.uniform(20.0, 70.0, 2)  # [s] when each intruder would reach the ownship
        vel = np.column_stack([rng.normal(0.0, 80.0, (2, 2)), rng.normal(0.0, 5.0, 2)])
        miss = rng.normal(0.0, 1500.0, (2, 3)) * np.array([1.0, 1.0, 0.1])
        pos = (own_v - vel) * meet[:, None] + miss
        out.append((own_v, pos, vel))
    return out


def test_refining_the_direction_scan_moves_no_edge_by_half_a_degree() -> None:
    edges = 0
    for own_v, pos, vel in random_encounters(40, seed=3):
        coarse = compute(OWN_P, own_v, pos, vel)
        fine = compute(
            OWN_P,
            own_v,
            pos,
            vel,
            direction_step_rad=math.radians(0.02),
            direction_tolerance_rad=1e-7,
        )
        assert len(coarse.direction_rad) == len(fine.direction_rad)
        for (a, b), (c, d) in zip(coarse.direction_rad, fine.direction_rad, strict=True):
            assert abs(a - c) < math.radians(0.5) and abs(b - d) < math.radians(0.5)
            edges += 2
    assert edges > 40


def test_the_closed_form_vertical_bands_are_the_definition_sampled_finely() -> None:
    # The vertical-speed bands are in closed form: their edges against a 1 ft/min scan of the
    # definition (conflicts()), within 50 ft/min and in fact within the scan's step.
    grid = np.linspace(-6000.0, 6000.0, 12001) * FPM
    compared = 0
    for own_v, pos, vel in random_encounters(40, seed=5):
        b = compute(OWN_P, own_v, pos, vel)
        held = conflicts(OWN_P, vertical_velocities(own_v, grid), pos, vel, 60.0, DO_365B)
        for vs, h in zip(grid, held, strict=True):
            inside = any(lo + 2 * FPM < vs < hi - 2 * FPM for lo, hi in b.vertical_speed_mps)
            outside = not any(lo - 2 * FPM <= vs <= hi + 2 * FPM for lo, hi in b.vertical_speed_mps)
            assert not (inside and not h) and not (outside and h)
        compared += bool(b.vertical_speed_mps)
    assert compared > 10


def test_the_small_uas_volume_is_a_plain_cylinder() -> None:
    # TTHR = 0: the disc alone, so the stationary intruder's band edge is asin(DMOD / R) with
    # the small-UAS DMOD of 2000 ft.
    volume = WellClearVolume(609.6, 609.6, 76.2, 0.0)
    b = compute(
        OWN_P,
        NORTH_100,
        [[0.0, 3000.0, 0.0]],
        [[0.0, 0.0, 0.0]],
        dmod_m=volume.dmod_m,
        hmd_m=volume.hmd_m,
        zthr_m=volume.zthr_m,
        tthr_s=0.0,
    )
    assert b.direction_rad[0][1] == pytest.approx(math.asin(609.6 / 3000.0), abs=1e-4)


@pytest.mark.parametrize(
    ("own_p", "own_v", "p", "v", "message"),
    [
        (np.zeros(2), NORTH_100, [[0.0, 1.0, 0.0]], [[0.0, 0.0, 0.0]], "shape (3,)"),
        (OWN_P, NORTH_100, [0.0, 1.0, 0.0], [0.0, 0.0, 0.0], "shape (N, 3)"),
        (OWN_P, NORTH_100, [[0.0, 1.0, 0.0]], [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]], "(N, 3)"),
        (OWN_P, NORTH_100, [[0.0, 1.0]], [[0.0, 0.0]], "(N, 3)"),
    ],
)
def test_a_wrong_shape_is_a_clear_value_error(
    own_p: np.ndarray, own_v: np.ndarray, p: list[float], v: list[float], message: str
) -> None:
    with pytest.raises(ValueError, match=re.escape(message)) as err:
        compute(own_p, own_v, p, v)
    assert "got" in str(err.value)


def test_no_intruder_means_no_band() -> None:
    b = compute(OWN_P, NORTH_100, np.zeros((0, 3)), np.zeros((0, 3)))
    assert b.direction_rad == [] and b.vertical_speed_mps == [] and b.loss_s == []


def test_a_non_positive_lookahead_is_a_value_error() -> None:
    with pytest.raises(ValueError, match="lookahead_s"):
        compute(OWN_P, NORTH_100, [[0.0, 1.0, 0.0]], [[0.0, 0.0, 0.0]], lookahead_s=-1.0)
