"""Load scenario YAML into a validated :class:`Scenario`, with ``FILE:LINE:COL`` errors."""

import contextlib
import os
import stat
from collections.abc import Sequence
from pathlib import Path
from typing import Any, TypeVar, get_args

from pydantic import BaseModel, ValidationError
from ruamel.yaml.comments import CommentedMap, CommentedSeq

from harness.errors import HarnessError, ScenarioError
from harness.scenario.model import Scenario
from harness.scenario.planners import section_model
from harness.scenario.rules import FieldError
from harness.scenario.yaml_limits import MAX_FILE_BYTES, load_checked

MAX_ERROR_LINES = 10  # the first errors, then a count: 20 000 unknown keys stay readable
_UNION_TAGS = frozenset({"enu", "geodetic", "autopilot", "sense_and_avoid", "energy"})
ModelT = TypeVar("ModelT", bound=BaseModel)


def load_scenario(path: str | Path, overrides: Sequence[str] = ()) -> Scenario:
    """Read and validate a scenario file.

    Raises
    ------
    ScenarioError
        With one line per problem, each ``FILE:LINE:COL: field.path: message``.
    """
    p = Path(path)
    text = read_scenario_text(p)
    return load_scenario_text(text, str(p), overrides)


def read_scenario_text(path: Path) -> str:
    """The text of a scenario file: a regular UTF-8 file of at most :data:`MAX_FILE_BYTES`.

    A FIFO, a device (``/dev/zero``) or a folder is refused before anything is read, and no
    more than the limit is ever read, so a hostile path can neither hang nor exhaust memory.

    Raises
    ------
    ScenarioError
        Naming the file and what it is instead.
    """
    try:
        st = os.stat(path)
    except FileNotFoundError:
        raise ScenarioError(f"{path}: no such scenario file") from None
    except OSError as exc:
        raise ScenarioError(f"{path}: cannot be read: {exc.strerror or exc}") from None
    if stat.S_ISDIR(st.st_mode):
        raise ScenarioError(f"{path}: is a folder, expected a scenario YAML file")
    if not stat.S_ISREG(st.st_mode):
        raise ScenarioError(
            f"{path}: is not a regular file (a FIFO, socket or device), expected a scenario"
            " YAML file"
        )
    if st.st_size > MAX_FILE_BYTES:
        raise ScenarioError(
            f"{path}: is {st.st_size} bytes, expected a scenario of at most {MAX_FILE_BYTES}"
        )
    try:
        with open(path, "rb") as f:
            raw = f.read(MAX_FILE_BYTES + 1)
    except OSError as exc:
        raise ScenarioError(f"{path}: cannot be read: {exc.strerror or exc}") from None
    if len(raw) > MAX_FILE_BYTES:
        raise ScenarioError(f"{path}: grew past {MAX_FILE_BYTES} bytes while being read")
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = raw[: exc.start].count(b"\n") + 1
        raise ScenarioError(
            f"{path}:{line}:1: not UTF-8 text (byte 0x{raw[exc.start]:02x}), expected a"
            " scenario YAML file"
        ) from None
    return text


def read_set_file(path: Path) -> list[str]:
    """The ``PATH=VALUE`` overrides of a settings file (``--set-file``): one a line, ``#``
    starting a comment, blank lines skipped.

    Raises
    ------
    HarnessError
        The file cannot be read.
    """
    try:
        lines = Path(path).read_text(encoding="utf-8").splitlines()
    except OSError as exc:
        raise HarnessError(f"{path}: cannot be read: {exc.strerror or exc}") from None
    return [ln.split("#", 1)[0].strip() for ln in lines if ln.split("#", 1)[0].strip()]


def load_scenario_text(
    text: str, filename: str = "<scenario>", overrides: Sequence[str] = ()
) -> Scenario:
    """Validate scenario YAML given as text; ``filename`` names it in errors.

    ``overrides`` are ``dotted.path=value`` settings applied before validation, the value
    read as YAML (``link.sensor.pos_sigma_m=10``, ``aircraft.1.initial.airspeed_mps=180``).
    """
    return load_model_text(Scenario, text, filename, overrides, "scenario")


def load_model_text(
    model: type[ModelT],
    text: str,
    filename: str,
    overrides: Sequence[str] = (),
    what: str = "scenario",
    union_tags: frozenset[str] = frozenset(),
) -> ModelT:
    """Validate YAML text against a pydantic ``model`` with ``FILE:LINE:COL`` errors (the
    machinery of scenarios, for any file the harness reads: campaigns too).

    ``what`` names the kind of file in messages; ``union_tags`` are the tags of the model's
    tagged unions, which pydantic puts in error locations and which are not fields.

    Raises
    ------
    ScenarioError
        With one line per problem, each ``FILE:LINE:COL: field.path: message``.
    """
    data = load_checked(text, filename)
    if not isinstance(data, CommentedMap):
        raise ScenarioError(f"{filename}:1:1: expected a mapping of {what} fields at the top")
    for item in overrides:
        _override(data, item, filename)
    try:
        return model.model_validate(_plain(data))
    except ValidationError as exc:
        tags = _UNION_TAGS | union_tags
        lines = _format_errors(exc, data, filename, model, tags, MAX_ERROR_LINES, overrides)
        more = exc.error_count() - len(lines)
        if more > 0:
            lines.append(f"{filename}: … and {more} more errors")
        raise ScenarioError("\n".join(lines)) from None


def locate(text: str, filename: str, loc: tuple[int | str, ...]) -> str:
    """``FILE:LINE:COL`` of the deepest node of ``loc`` in a scenario's text (for errors found
    after validation, such as an initial condition that cannot be trimmed)."""
    try:
        root = load_checked(text, filename)
    except ScenarioError:
        return f"{filename}:1:1"
    line, col = _position(root, loc) if isinstance(root, CommentedMap) else (0, 0)
    return f"{filename}:{line + 1}:{col + 1}"


def _override(data: CommentedMap, item: str, filename: str) -> None:
    """Apply one ``path=value`` override in place."""
    path, sep, raw = item.partition("=")
    if not sep or not path:
        raise ScenarioError(f"--set {item!r}: expected dotted.path=value")
    value = load_checked(raw, f"--set {path}") if raw.strip() else None
    keys = path.split(".")
    node: Any = data
    for depth, key in enumerate(keys):
        last = depth == len(keys) - 1
        where = ".".join(keys[: depth + 1])
        if isinstance(node, list):
            if not key.isdigit() or int(key) >= len(node):
                raise ScenarioError(
                    f"{filename}: --set {path}: {where} is not an index of a list of {len(node)}"
                )
            if last:
                node[int(key)] = value
            else:
                node = node[int(key)]
        elif isinstance(node, dict):
            if last:
                node[key] = value
            else:
                if key not in node or node[key] is None:
                    node[key] = CommentedMap()
                node = node[key]
        else:
            raise ScenarioError(f"{filename}: --set {path}: {where} is not a mapping or list")


def _plain(node: Any) -> Any:
    """ruamel's round-trip containers to plain dicts, lists and scalars."""
    if isinstance(node, dict):
        return {str(k): _plain(v) for k, v in node.items()}
    if isinstance(node, list):
        return [_plain(v) for v in node]
    if hasattr(node, "__float__") and type(node).__name__ == "ScalarFloat":
        return float(node)
    if type(node).__name__ in ("ScalarBoolean",):
        return bool(node)
    if type(node).__name__ in ("ScalarInt", "HexInt", "OctalInt", "BinaryInt"):
        return int(node)
    if type(node).__name__ in (
        "DoubleQuotedScalarString",
        "SingleQuotedScalarString",
        "LiteralScalarString",
        "FoldedScalarString",
        "PlainScalarString",
    ):
        return str(node)
    return node


def _position(
    root: CommentedMap, loc: tuple[int | str, ...], tags: frozenset[str] = _UNION_TAGS
) -> tuple[int, int]:
    """Line and column (0-based) of the deepest node of ``loc`` present in the YAML."""
    node: Any = root
    line, col = 0, 0
    for key in loc:
        if isinstance(node, CommentedMap) and key in node:
            # A key set by an override has no position in the file: keep the parent's.
            with contextlib.suppress(KeyError, TypeError):
                line, col = node.lc.key(key)
            node = node[key]
        elif isinstance(node, CommentedSeq) and isinstance(key, int) and 0 <= key < len(node):
            with contextlib.suppress(KeyError, TypeError):
                line, col = node.lc.item(key)
            node = node[key]
        elif isinstance(key, str) and key in tags:
            continue
        else:
            break
    return line, col


def _path(
    loc: tuple[int | str, ...], tagged: int | None = None, tags: frozenset[str] = _UNION_TAGS
) -> str:
    """``loc`` as a dotted path; union tags among its first ``tagged`` keys (all when None)
    are pydantic's, not fields, and are left out."""
    parts: list[str] = []
    for n, key in enumerate(loc):
        if isinstance(key, int):
            parts.append(f"[{key}]")
        elif key in tags and (tagged is None or n < tagged):
            continue
        else:
            parts.append(("." if parts else "") + key)
    return "".join(parts) or "<top>"


def _allowed_keys(
    loc: tuple[int | str, ...],
    root: Any = Scenario,
    tags: frozenset[str] = _UNION_TAGS,
    data: Any = None,
) -> list[str]:
    """Field names the model at ``loc`` accepts (for 'unknown key' messages); ``data``, the
    file's content, resolves a planner section to its planner's own model."""
    model: Any = root
    node: Any = data
    for n, key in enumerate(loc):
        if isinstance(key, str) and key in tags:
            continue
        if isinstance(node, dict | list):
            try:
                node = node[key]  # type: ignore[index]
            except (KeyError, IndexError, TypeError):
                node = None
        if isinstance(key, int) or not (isinstance(model, type) and issubclass(model, BaseModel)):
            continue
        field = model.model_fields.get(key)
        if field is None:
            return []
        tag = loc[n + 1] if n + 1 < len(loc) and loc[n + 1] in tags else None
        model = _tagged_model(field.annotation, str(tag)) if tag else None
        model = model or _first_model(field.annotation)
        if model is BaseModel:  # a planner section: its model is its planner's
            model = section_model(_plain(node))
    if isinstance(model, type) and issubclass(model, BaseModel):
        return list(model.model_fields)
    return []


def _tagged_model(annotation: Any, tag: str) -> Any:
    """The member of a tagged union that carries ``tag``, None when there is none."""
    for arg in get_args(annotation):
        if get_args(arg) and any(getattr(m, "tag", None) == tag for m in get_args(arg)[1:]):
            return _first_model(arg)
        found = _tagged_model(arg, tag)
        if found is not None:
            return found
    return None


def _first_model(annotation: Any) -> Any:
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return annotation
    for arg in get_args(annotation):
        found = _first_model(arg)
        if found is not None:
            return found
    return None


def _format_errors(
    exc: ValidationError,
    root: CommentedMap,
    filename: str,
    model: type[BaseModel] = Scenario,
    tags: frozenset[str] = _UNION_TAGS,
    limit: int | None = None,
    overrides: Sequence[str] = (),
) -> list[str]:
    lines: list[str] = []
    # An error in a value a --set gave is that argument's, not the file's.
    given = {item.partition("=")[0].strip(): item for item in overrides}
    for err in exc.errors(include_url=False):
        if limit is not None and len(lines) >= limit:
            break
        loc = tuple(err["loc"])
        tagged = len(loc)
        cause = err.get("ctx", {}).get("error")
        if isinstance(cause, FieldError):
            # A cross-field rule: point at the field it names, below the model that raised it.
            loc = (*loc, *cause.loc)
        line, col = _position(root, loc, tags)
        kind = err["type"]
        if kind == "extra_forbidden":
            allowed = _allowed_keys(loc[:-1], model, tags, root)
            msg = f"unknown key {loc[-1]!r}"
            if allowed:
                msg += f"; expected one of: {', '.join(allowed)}"
            path = _path(loc, tags=tags)
        elif kind == "missing":
            msg = "required field is missing"
            path = _path(loc, tags=tags)
        else:
            msg = err["msg"]
            if msg.startswith("Value error, "):
                msg = msg[len("Value error, ") :]
            if not isinstance(err.get("input"), dict | list):
                msg += f" (got {err.get('input')!r})"
            path = _path(loc, tagged, tags)
        keys = ".".join(str(k) for k in loc if k not in tags)
        setter = next(
            (item for p, item in given.items() if keys == p or keys.startswith(p + ".")), None
        )
        where = f"--set {setter}" if setter is not None else f"{filename}:{line + 1}:{col + 1}"
        lines.append(f"{where}: {path}: {msg}")
    return lines
