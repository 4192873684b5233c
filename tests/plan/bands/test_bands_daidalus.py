"""The instantaneous bands against NASA's DAIDALUS v2.0.4 on its own encounters (318 steps of
six .daa files, ``tests/golden/bands/``): the same conflict regions, edges within 0.5° and
50 ft/min, the same intervals of loss of well clear."""

import pytest
from daidalus_golden import DAIDALUS_STEP_DEG, DAIDALUS_STEP_FPM, Comparison, compare, load

EDGE_DEG = 0.5  # [deg] the largest edge difference accepted
EDGE_FPM = 50.0  # [ft/min] likewise for vertical speeds
LOSS_S = 1e-3  # [s] the largest difference of a loss interval's ends accepted


@pytest.fixture(scope="module")
def comparison() -> Comparison:
    return compare()


def test_the_golden_file_covers_every_phase_of_the_encounters() -> None:
    steps = load()
    assert len(steps) == 318
    assert {name for name, _ in steps} == {
        "C0_0_120.daa",
        "C1_0_120.daa",
        "C1_0_120_W.daa",
        "H0_0_120.daa",
        "H1.daa",
        "H1_SUM.daa",
    }
    # Free steps, steps with bands, and steps already in loss of well clear all occur.
    losses = [i["loss_s"] for _, s in steps for i in s["traffic"]]
    assert any(loss is None for loss in losses)
    assert any(loss is not None and loss[0] > 0.0 for loss in losses)
    assert any(loss is not None and loss[0] == 0.0 for loss in losses)


def test_no_band_is_missing_or_extra(comparison: Comparison) -> None:
    assert comparison.mismatches == []
    # Near-tangent one-sided bands (narrower than two DAIDALUS steps) would be tolerated and
    # counted; on these encounters there are none.
    assert comparison.tangent == []


def test_every_band_edge_is_within_half_a_degree_and_50_fpm(comparison: Comparison) -> None:
    assert comparison.direction_steps > 150 and comparison.vertical_steps > 150
    assert comparison.direction_edges >= 2 * comparison.direction_steps
    assert comparison.direction_max_deg < EDGE_DEG
    assert comparison.vertical_max_fpm < EDGE_FPM
    # Tighter still: DAIDALUS steps its candidates by 0.05° and 5 ft/min and reports the last
    # free step, so the continuous edges lie within one of its steps.
    assert comparison.direction_max_deg <= DAIDALUS_STEP_DEG + 1e-6
    assert comparison.vertical_max_fpm <= DAIDALUS_STEP_FPM + 1e-3


def test_the_loss_intervals_are_daidalus_conflict_data(comparison: Comparison) -> None:
    assert comparison.losses > 150
    assert comparison.loss_max_s < LOSS_S
