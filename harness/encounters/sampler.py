"""Drawing from an encounter model's Bayesian networks, many samples at once.

:func:`sample` draws M samples of a model (:mod:`harness.encounters.model_file`):

1. the initial network by ancestral sampling, in a topological order: each variable's bin
   from its table's column for the parents' bins (the first parent varying fastest), by
   inverse CDF on the column's weights ``counts + alpha``;
2. the dynamic network once per second for ``seconds − 1`` steps: each ``(t+1)`` variable from
   the current state (static bins, the ``(t)`` bins and the ``(t+1)`` bins drawn before it this
   step), then copied into its ``(t)`` slot — a Markov chain over the dynamic variables
   (static variables, speed included, never change);
3. values: a categorical variable (``*`` boundaries) keeps its 1-based bin index; a bin that
   straddles zero gives exactly 0; any other bin a uniform draw between its edges. A dynamic
   variable is drawn afresh when its bin changes and, at its resample rate per second, within
   the same bin; otherwise it holds its value.

Choices where the format is silent (``docs/encounter-models.md``): ``alpha`` (the Dirichlet
prior added to every count) is a parameter, 1 by default for the correlated model (its tables
are sparse) and 0 for the uncorrelated one; with ``alpha = 0`` a column without counts is
drawn uniformly over its bins, never as bin 1; resample rates apply to the dynamic variables
only (a rate on a static variable changes nothing in any published tool); the transition
columns are recomputed every step (the Markov chain; not the "frozen column" shortcut of the
current MATLAB release).
"""

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from harness.encounters.model_file import EncounterModel, ModelFileError, Network


@dataclass(frozen=True)
class Samples:
    """M samples of a model.

    Attributes
    ----------
    model : EncounterModel
        The model drawn from.
    seconds : int
        Columns per sample: column 0 is the initial state, column t the state after t steps.
    bins : numpy.ndarray
        Initial bins, 0-based, shape (M, n), int64 (the dynamic variables' bins at t = 0).
    values : numpy.ndarray
        Initial values, shape (M, n), float64: categorical variables as their 1-based bin,
        the others in the file's units.
    dynamic : tuple[int, ...]
        The initial indices of the dynamic variables (those with a ``(t+1)`` twin).
    dynamic_bins : numpy.ndarray
        Their bins per second, shape (M, seconds, len(dynamic)), int64.
    dynamic_values : numpy.ndarray
        Their values per second, shape (M, seconds, len(dynamic)), float64; column 0 equals
        ``values[:, dynamic]``. A value holds during [t, t + 1) s.
    """

    model: EncounterModel
    seconds: int
    bins: np.ndarray
    values: np.ndarray
    dynamic: tuple[int, ...]
    dynamic_bins: np.ndarray
    dynamic_values: np.ndarray

    def __len__(self) -> int:
        return int(self.bins.shape[0])

    def column(self, label: str) -> np.ndarray:
        """The initial values of the variable labelled ``label``, shape (M,)."""
        return self.values[:, self.model.initial.index(label)]

    def series(self, label: str) -> np.ndarray:
        """The per-second values of the dynamic variable labelled ``label`` (its initial
        label, ``\\dot h_1``), shape (M, seconds)."""
        i = self.model.initial.index(label)
        return self.dynamic_values[:, :, self.dynamic.index(i)]


class _Cdf:
    """A variable's table as cumulative probabilities per parent configuration."""

    def __init__(self, counts: np.ndarray, alpha: float, parents: tuple[int, ...],
                 parent_bins: list[int]) -> None:  # fmt: skip
        weights = counts.T + alpha  # (q, r)
        totals = weights.sum(axis=1, keepdims=True)
        empty = totals[:, 0] <= 0.0
        weights[empty] = 1.0  # a configuration never observed (alpha = 0): every bin alike
        cdf = np.cumsum(weights, axis=1)
        self.cdf = cdf / cdf[:, -1:]
        self.r = counts.shape[0]
        self.parents = np.array(parents, dtype=np.int64)
        strides = np.cumprod([1, *parent_bins[:-1]]) if parent_bins else np.array([], np.int64)
        self.strides = np.asarray(strides, dtype=np.int64)
        self.empty_columns = int(empty.sum())

    def draw(self, state: np.ndarray, u: np.ndarray) -> np.ndarray:
        """A 0-based bin per row of ``state`` (bins of every variable so far), from ``u``."""
        col = state[:, self.parents] @ self.strides if self.parents.size else 0
        rows = self.cdf[col] if self.parents.size else self.cdf[np.zeros(u.size, np.int64)]
        k = (rows < u[:, None]).sum(axis=1)
        return np.minimum(k, self.r - 1)


def _cdfs(net: Network, alpha: float) -> dict[int, _Cdf]:
    out = {}
    for i in net.order:
        v = net.variables[i]
        assert v.counts is not None
        bins = [net.variables[p].bins for p in v.parents]
        out[i] = _Cdf(v.counts, alpha, v.parents, bins)
    return out


def default_alpha(model: EncounterModel) -> float:
    """The Dirichlet prior by default: 1 for a sparse model (the correlated one, whose
    tables have columns without counts), 0 for one trained on hundreds of millions of
    observations (the uncorrelated one)."""
    return 1.0 if model.initial.total < 1e7 else 0.0


def sample(
    model: EncounterModel,
    n: int,
    rng: np.random.Generator,
    *,
    seconds: int = 50,
    alpha: float | None = None,
    fixed: Mapping[str, int] | None = None,
) -> Samples:
    """Draw ``n`` samples of ``seconds`` one-second columns.

    Parameters
    ----------
    model : EncounterModel
        The model.
    n : int
        Samples M ≥ 1.
    rng : numpy.random.Generator
        The run's random stream.
    seconds : int
        Columns per sample (50 for the correlated model: TCA at 40 s).
    alpha : float | None
        The Dirichlet prior added to every count (None: :func:`default_alpha`).
    fixed : mapping of label to 1-based bin, optional
        Variables held at a bin ("start" presets: the uncorrelated model's geographic domain
        and airspace class, say). A fixed variable's parents must be fixed too.

    Raises
    ------
    ModelFileError
        A fixed variable that is unknown, out of its bins, or has a parent that is not fixed.
    """
    if n < 1 or seconds < 1:
        raise ValueError(f"need n >= 1 and seconds >= 1; got {n}, {seconds}")
    a = default_alpha(model) if alpha is None else float(alpha)
    if a < 0.0:
        raise ValueError(f"alpha must be >= 0; got {alpha}")
    init, trans = model.initial, model.transition
    preset = _presets(model, fixed or {})
    state = np.zeros((n, len(init.variables)), dtype=np.int64)
    for i, k in preset.items():
        state[:, i] = k
    for i, cdf in _cdfs(init, a).items():
        if i not in preset:
            state[:, i] = cdf.draw(state, rng.random(n))
    dynamic = tuple(i for i, _ in model.temporal)
    dyn_bins = np.empty((n, seconds, len(dynamic)), dtype=np.int64)
    dyn_bins[:, 0, :] = state[:, list(dynamic)]
    if seconds > 1:
        x = np.zeros((n, len(trans.variables)), dtype=np.int64)
        x[:, : len(init.variables)] = state
        steps = _cdfs(trans, a)
        for t in range(1, seconds):
            for j, cdf in steps.items():
                x[:, j] = cdf.draw(x, rng.random(n))
            for i, j in model.temporal:
                x[:, i] = x[:, j]
            dyn_bins[:, t, :] = x[:, list(dynamic)]
    values = np.empty(state.shape, dtype=np.float64)
    for i in range(state.shape[1]):
        values[:, i] = _values(model, i, state[:, i], rng)
    dyn_values = np.empty(dyn_bins.shape, dtype=np.float64)
    for d, i in enumerate(dynamic):
        dyn_values[:, 0, d] = values[:, i]
        rate = float(model.resample_rates[i])
        for t in range(1, seconds):
            b = dyn_bins[:, t, d]
            fresh = b != dyn_bins[:, t - 1, d]
            if rate > 0.0:
                fresh |= rng.random(n) < rate
            held = dyn_values[:, t - 1, d]
            drawn = _values(model, i, b, rng)
            dyn_values[:, t, d] = np.where(fresh, drawn, held)
    return Samples(model, seconds, state, values, dynamic, dyn_bins, dyn_values)


def _presets(model: EncounterModel, fixed: Mapping[str, int]) -> dict[int, int]:
    net = model.initial
    out: dict[int, int] = {}
    for label, bin_1 in fixed.items():
        try:
            i = net.index(label)
        except KeyError:
            raise ModelFileError(
                f"{model.path}: fixed: no variable {label!r}; expected one of "
                f"{', '.join(net.labels)}"
            ) from None
        r = net.variables[i].bins
        if not 1 <= int(bin_1) <= r:
            raise ModelFileError(
                f"{model.path}: fixed: {label} = {bin_1}, expected a bin from 1 to {r}"
            )
        out[i] = int(bin_1) - 1
    for i in out:
        loose = [net.variables[p].label for p in net.variables[i].parents if p not in out]
        if loose:
            raise ModelFileError(
                f"{model.path}: fixed: {net.variables[i].label} depends on "
                f"{', '.join(loose)}, which must be fixed too"
            )
    return out


def _values(
    model: EncounterModel, i: int, bins: np.ndarray, rng: np.random.Generator
) -> np.ndarray:
    """Values of variable ``i`` for 0-based ``bins`` (a fresh uniform draw within each)."""
    edges = model.boundaries[i]
    if edges is None:
        return bins.astype(np.float64) + 1.0  # categorical: the 1-based bin index
    lo, hi = edges[bins], edges[bins + 1]
    v = lo + (hi - lo) * rng.random(bins.size)
    zero = model.zero_bins[i]
    if zero is not None:
        v[bins == zero] = 0.0
    return v
