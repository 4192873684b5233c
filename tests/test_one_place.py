"""One formula, one place: g only in harness/units.py, angle wrapping in harness/geometry.py."""

import ast
import io
import re
import tokenize
from pathlib import Path

PACKAGE = Path(__file__).resolve().parent.parent / "harness"

HOMES = {"harness/units.py", "harness/geometry.py"}
# Model parameters equal to a g by their published definition, named as such, not gravity.
MODEL_PARAMETERS = {("harness/control/rcam.py", "THRUST_N_PER_KG_RAD")}

GRAVITY_VALUES = {9.81, 9.80665}
# `x % (2 * math.pi)`, `% (2.0 * np.pi)`, `% math.tau`, `% np.tau`: a hand-written wrap.
HAND_WRAP = re.compile(r"%\s*\(?\s*(?:2(?:\.0*)?\s*\*\s*(?:math|np|numpy)\.pi|(?:math|np)\.tau)\b")


def _sources() -> list[tuple[str, str]]:
    out = []
    for path in sorted(PACKAGE.rglob("*.py")):
        name = path.relative_to(PACKAGE.parent).as_posix()
        if name not in HOMES:
            out.append((name, path.read_text(encoding="utf-8")))
    return out


def gravity_literals(name: str, text: str) -> list[str]:
    """``file:line`` of every float literal equal to a g, outside named model parameters."""
    found = []
    for tok in tokenize.generate_tokens(io.StringIO(text).readline):
        if tok.type != tokenize.NUMBER:
            continue
        value = ast.literal_eval(tok.string)
        if not isinstance(value, float) or value not in GRAVITY_VALUES:
            continue
        assigned = tok.line.split("=", 1)[0].strip()
        if (name, assigned) not in MODEL_PARAMETERS:
            found.append(f"{name}:{tok.start[0]}")
    return found


def hand_wraps(name: str, text: str) -> list[str]:
    """``file:line`` of every hand-written ``% 2π`` in code (comments and strings aside)."""
    found = []
    for n, line in enumerate(_code_only(text).splitlines(), start=1):
        if HAND_WRAP.search(line):
            found.append(f"{name}:{n}")
    return found


def _code_only(text: str) -> str:
    """The source with comments and string literals blanked, line numbers kept."""
    lines = text.splitlines(keepends=True)
    out = [list(line) for line in lines]
    for tok in tokenize.generate_tokens(io.StringIO(text).readline):
        if tok.type not in (tokenize.COMMENT, tokenize.STRING):
            continue
        (r0, c0), (r1, c1) = tok.start, tok.end
        for r in range(r0, r1 + 1):
            row = out[r - 1]
            start = c0 if r == r0 else 0
            end = c1 if r == r1 else len(row)
            for c in range(start, end):
                if row[c] != "\n":
                    row[c] = " "
    return "".join("".join(row) for row in out)


def test_the_checks_catch_what_they_look_for() -> None:
    code = "import math\nG = 9.81\nh = (a + math.pi) % (2 * math.pi) - math.pi\n"
    assert gravity_literals("x.py", code) == ["x.py:2"]
    assert hand_wraps("x.py", code) == ["x.py:3"]
    assert hand_wraps("x.py", "h = a % (2.0 * np.pi)  # fine: % math.tau in a comment\n") == [
        "x.py:1"
    ]
    assert hand_wraps("x.py", '"""Wrapped: ψ % (2 * math.pi)."""\n') == []
    assert gravity_literals("harness/control/rcam.py", "THRUST_N_PER_KG_RAD = 9.81\n") == []


def test_gravity_is_written_once() -> None:
    found = [hit for name, text in _sources() for hit in gravity_literals(name, text)]
    assert not found, "use harness.units.G_MPS2 instead of a literal g at " + ", ".join(found)


def test_angles_are_wrapped_by_harness_geometry() -> None:
    found = [hit for name, text in _sources() for hit in hand_wraps(name, text)]
    assert not found, "use harness.geometry.wrap_pi/wrap_2pi at " + ", ".join(found)
