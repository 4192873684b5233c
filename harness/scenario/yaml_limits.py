"""Hard limits on scenario YAML, checked on the event stream before anything is built.

A YAML document can describe far more than its size suggests: aliases re-use a node without
copying it, so nine anchors of nine aliases each (the "billion laughs") are a few hundred bytes
that expand to a billion scalars once the document is turned into plain data; and a deep
nesting of ``[`` overflows the recursive composer. The parser itself is an iterative state
machine, so walking its events is linear in the text and bounded in memory: this module walks
them once, measuring the nesting depth and the size every anchor would expand to, and refuses
a document past the limits with a located one-line error before it is composed.
"""

import io
from dataclasses import dataclass

from ruamel.yaml import YAML
from ruamel.yaml.error import MarkedYAMLError, YAMLError
from ruamel.yaml.events import (
    AliasEvent,
    MappingEndEvent,
    MappingStartEvent,
    NodeEvent,
    SequenceEndEvent,
    SequenceStartEvent,
)
from ruamel.yaml.reader import ReaderError

from harness.errors import ScenarioError

MAX_FILE_BYTES = 1 << 20  # [B] a scenario is a few kB; 1 MiB leaves room for long sweeps
MAX_DEPTH = 64  # nesting of mappings and sequences; shipped scenarios use at most 8
MAX_NODES = 100_000  # nodes after expanding every alias; shipped scenarios have < 2000


@dataclass
class _Open:
    """A mapping or sequence being read: its anchor and the nodes inside it so far."""

    anchor: str | None
    nodes: int = 1


def check_limits(text: str, filename: str) -> None:
    """Refuse YAML nested deeper than :data:`MAX_DEPTH` or expanding past :data:`MAX_NODES`.

    Parameters
    ----------
    text : str
        The YAML document.
    filename : str
        Names the document in errors.

    Raises
    ------
    ScenarioError
        ``FILE:LINE:COL: ...`` at the node where a limit is crossed, or at a YAML syntax error.
    """
    sizes: dict[str, int] = {}  # anchor -> expanded node count
    stack: list[_Open] = []
    total = 0
    try:
        for event in YAML(typ="rt").parse(io.StringIO(text)):
            if not isinstance(event, NodeEvent | MappingEndEvent | SequenceEndEvent):
                continue
            mark = event.start_mark
            where = f"{filename}:{mark.line + 1}:{mark.column + 1}"
            if isinstance(event, MappingStartEvent | SequenceStartEvent):
                if len(stack) >= MAX_DEPTH:
                    raise ScenarioError(
                        f"{where}: nested deeper than {MAX_DEPTH} levels, expected a scenario"
                        " (mappings and lists a few levels deep)"
                    )
                stack.append(_Open(event.anchor))
                continue
            if isinstance(event, MappingEndEvent | SequenceEndEvent):
                done = stack.pop()
                if done.anchor is not None:
                    sizes[done.anchor] = done.nodes
                size = done.nodes
            elif isinstance(event, AliasEvent):
                if any(o.anchor == event.anchor for o in stack):
                    raise ScenarioError(
                        f"{where}: the alias *{event.anchor} refers to a node that contains it,"
                        " expected an alias to a finished node"
                    )
                size = sizes.get(str(event.anchor), 1)
            else:  # a scalar
                size = 1
                if event.anchor is not None:
                    sizes[event.anchor] = 1
            if stack:
                stack[-1].nodes += size
            else:
                total += size
            if total + sum(o.nodes for o in stack) > MAX_NODES:
                raise ScenarioError(
                    f"{where}: expands to more than {MAX_NODES} values through its aliases"
                    " (&anchor/*alias), expected a scenario of at most that many"
                )
    except ReaderError as exc:
        line = text.count("\n", 0, exc.position) + 1
        column = exc.position - (text.rfind("\n", 0, exc.position) + 1) + 1
        char = _codepoint(exc.character)
        raise ScenarioError(
            f"{filename}:{line}:{column}: invalid YAML: the character {char} is not allowed,"
            " expected printable text"
        ) from None
    except MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        loc = f"{mark.line + 1}:{mark.column + 1}" if mark is not None else "1:1"
        problem = exc.problem or exc.context or "malformed YAML"
        raise ScenarioError(f"{filename}:{loc}: invalid YAML: {problem}") from None
    except YAMLError as exc:
        raise ScenarioError(f"{filename}:1:1: invalid YAML: {exc}") from None


def _codepoint(character: object) -> str:
    """``U+0000`` for a character ruamel reports as a str or as its code."""
    code = ord(character[:1]) if isinstance(character, str) and character else character
    return f"U+{code:04X}" if isinstance(code, int) else repr(character)
