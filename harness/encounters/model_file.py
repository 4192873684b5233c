"""MIT Lincoln Laboratory encounter-model parameter files: read, validated, as typed networks.

The format (``docs/encounter-models.md``; the correlated ``cor_v1.txt`` and the uncorrelated
``uncor_1200code_v2p1.txt`` ship in ``harness/encounters/data/``): sections introduced by a
line ``# NAME`` — ``labels_initial``, ``G_initial`` (adjacency, row = parent, column = child),
``r_initial`` (bins per variable), ``N_initial`` (every count table, concatenated),
``labels_transition``, ``G_transition``, ``r_transition``, ``N_transition`` (the tables of the
``(t+1)`` variables only), ``boundaries`` (``*`` or r + 1 bin edges per initial variable) and
``resample_rates`` (per-second probability of a fresh draw within the same bin).

A variable's table is r × q, q the product of its parents' bins; its columns are the parent
configurations with the lowest-index parent varying fastest, and it is written column by
column. Every table of one network counts the same observations (its grand total), which is
checked here along with every shape, count and edge: a broken file is an error naming the
file, the line and the section, never a network that samples nonsense.
"""

import math
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from harness.errors import HarnessError

SECTIONS = (
    "labels_initial",
    "G_initial",
    "r_initial",
    "N_initial",
    "labels_transition",
    "G_transition",
    "r_transition",
    "N_transition",
    "boundaries",
    "resample_rates",
)
MAX_FILE_BYTES = 64 * 2**20  # a model file is under 1 MB; this bounds what is read


class ModelFileError(HarnessError, ValueError):
    """A parameter file that cannot be used, with its file and line."""


@dataclass(frozen=True)
class Variable:
    """One variable of a network.

    Attributes
    ----------
    index : int
        Its 0-based index in the network (the file's order).
    label : str
        Its label without quotes (``\\dot h_1(t+1)``).
    bins : int
        Number of bins r.
    parents : tuple[int, ...]
        Parent indices in ascending order (the table's column order: the first varies fastest).
    counts : numpy.ndarray
        The count table, shape (r, q), float64 (None for a variable without a table: the
        initial variables of a transition network).
    """

    index: int
    label: str
    bins: int
    parents: tuple[int, ...]
    counts: np.ndarray | None


@dataclass(frozen=True)
class Network:
    """A Bayesian network of the file (initial, or the two-slice transition network).

    Attributes
    ----------
    variables : tuple[Variable, ...]
        In index order.
    order : tuple[int, ...]
        The variables that have tables, in a topological order (parents first).
    total : float
        The count every table sums to (the number of observations).
    """

    variables: tuple[Variable, ...]
    order: tuple[int, ...]
    total: float

    @property
    def labels(self) -> list[str]:
        """Every variable's label, in index order."""
        return [v.label for v in self.variables]

    def index(self, label: str) -> int:
        """The index of the variable labelled ``label``.

        Raises
        ------
        KeyError
            No variable has that label.
        """
        for v in self.variables:
            if v.label == label:
                return v.index
        raise KeyError(label)


@dataclass(frozen=True)
class EncounterModel:
    """A parameter file, read and checked.

    Attributes
    ----------
    path : pathlib.Path
        Where it was read from.
    initial : Network
        The initial (static) network.
    transition : Network
        The transition network: the initial variables (dynamic ones with ``(t)``) then the
        ``(t+1)`` variables, which alone have tables.
    boundaries : tuple[numpy.ndarray | None, ...]
        Per initial variable, its r + 1 ascending bin edges, or None for ``*`` (the bin index
        is the value).
    resample_rates : numpy.ndarray
        Per initial variable, the per-second probability of a fresh draw within its bin.
    temporal : tuple[tuple[int, int], ...]
        Pairs (initial index of a dynamic variable, transition index of its ``(t+1)`` twin).
    zero_bins : tuple[int | None, ...]
        Per initial variable, the 0-based bin that straddles zero (a value drawn in it is
        exactly 0), or None.
    """

    path: Path
    initial: Network
    transition: Network
    boundaries: tuple[np.ndarray | None, ...]
    resample_rates: np.ndarray
    temporal: tuple[tuple[int, int], ...]
    zero_bins: tuple[int | None, ...]


def read_model(path: str | Path) -> EncounterModel:
    """Read and check a parameter file.

    Raises
    ------
    ModelFileError
        A file that is missing, unreadable or malformed, naming the line and the section:
        a missing or repeated section, a shape that disagrees with the labels, a count table
        of the wrong length or with negative entries, tables whose totals differ, a cyclic
        graph, bin edges that do not ascend or do not match the bins.
    """
    path = Path(path)
    try:
        if path.stat().st_size > MAX_FILE_BYTES:
            raise ModelFileError(f"{path}: larger than {MAX_FILE_BYTES} bytes; not a model file")
        text = path.read_text(encoding="ascii")
    except FileNotFoundError:
        raise ModelFileError(f"{path}: no such encounter-model file") from None
    except UnicodeDecodeError:
        raise ModelFileError(f"{path}: not an ASCII text file; expected a model file") from None
    except OSError as exc:
        raise ModelFileError(f"{path}: cannot be read: {exc.strerror or exc}") from None
    sections = _sections(path, text)
    return _build(path, sections)


@dataclass(frozen=True)
class _Section:
    line: int  # 1-based line of the "# NAME" header
    rows: list[list[str]]  # whitespace-split payload lines (empty lines dropped)


def _sections(path: Path, text: str) -> dict[str, _Section]:
    out: dict[str, _Section] = {}
    current: str | None = None
    for n, raw in enumerate(text.replace("\r", "").split("\n"), start=1):
        line = raw.strip()
        if line.startswith("#"):
            name = line[1:].strip()
            if name not in SECTIONS:
                raise ModelFileError(
                    f"{path}:{n}: unknown section {name!r}; expected one of {', '.join(SECTIONS)}"
                )
            if name in out:
                raise ModelFileError(f"{path}:{n}: section {name!r} appears twice")
            out[name] = _Section(n, [])
            current = name
        elif line:
            if current is None:
                raise ModelFileError(f"{path}:{n}: text before the first section header")
            out[current].rows.append(line.split() if "labels" not in current else [line])
    missing = [s for s in SECTIONS if s not in out]
    if missing:
        raise ModelFileError(f"{path}: missing section(s) {', '.join(missing)}")
    return out


def _labels(path: Path, s: _Section, name: str) -> list[str]:
    if len(s.rows) != 1:
        raise ModelFileError(f"{path}:{s.line}: {name}: expected one line of labels")
    labels = [x.strip().strip('"').strip() for x in s.rows[0][0].split(",")]
    labels = [x for x in labels if x]
    if not labels or len(set(labels)) != len(labels):
        raise ModelFileError(f"{path}:{s.line}: {name}: labels empty or repeated")
    return labels


def _ints(path: Path, s: _Section, name: str, tokens: list[str]) -> np.ndarray:
    try:
        values = np.array([int(t) for t in tokens], dtype=np.int64)
    except ValueError:
        bad = next(t for t in tokens if not re.fullmatch(r"[+-]?\d+", t))
        raise ModelFileError(
            f"{path}:{s.line}: {name}: got {bad!r}, expected whole numbers"
        ) from None
    if (values < 0).any():
        raise ModelFileError(f"{path}:{s.line}: {name}: negative entries; expected counts ≥ 0")
    return values


def _graph(path: Path, s: _Section, name: str, n: int) -> np.ndarray:
    if len(s.rows) != n or any(len(r) != n for r in s.rows):
        raise ModelFileError(f"{path}:{s.line}: {name}: expected {n} rows of {n} 0/1 entries")
    g = np.array([_ints(path, s, name, r) for r in s.rows])
    if ((g != 0) & (g != 1)).any():
        raise ModelFileError(f"{path}:{s.line}: {name}: entries other than 0 and 1")
    if np.diag(g).any():
        raise ModelFileError(f"{path}:{s.line}: {name}: a variable is its own parent")
    return g


def _toposort(path: Path, s: _Section, name: str, g: np.ndarray, nodes: list[int]) -> list[int]:
    """``nodes`` in an order where every parent among them comes first (stable by index)."""
    done: set[int] = {i for i in range(g.shape[0]) if i not in nodes}
    order: list[int] = []
    left = list(nodes)
    while left:
        ready = [i for i in left if all(p in done for p in np.flatnonzero(g[:, i]))]
        if not ready:
            raise ModelFileError(f"{path}:{s.line}: {name}: the graph has a cycle")
        for i in ready:
            order.append(i)
            done.add(i)
        left = [i for i in left if i not in done]
    return order


def _tables(
    path: Path,
    s: _Section,
    name: str,
    g: np.ndarray,
    r: np.ndarray,
    labels: list[str],
    nodes: list[int],
) -> tuple[dict[int, np.ndarray], float]:
    tokens = [t for row in s.rows for t in row]
    counts = _ints(path, s, name, tokens).astype(np.float64)
    tables: dict[int, np.ndarray] = {}
    at = 0
    for i in nodes:
        parents = np.flatnonzero(g[:, i])
        q = int(np.prod(r[parents])) if parents.size else 1
        size = int(r[i]) * q
        if at + size > counts.size:
            expected = sum(int(r[j]) * int(np.prod(r[np.flatnonzero(g[:, j])])) for j in nodes)
            raise ModelFileError(
                f"{path}:{s.line}: {name}: got {counts.size} counts, expected {expected} "
                "(Σ bins × parent configurations)"
            )
        # Written column by column: column j holds the r counts of parent configuration j.
        tables[i] = counts[at : at + size].reshape(q, int(r[i])).T.copy()
        at += size
    if at != counts.size:
        raise ModelFileError(
            f"{path}:{s.line}: {name}: got {counts.size} counts, expected {at} "
            "(Σ bins × parent configurations)"
        )
    totals = {i: float(t.sum()) for i, t in tables.items()}
    values = list(totals.values())
    total = max(set(values), key=values.count)  # what most tables count
    for i, t in totals.items():
        if not math.isclose(t, total, rel_tol=0.0, abs_tol=0.5):
            raise ModelFileError(
                f"{path}:{s.line}: {name}: the table of {labels[i]!r} counts {t:.0f} "
                f"observations, the others {total:.0f}; every table of a network counts the same"
            )
    return tables, total


def _build(path: Path, sec: dict[str, _Section]) -> EncounterModel:
    labels0 = _labels(path, sec["labels_initial"], "labels_initial")
    n = len(labels0)
    g0 = _graph(path, sec["G_initial"], "G_initial", n)
    r0 = _bins(path, sec["r_initial"], "r_initial", n)
    tables0, total0 = _tables(path, sec["N_initial"], "N_initial", g0, r0, labels0, list(range(n)))
    order0 = _toposort(path, sec["G_initial"], "G_initial", g0, list(range(n)))
    labels1 = _labels(path, sec["labels_transition"], "labels_transition")
    m = len(labels1)
    if m <= n:
        raise ModelFileError(
            f"{path}:{sec['labels_transition'].line}: labels_transition: {m} labels, expected "
            f"the {n} initial ones and at least one (t+1) variable"
        )
    g1 = _graph(path, sec["G_transition"], "G_transition", m)
    r1 = _bins(path, sec["r_transition"], "r_transition", m)
    if not np.array_equal(r1[:n], r0):
        raise ModelFileError(
            f"{path}:{sec['r_transition'].line}: r_transition: its first {n} bins differ from "
            "r_initial"
        )
    nexts = list(range(n, m))
    if g1[:, :n].any():
        raise ModelFileError(
            f"{path}:{sec['G_transition'].line}: G_transition: an initial variable has a "
            "parent; only (t+1) variables may"
        )
    tables1, total1 = _tables(path, sec["N_transition"], "N_transition", g1, r1, labels1, nexts)
    order1 = _toposort(path, sec["G_transition"], "G_transition", g1, nexts)
    temporal = _temporal(path, sec["labels_transition"], labels0, labels1, r1)
    boundaries = _boundaries(path, sec["boundaries"], labels0, r0)
    rates = _rates(path, sec["resample_rates"], n)
    initial = Network(
        tuple(
            Variable(i, labels0[i], int(r0[i]), tuple(np.flatnonzero(g0[:, i]).tolist()),
                     tables0[i])
            for i in range(n)
        ),
        tuple(order0),
        total0,
    )  # fmt: skip
    transition = Network(
        tuple(
            Variable(i, labels1[i], int(r1[i]), tuple(np.flatnonzero(g1[:, i]).tolist()),
                     tables1.get(i))
            for i in range(m)
        ),
        tuple(order1),
        total1,
    )  # fmt: skip
    zero = tuple(_zero_bin(b) for b in boundaries)
    return EncounterModel(path, initial, transition, boundaries, rates, temporal, zero)


def _bins(path: Path, s: _Section, name: str, n: int) -> np.ndarray:
    tokens = [t for row in s.rows for t in row]
    r = _ints(path, s, name, tokens)
    if r.size != n or (r < 1).any():
        raise ModelFileError(
            f"{path}:{s.line}: {name}: got {r.size} bin counts, expected {n} of at least 1"
        )
    return r


def _temporal(
    path: Path, s: _Section, labels0: list[str], labels1: list[str], r1: np.ndarray
) -> tuple[tuple[int, int], ...]:
    """Each dynamic initial variable with its (t+1) twin, matched by label."""
    pairs = []
    for j in range(len(labels0), len(labels1)):
        label = labels1[j]
        if not label.endswith("(t+1)"):
            raise ModelFileError(
                f"{path}:{s.line}: labels_transition: {label!r} follows the initial variables "
                "but is not a (t+1) variable"
            )
        base = label[: -len("(t+1)")]
        now = base + "(t)"
        if now not in labels1[: len(labels0)]:
            raise ModelFileError(
                f"{path}:{s.line}: labels_transition: {label!r} has no {now!r} among the "
                "initial variables"
            )
        i = labels1.index(now)
        if labels0[i] != base.strip() and labels0[i] != now:
            raise ModelFileError(
                f"{path}:{s.line}: labels_transition: {now!r} stands where the initial "
                f"network has {labels0[i]!r}"
            )
        if r1[i] != r1[j]:
            raise ModelFileError(
                f"{path}:{s.line}: labels_transition: {label!r} has {r1[j]} bins, {now!r} {r1[i]}"
            )
        pairs.append((i, j))
    return tuple(pairs)


def _boundaries(
    path: Path, s: _Section, labels: list[str], r: np.ndarray
) -> tuple[np.ndarray | None, ...]:
    if len(s.rows) != len(labels):
        raise ModelFileError(
            f"{path}:{s.line}: boundaries: {len(s.rows)} lines, expected one per initial "
            f"variable ({len(labels)})"
        )
    out: list[np.ndarray | None] = []
    for k, row in enumerate(s.rows):
        line = s.line + 1 + k
        if row == ["*"]:
            out.append(None)
            continue
        try:
            edges = np.array([float(t) for t in row])
        except ValueError:
            raise ModelFileError(
                f"{path}:{line}: boundaries of {labels[k]!r}: expected '*' or numbers"
            ) from None
        if edges.size != r[k] + 1 or not np.all(np.isfinite(edges)) or np.any(np.diff(edges) <= 0):
            raise ModelFileError(
                f"{path}:{line}: boundaries of {labels[k]!r}: got {edges.size} edges, expected "
                f"{r[k] + 1} finite ascending ones (bins + 1)"
            )
        out.append(edges)
    return tuple(out)


def _rates(path: Path, s: _Section, n: int) -> np.ndarray:
    tokens = [t for row in s.rows for t in row]
    try:
        rates = np.array([float(t) for t in tokens])
    except ValueError:
        raise ModelFileError(f"{path}:{s.line}: resample_rates: expected numbers") from None
    if rates.size != n or np.any((rates < 0) | (rates > 1)) or not np.all(np.isfinite(rates)):
        raise ModelFileError(
            f"{path}:{s.line}: resample_rates: expected {n} probabilities in [0, 1]"
        )
    return rates


def _zero_bin(edges: np.ndarray | None) -> int | None:
    """The bin whose lower edge is below 0 and upper edge above it (numeric, ≥ 3 edges)."""
    if edges is None or edges.size < 3:
        return None
    hit = np.flatnonzero((edges[:-1] < 0.0) & (edges[1:] > 0.0))
    return int(hit[0]) if hit.size else None
