"""The shipped encounter-model files read as the format says (shapes, totals, the first
table of the correlated model, zero bins, the temporal map), and a broken file is an error
that names its file, line and section."""

from pathlib import Path

import numpy as np
import pytest

from harness.encounters import CORRELATED, UNCORRELATED
from harness.encounters.model_file import ModelFileError, read_model


def test_the_correlated_model_reads_with_its_totals_and_first_tables() -> None:
    m = read_model(CORRELATED)
    assert len(m.initial.variables) == 16 and len(m.transition.variables) == 20
    assert m.initial.total == 393_077 and m.transition.total == 19_260_773  # 49 per encounter
    a = m.initial.variables[m.initial.index("A")]
    assert a.parents == (m.initial.index("L"),)
    assert a.counts[:, 0].tolist() == [22501, 14711, 19591, 137976]  # A given L = 1
    assert m.initial.variables[m.initial.index("L")].counts[:, 0].tolist() == [
        194779, 164300, 27406, 2608, 3984
    ]  # fmt: skip
    labels = m.initial.labels
    dyn = {labels[i] for i, _ in m.temporal}
    assert dyn == {"\\dot h_1", "\\dot h_2", "\\dot \\psi_1", "\\dot \\psi_2"}
    zero = {labels[i]: k for i, k in enumerate(m.zero_bins) if k is not None}
    assert zero == {"\\dot v_1": 2, "\\dot v_2": 2, "\\dot h_1": 4, "\\dot h_2": 4,
                    "\\dot \\psi_1": 4, "\\dot \\psi_2": 4}  # fmt: skip
    assert m.boundaries[labels.index("hmd")].tolist() == [0, 0.0822896, 0.5, 1, 3]
    assert m.boundaries[labels.index("\\chi")] is None  # categorical


def test_the_uncorrelated_model_reads_with_its_totals() -> None:
    m = read_model(UNCORRELATED)
    assert m.initial.labels == ["G", "A", "L", "v", "\\dot v", "\\dot h", "\\dot \\psi"]
    assert m.initial.total == 486_848_502 and m.transition.total == 485_820_808
    assert m.initial.order == (0, 1, 2, 3, 4, 5, 6)  # a fully connected chain
    assert [m.initial.labels[i] for i, _ in m.temporal] == ["\\dot v", "\\dot h", "\\dot \\psi"]
    assert np.isclose(m.resample_rates[5], 0.0368651)


def _broken(tmp_path: Path, edit) -> Path:  # type: ignore[no-untyped-def]
    lines = CORRELATED.read_text(encoding="ascii").split("\n")
    out = tmp_path / "broken.txt"
    out.write_text("\n".join(edit(lines)), encoding="ascii")
    return out


def _replace(section: str, new: str):  # type: ignore[no-untyped-def]
    def edit(lines: list[str]) -> list[str]:
        k = lines.index(f"# {section}")
        return [*lines[: k + 1], new, *lines[k + 2 :]]

    return edit


@pytest.mark.parametrize(
    ("edit", "expected"),
    [
        (lambda ls: [x for x in ls if x != "# resample_rates"][:-2], "missing section"),
        (lambda ls: [*ls, "# N_initial", "1 2 3"], "appears twice"),
        (lambda ls: [*ls, "# priors", "1"], "unknown section 'priors'"),
        (_replace("r_initial", "4 5 2 12 2 2 6 6 5 5 9 9 9 9 4 11"), "counts, expected"),
        (_replace("resample_rates", "0 0 0"), "expected 16 probabilities"),
        (_replace("r_transition", "4 5 2 12 2 2 6 6 5 5 9 9 9 9 4 10 9 9 9 8"), "bins"),
    ],
)
def test_a_broken_file_is_a_located_error(tmp_path: Path, edit, expected: str) -> None:  # type: ignore[no-untyped-def]
    path = _broken(tmp_path, edit)
    with pytest.raises(ModelFileError, match=expected) as err:
        read_model(path)
    assert str(err.value).startswith(str(path))


def test_tables_that_count_different_observations_are_refused(tmp_path: Path) -> None:
    def edit(lines: list[str]) -> list[str]:
        k = lines.index("# N_initial")
        first, rest = lines[k + 1].split(" ", 1)
        return [*lines[: k + 1], f"{int(first) + 7} {rest}", *lines[k + 2 :]]

    with pytest.raises(ModelFileError, match=r":22: N_initial: the table of 'A' counts 393084"):
        read_model(_broken(tmp_path, edit))


def test_a_cycle_and_bad_edges_are_refused(tmp_path: Path) -> None:
    def cycle(lines: list[str]) -> list[str]:
        k = lines.index("# G_initial")
        row = lines[k + 1].split()
        row[1] = "1"  # A → L, while L → A
        return [*lines[: k + 1], " ".join(row), *lines[k + 2 :]]

    with pytest.raises(ModelFileError, match=r"cycle|counts"):
        read_model(_broken(tmp_path, cycle))

    def edges(lines: list[str]) -> list[str]:
        k = lines.index("# boundaries")
        return [*lines[: k + 1 + 6], "50 100 200 300 400 600 500", *lines[k + 8 :]]

    with pytest.raises(ModelFileError, match=r":58: boundaries of 'v_1'"):
        read_model(_broken(tmp_path, edges))
    with pytest.raises(ModelFileError, match="no such encounter-model file"):
        read_model(tmp_path / "none.txt")
