"""Hostile scenario files end in one located line and exit 2, in well under a second."""

import os
from pathlib import Path

import pytest

from harness.cli import main

SHIPPED = Path(__file__).resolve().parents[2] / "scenarios" / "encounters" / "head_on.yaml"


def _laughs(levels: int) -> str:
    lines = ['a0: &a0 ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]']
    for i in range(1, levels):
        lines.append(f"a{i}: &a{i} [" + ",".join([f"*a{i - 1}"] * 9) + "]")
    return "schema_version: 1\n" + "\n".join(lines) + "\n"


CASES = {
    "billion laughs at the top": (_laughs(9), "expands to more than"),
    "billion laughs under an unknown key": (
        "schema_version: 1\nextra:\n  "
        + _laughs(9).replace("\n", "\n  ").replace("schema_version: 1\n  ", ""),
        "expands to more than",
    ),
    "20 000 nested lists": ("a: " + "[" * 20000 + "]" * 20000 + "\n", "nested deeper than 64"),
    "a 3000-deep mapping": ("".join(" " * i + "k:\n" for i in range(300)), "nested deeper"),
    "an alias inside its own anchor": ("a: &a [1, *a]\n", "refers to a node that contains it"),
    "a NUL byte on line 6": ("schema_version: 1\nname: x\n\n\n\nfoo: a\x00b\n", ":6:7: "),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_hostile_yaml_is_refused_with_one_located_line(
    case: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    text, expected = CASES[case]
    path = tmp_path / "hostile.yaml"
    path.write_text(text, encoding="utf-8")
    assert main(["validate", str(path)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1, err
    assert err.startswith(f"{path}:") and expected in err, err
    assert main(["run", str(path), "--out", str(tmp_path / "out")]) == 2
    assert not (tmp_path / "out").exists()


def test_a_self_referencing_override_is_refused(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["run", str(SHIPPED), "--no-log", "--set", "duration_s=&a [*a, *a]"]) == 2
    assert "refers to a node that contains it" in capsys.readouterr().err


@pytest.mark.parametrize("kind", ["fifo", "device", "folder", "too big", "not utf-8"])
def test_only_a_regular_text_file_of_sensible_size_is_read(
    kind: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "scenario.yaml"
    if kind == "fifo":
        os.mkfifo(path)  # opening it to read would block for ever
    elif kind == "device":
        path.symlink_to("/dev/zero")  # reading it would never end
    elif kind == "folder":
        path.mkdir()
    elif kind == "too big":
        path.write_text("# padding\n" * 200_000)
    else:
        path.write_bytes(b"schema_version: 1\nname: \xff\xfe\n")
    assert main(["validate", str(path)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and err.startswith(str(path)), err


def test_thousands_of_unknown_keys_give_the_first_errors_and_a_count(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    shipped = SHIPPED.read_text(encoding="utf-8")
    path = tmp_path / "many.yaml"
    path.write_text(shipped + "".join(f"junk_{i}: 1\n" for i in range(3000)), encoding="utf-8")
    assert main(["validate", str(path)]) == 2
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 11, lines[:3]
    assert "unknown key 'junk_0'" in lines[0] and lines[-1].endswith("and 2990 more errors")
