"""Hard limits on scenario YAML, checked on the event stream before anything is built.

A YAML document can describe far more than its size suggests: aliases re-use a node without
copying it, so nine anchors of nine aliases each (the "billion laughs") are a few hundred bytes
that expand to a billion scalars once the document is turned into plain data; and a deep
nesting of ``[`` overflows the recursive composer. The parser itself is an iterative state
machine, so walking its events is linear in the text and bounded in memory: this module walks
them as the composer takes them (one pass builds the document and measures it), counting the
nesting depth and the size every anchor would expand to, and refuses a document past the
limits with a located one-line error at the event that crosses them.
"""

import io
from dataclasses import dataclass
from typing import Any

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
from ruamel.yaml.parser import RoundTripParser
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


class _Limits:
    """The running measure of an event stream: nesting depth and expanded node count."""

    def __init__(self, filename: str) -> None:
        self.filename = filename
        self.sizes: dict[str, int] = {}  # anchor -> expanded node count
        self.stack: list[_Open] = []
        self.total = 0

    def feed(self, event: Any) -> None:
        """Account for one parser event; raise :class:`ScenarioError` past a limit."""
        if not isinstance(event, NodeEvent | MappingEndEvent | SequenceEndEvent):
            return
        stack = self.stack
        if isinstance(event, MappingStartEvent | SequenceStartEvent):
            if len(stack) >= MAX_DEPTH:
                raise ScenarioError(
                    f"{self._where(event)}: nested deeper than {MAX_DEPTH} levels, expected a"
                    " scenario (mappings and lists a few levels deep)"
                )
            stack.append(_Open(event.anchor))
            return
        if isinstance(event, MappingEndEvent | SequenceEndEvent):
            done = stack.pop()
            if done.anchor is not None:
                self.sizes[done.anchor] = done.nodes
            size = done.nodes
        elif isinstance(event, AliasEvent):
            if any(o.anchor == event.anchor for o in stack):
                raise ScenarioError(
                    f"{self._where(event)}: the alias *{event.anchor} refers to a node that"
                    " contains it, expected an alias to a finished node"
                )
            size = self.sizes.get(str(event.anchor), 1)
        else:  # a scalar
            size = 1
            if event.anchor is not None:
                self.sizes[event.anchor] = 1
        if stack:
            stack[-1].nodes += size
        else:
            self.total += size
        if self.total + sum(o.nodes for o in stack) > MAX_NODES:
            raise ScenarioError(
                f"{self._where(event)}: expands to more than {MAX_NODES} values through its"
                " aliases (&anchor/*alias), expected a scenario of at most that many"
            )

    def _where(self, event: Any) -> str:
        mark = event.start_mark
        return f"{self.filename}:{mark.line + 1}:{mark.column + 1}"


class _CheckedParser(RoundTripParser):
    """ruamel's round-trip parser measuring each event as the composer takes it, so that one
    pass both checks the limits and builds the document: every event goes through
    ``get_event`` once, in order, and a limit is refused at the event that crosses it, before
    the composer goes deeper or anything is constructed."""

    limits: _Limits

    def get_event(self) -> Any:
        event = super().get_event()
        self.limits.feed(event)
        return event


def load_checked(text: str, filename: str) -> Any:
    """Parse and compose a YAML document in one pass, refusing it past :data:`MAX_DEPTH`
    levels of nesting or :data:`MAX_NODES` values once its aliases are expanded (ruamel's
    round-trip containers; duplicate keys refused).

    Parameters
    ----------
    text : str
        The YAML document.
    filename : str
        Names the document in errors.

    Raises
    ------
    ScenarioError
        ``FILE:LINE:COL: ...`` at the node where a limit is crossed, or ``FILE:LINE:COL:
        invalid YAML: ...`` at any other fault of the document (a syntax error, a duplicate
        key, a character YAML does not allow).
    """
    yaml = YAML(typ="rt")
    yaml.allow_duplicate_keys = False
    yaml.Parser = _CheckedParser
    yaml.parser.limits = _Limits(filename)  # the parser this YAML object loads with
    try:
        return yaml.load(io.StringIO(text))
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
