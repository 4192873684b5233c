"""DO-365 well clear against hand-computed cases."""

import math

import numpy as np
import pytest

from harness.metrics.wellclear import DMOD_M, H_M, assess

FT = 0.3048


def test_head_on_closing_at_400_kt() -> None:
    # 8 km apart, closing at 205.8 m/s (both 200 kt): τ_mod = (DMOD² − r²)/(s·v)
    # = (8000 − 1219.2²/8000)/205.8 = 37.97 s.
    r = 8000.0
    v = 400.0 * 1852.0 / 3600.0
    wc = assess([[0.0, r, 0.0]], [[0.0, -v, 0.0]])
    tau = (DMOD_M**2 - r**2) / (-r * v)
    assert wc.tau_mod_s[0] == pytest.approx(tau)
    assert tau == pytest.approx((r - DMOD_M**2 / r) / v)
    assert wc.hmd_m[0] == pytest.approx(0.0, abs=1e-9)
    assert wc.t_cpa_s[0] == pytest.approx(r / v)
    assert tau > 35.0 and not wc.loss[0]
    assert wc.tau_mod_s[0] == pytest.approx(37.97, abs=0.01)
    # 20 s later, 3884 m apart: τ_mod = (3884 − 1219.2²/3884)/205.8 = 17.0 s, a loss of well
    # clear although three DMODs apart.
    r2 = r - 20.0 * v
    wc2 = assess([[0.0, r2, 0.0]], [[0.0, -v, 0.0]])
    assert wc2.tau_mod_s[0] == pytest.approx((r2 - DMOD_M**2 / r2) / v)
    assert r2 > DMOD_M and wc2.loss[0]


def test_a_wide_miss_is_well_clear_however_short_tau_mod() -> None:
    # Crossing 1.5 DMOD abeam at the CPA: HMD > 4000 ft, never a loss while outside DMOD.
    miss = 1.5 * DMOD_M
    wc = assess([[miss, 3000.0, 0.0]], [[0.0, -300.0, 0.0]])
    assert wc.hmd_m[0] == pytest.approx(miss)
    assert wc.t_cpa_s[0] == pytest.approx(10.0)
    assert not wc.loss[0]


def test_inside_dmod_is_a_loss_even_when_opening_and_vertical_separation_cures_it() -> None:
    wc = assess(
        [[500.0, 0.0, 0.0], [500.0, 0.0, 449.0 * FT], [500.0, 0.0, -451.0 * FT]],
        [[50.0, 0.0, 0.0], [50.0, 0.0, 0.0], [50.0, 0.0, 0.0]],
    )
    assert math.isinf(wc.tau_mod_s[0])  # opening: τ_mod undefined
    assert wc.hmd_m[0] == pytest.approx(500.0)  # the CPA is behind: present range
    assert wc.t_cpa_s[0] == 0.0
    assert list(wc.loss) == [True, True, False]
    assert wc.vertical_m[2] == pytest.approx(451.0 * FT)
    assert pytest.approx(137.16) == H_M


def test_vectorised_over_pairs_and_a_single_pair() -> None:
    rng = np.random.default_rng(3)
    p = rng.normal(0, 3000, (50, 3))
    v = rng.normal(0, 100, (50, 3))
    many = assess(p, v)
    for i in (0, 17, 49):
        one = assess(p[i], v[i])
        assert one.loss[0] == many.loss[i]
        assert one.hmd_m[0] == pytest.approx(many.hmd_m[i])


def test_bad_shapes_are_refused() -> None:
    with pytest.raises(ValueError, match="shape"):
        assess(np.zeros((4, 2)), np.zeros((4, 2)))


def test_the_scalar_test_agrees_with_the_vectorised_one() -> None:
    from harness.metrics.wellclear import loss_of_well_clear

    rng = np.random.default_rng(8)
    p = rng.normal(0, 2500, (400, 3)) * np.array([1, 1, 0.1])
    v = rng.normal(0, 150, (400, 3))
    many = assess(p, v)
    scalar = [loss_of_well_clear(tuple(p[i]), tuple(v[i])) for i in range(400)]
    assert scalar == list(many.loss)
    assert 20 < sum(scalar) < 380
