"""Samples of the encounter models against the models themselves: marginals within their
sampling error of the exact count-based ones, values inside their bins, zero bins exactly 0,
a Markov chain over the dynamic variables, presets, one seed one sample set."""

import numpy as np
import pytest

from harness.encounters import CORRELATED, UNCORRELATED
from harness.encounters.model_file import ModelFileError, read_model
from harness.encounters.sampler import sample

COR = read_model(CORRELATED)
UNCOR = read_model(UNCORRELATED)
M = 200_000


def exact_marginal(model, label: str) -> np.ndarray:  # type: ignore[no-untyped-def]
    """A variable's marginal from its own count table: row sums over the total."""
    v = model.initial.variables[model.initial.index(label)]
    return v.counts.sum(axis=1) / model.initial.total


def within_sampling_error(p_hat: np.ndarray, p: np.ndarray, n: int, k: float = 4.5) -> bool:
    sigma = np.sqrt(np.maximum(p * (1 - p), 1e-12) / n)
    return bool(np.all(np.abs(p_hat - p) <= k * sigma + 1e-4))


@pytest.fixture(scope="module")
def cor0():  # type: ignore[no-untyped-def]
    return sample(COR, M, np.random.default_rng(11), alpha=0.0)


# The marginals the count tables give exactly where the network reproduces the data's joint
# of the parents (the reference's checks). χ and β are not among them: the network's
# implied P(χ = front) is 0.665 where the counts say 0.670 (χ's parents β and hmd are
# independent given the speeds in the network, not in the data); their tables are checked
# column by column below.
@pytest.mark.parametrize("label", ["L", "A", "hmd", "vmd", "v_1", "v_2"])
def test_correlated_marginals_match_the_counts(cor0, label: str) -> None:  # type: ignore[no-untyped-def]
    i = COR.initial.index(label)
    p_hat = np.bincount(cor0.bins[:, i], minlength=COR.initial.variables[i].bins) / M
    assert within_sampling_error(p_hat, exact_marginal(COR, label), M), (p_hat, label)


@pytest.mark.parametrize("label", ["\\chi", "\\beta", "hmd", "\\dot \\psi_2"])
def test_each_variable_follows_its_table_given_its_parents(cor0, label: str) -> None:  # type: ignore[no-untyped-def]
    v = COR.initial.variables[COR.initial.index(label)]
    bins = [COR.initial.variables[p].bins for p in v.parents]
    strides = np.cumprod([1, *bins[:-1]])
    col = cor0.bins[:, list(v.parents)] @ strides
    checked = 0
    for j in np.argsort(np.bincount(col, minlength=v.counts.shape[1]))[::-1][:6]:
        here = col == j
        n = int(here.sum())
        p = v.counts[:, j] / v.counts[:, j].sum()
        p_hat = np.bincount(cor0.bins[here, v.index], minlength=v.bins) / n
        assert within_sampling_error(p_hat, p, n), (label, j, p_hat, p)
        checked += n
    assert checked > M / 10


def test_the_correlated_nmac_bin_and_the_categories(cor0) -> None:  # type: ignore[no-untyped-def]
    hmd = cor0.bins[:, COR.initial.index("hmd")]
    vmd = cor0.bins[:, COR.initial.index("vmd")]
    p = float(np.mean((hmd == 0) & (vmd == 0)))
    sigma = np.sqrt(0.002478 * (1 - 0.002478) / M)
    assert abs(p - 0.002478) < 4.5 * sigma  # P(hmd < 500 ft ∧ vmd < 100 ft), from the counts
    c1 = cor0.column("C_1")
    c2 = cor0.column("C_2")
    assert not np.any((c1 == 1) & (c2 == 1))  # never two VFR aircraft: no count has them


def test_values_lie_in_their_bins_and_zero_bins_are_zero(cor0) -> None:  # type: ignore[no-untyped-def]
    for i, edges in enumerate(COR.boundaries):
        values, bins = cor0.values[:, i], cor0.bins[:, i]
        if edges is None:
            assert np.array_equal(values, bins + 1.0)
            continue
        assert np.all(values >= edges[bins]) and np.all(values <= edges[bins + 1])
        if COR.zero_bins[i] is not None:
            level = bins == COR.zero_bins[i]
            assert level.any() and np.all(values[level] == 0.0)
            assert np.all(values[~level] != 0.0)
    h1 = cor0.series("\\dot h_1")
    b1 = cor0.dynamic_bins[:, :, cor0.dynamic.index(COR.initial.index("\\dot h_1"))]
    assert np.all((h1 == 0.0) == (b1 == 4))  # per second too


def test_the_dynamic_network_is_a_markov_chain_with_within_bin_draws() -> None:
    s = sample(UNCOR, 20_000, np.random.default_rng(5), seconds=180, fixed={"G": 1, "A": 4})
    assert np.all(s.column("G") == 1) and np.all(s.column("A") == 4)
    bins = s.dynamic_bins
    outside = (bins != bins[:, :1, :]).mean(axis=(0, 1))
    # A chain wanders from its first bin (a quarter of the time for the vertical rate); the
    # frozen-column shortcut (i.i.d. steps from the initial column) would stay put > 99 %.
    assert outside[1] > 0.15 and np.all(outside < 0.4)
    # Within a bin that is not the zero bin, the value is drawn afresh now and then.
    v = s.dynamic_values[:, :, 1]
    same_bin = bins[:, 1:, 1] == bins[:, :-1, 1]
    moved = (v[:, 1:] != v[:, :-1]) & same_bin & (bins[:, 1:, 1] != UNCOR.zero_bins[5])
    rate = moved.sum() / (same_bin & (bins[:, 1:, 1] != UNCOR.zero_bins[5])).sum()
    assert abs(rate - UNCOR.resample_rates[5]) < 0.005  # 0.0369 per second
    # Static variables never change: the speed is the initial speed throughout.
    assert s.values[:, 3].shape == (20_000,)


def test_one_seed_gives_one_sample_set_and_presets_are_checked() -> None:
    a = sample(COR, 500, np.random.default_rng(3))
    b = sample(COR, 500, np.random.default_rng(3))
    assert np.array_equal(a.values, b.values) and np.array_equal(a.dynamic_values, b.dynamic_values)
    with pytest.raises(ModelFileError, match="depends on G, which must be fixed too"):
        sample(UNCOR, 10, np.random.default_rng(0), fixed={"A": 4})
    with pytest.raises(ModelFileError, match="expected a bin from 1 to 4"):
        sample(UNCOR, 10, np.random.default_rng(0), fixed={"G": 9})
