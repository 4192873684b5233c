"""Uncorrelated tracks paired into encounters: the drawn geometry holds at TCA, the weights
are finite, the horizontal miss's weights make it uniform, and the intruder's heading comes
more often where the relative speed is higher (encounter flux)."""

import itertools

import numpy as np
import pytest

from harness.encounters import UNCORRELATED
from harness.encounters.model_file import read_model
from harness.encounters.uncorrelated import (
    FT,
    HMD_EDGES_FT,
    R_MIN_M,
    draw_tracks,
    encounters,
    pair,
)

MODEL = read_model(UNCORRELATED)
TCA = 150


@pytest.fixture(scope="module")
def tracks():  # type: ignore[no-untyped-def]
    return draw_tracks(MODEL, 120, np.random.default_rng(4), seconds=180)


def test_tracks_fly_within_the_models_altitudes_and_speeds(tracks) -> None:  # type: ignore[no-untyped-def]
    for t in tracks:
        assert t.track.pos_m[:, 2].min() >= 500 * FT and t.track.pos_m[:, 2].max() <= 18000 * FT
        assert np.all(t.track.speed_mps > np.abs(np.append(t.vertical_rate_mps, 0.0)))


def test_encounters_hold_their_drawn_geometry_at_tca() -> None:
    es = encounters(MODEL, 40, np.random.default_rng(2))
    for e in es:
        d = e.intruder.pos_m - e.own.pos_m
        assert np.allclose(e.own.pos_m[0, :2], 0.0) and abs(e.own.heading_rad[TCA]) < 1e-12
        assert np.hypot(*d[TCA, :2]) == pytest.approx(abs(e.hmd_m), rel=1e-9)
        assert d[TCA, 2] == pytest.approx(e.vmd_m, abs=1e-9)
        assert e.intruder.heading_rad[TCA] == pytest.approx(e.relative_heading_rad, abs=1e-12)
        assert abs(e.vmd_m) <= 1500 * FT
        assert np.isfinite(e.weight) and e.weight > 0.0
        assert not (abs(d[0, 2]) < 800 * FT and np.hypot(*d[0, :2]) < R_MIN_M)


def test_the_miss_weights_make_it_uniform_and_headings_follow_the_flux(tracks) -> None:  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(6)
    hmd, w_hmd, headings = [], [], []
    for _ in range(30):
        order = rng.permutation(len(tracks))
        for i, j in zip(order[::2], order[1::2], strict=True):
            e = pair(tracks[i], tracks[j], rng, tca_s=TCA)
            if e is not None:
                hmd.append(e.hmd_m / FT)
                w_hmd.append(e.weights[1])
                headings.append(e.relative_heading_rad)
    hmd_a, w = np.array(hmd), np.array(w_hmd)
    # Weighted mass per foot in each proposal bin: the same in every bin (uniform miss).
    mass = np.array([w[(hmd_a >= a) & (hmd_a < b)].sum() for a, b in
                     itertools.pairwise(HMD_EDGES_FT)])  # fmt: skip
    density = mass / np.diff(HMD_EDGES_FT)
    assert np.all(np.abs(density / density.mean() - 1.0) < 0.25), density
    # Head-on headings (|ψ| > 135°) come more often than same-direction ones (|ψ| < 45°).
    psi = np.abs(np.array(headings))
    assert np.mean(psi > 0.75 * np.pi) > 1.5 * np.mean(psi < 0.25 * np.pi)
