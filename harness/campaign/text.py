"""Scenario text from a plain dict: YAML, lists of numbers in flow style."""

import io
from typing import Any

from ruamel.yaml import YAML
from ruamel.yaml.comments import CommentedMap, CommentedSeq


def _rt(node: Any) -> Any:
    if isinstance(node, dict):
        m = CommentedMap()
        for k, v in node.items():
            m[k] = _rt(v)
        return m
    if isinstance(node, list | tuple):
        s = CommentedSeq(_rt(v) for v in node)
        if all(isinstance(v, int | float) for v in node):
            s.fa.set_flow_style()
        return s
    return node


def scenario_text(scenario: dict[str, Any]) -> str:
    """The YAML text of a scenario given as plain dicts, lists and scalars."""
    yaml = YAML(typ="rt")
    yaml.width = 100
    out = io.StringIO()
    yaml.dump(_rt(scenario), out)
    return out.getvalue()
