"""What the harness ships, by name: aircraft models (the project's ``aircraft/`` folder, then
JSBSim's) and scenarios (``scenarios/`` in a checkout, ``harness/_scenarios`` installed).

A leaf module (file lookups only), so scenario validation can check a model name without
importing the world that flies it, and every command can take a shipped scenario's name.
"""

import difflib
import functools
import os
import re
from dataclasses import dataclass
from pathlib import Path

from harness.errors import HarnessError, ModelError

MODEL_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]{0,63}$")  # a folder name, never a path

_ENV_VAR = "HARNESS_AIRCRAFT_DIR"


@dataclass(frozen=True)
class ModelLocation:
    """Where a JSBSim model lives.

    Attributes
    ----------
    name : str
        Model name, as given to ``FGFDMExec.load_model``.
    aircraft_dir : pathlib.Path
        Folder that holds ``<name>/<name>.xml``.
    root_dir : pathlib.Path
        JSBSim root folder (engines, systems) used for this model.
    project : bool
        True for a model of the project's ``aircraft/`` folder.
    """

    name: str
    aircraft_dir: Path
    root_dir: Path
    project: bool


def project_aircraft_dir() -> Path | None:
    """The project's aircraft folder: $HARNESS_AIRCRAFT_DIR, the checkout's, or the installed."""
    env = os.environ.get(_ENV_VAR)
    if env:
        return Path(env)
    package = Path(__file__).resolve().parent
    checkout = package.parent
    if (checkout / "pyproject.toml").is_file() and (checkout / "aircraft").is_dir():
        return checkout / "aircraft"
    installed = package / "_aircraft"
    return installed if installed.is_dir() else None


def stock_root_dir() -> Path:
    """JSBSim's shipped data folder (aircraft, engine, systems)."""
    import jsbsim  # imported when a model is looked up: listing names needs no FDM

    return Path(jsbsim.get_default_root_dir())


def available_models() -> list[str]:
    """Names of every model that :func:`resolve_model` can find, sorted."""
    names: set[str] = set()
    for folder in (project_aircraft_dir(), stock_root_dir() / "aircraft"):
        if folder is None or not folder.is_dir():
            continue
        names.update(p.name for p in folder.iterdir() if (p / f"{p.name}.xml").is_file())
    return sorted(names)


def resolve_model(name: str) -> ModelLocation:
    """Locate a model by name, the project's ``aircraft/`` folder first.

    Raises
    ------
    ModelError
        When the name is not a plain model name (a path, say) or no model of that name
        exists; the message lists a few that do and points to ``harness models``.
    """
    if not MODEL_NAME.match(name):
        raise ModelError(
            f"model {name!r} is not a model name, expected a folder name of letters, digits,"
            " '_', '-' and '.' such as 'rcam' (harness models lists them)"
        )
    project = project_aircraft_dir()
    if project is not None and (project / name / f"{name}.xml").is_file():
        return ModelLocation(name, project, stock_root_dir(), True)
    stock = stock_root_dir() / "aircraft"
    if (stock / name / f"{name}.xml").is_file():
        return ModelLocation(name, stock, stock_root_dir(), False)
    known = available_models()
    hint = ", ".join(known[:12]) + (", …" if len(known) > 12 else "")
    raise ModelError(
        f"unknown aircraft model {name!r}: expected one of {hint} (harness models lists all)"
    )


@dataclass(frozen=True)
class ShippedScenario:
    """A scenario file that comes with the harness.

    Attributes
    ----------
    name : str
        Its file name without ``.yaml``; ``harness run NAME`` finds it.
    folder : str
        Its folder below the scenarios root (``thesis``, ``encounters``, ...).
    path : pathlib.Path
        The file.
    description : str
        The first sentence of its ``description:`` (read from the file when first asked for:
        finding a scenario by name parses no YAML).
    """

    name: str
    folder: str
    path: Path

    @functools.cached_property
    def description(self) -> str:
        """The first sentence of the ``description:``."""
        return _first_sentence(self.path)


def shipped_scenarios_dir() -> Path | None:
    """The shipped scenarios: the checkout's ``scenarios/`` or the installed package's."""
    package = Path(__file__).resolve().parent
    checkout = package.parent
    if (checkout / "pyproject.toml").is_file() and (checkout / "scenarios").is_dir():
        return checkout / "scenarios"
    installed = package / "_scenarios"
    return installed if installed.is_dir() else None


CAMPAIGNS_FOLDER = "campaigns"  # campaign files (harness campaign run), not scenarios


def scenario_files(root: Path) -> list[Path]:
    """The scenario YAML files under ``root``, sorted: every ``*.yaml`` but the campaign
    files of a ``campaigns/`` folder."""
    return [
        p
        for p in sorted(root.rglob("*.yaml"))
        if CAMPAIGNS_FOLDER not in p.relative_to(root).parts[:-1]
    ]


def shipped_scenarios() -> list[ShippedScenario]:
    """Every shipped scenario, by folder then name."""
    root = shipped_scenarios_dir()
    if root is None:
        return []
    out = []
    for path in scenario_files(root):
        folder = path.parent.relative_to(root).as_posix()
        folder = "" if folder == "." else folder
        out.append(ShippedScenario(path.stem, folder, path))
    return out


@dataclass(frozen=True)
class ShippedFile:
    """A shipped file that is not a scenario: a campaign, a settings file or an encounter.

    Attributes
    ----------
    name : str
        Its file name without its extension (a campaign's: ``harness campaign run NAME``).
    folder : str
        Its folder below the scenarios root.
    path : pathlib.Path
        The file.
    kind : str
        ``campaign`` (``campaigns/*.yaml``), ``settings`` (``*.set``, for ``--set-file``) or
        ``daa`` (DAIDALUS ``*.daa`` encounters, for ``harness import daa``).
    """

    name: str
    folder: str
    path: Path
    kind: str

    @functools.cached_property
    def description(self) -> str:
        """The first sentence of what the file says about itself."""
        if self.kind == "campaign":
            return _first_sentence(self.path)
        if self.kind == "settings":
            return _sentence(" ".join(_leading_comment(self.path).split()))
        return _daa_description(self.path)


def shipped_files() -> list[ShippedFile]:
    """The shipped campaigns, settings files and DAIDALUS encounters, by kind, then folder
    and name."""
    root = shipped_scenarios_dir()
    if root is None:
        return []
    found = [(p, "campaign") for p in sorted((root / CAMPAIGNS_FOLDER).glob("*.yaml"))]
    found += [(p, "settings") for p in sorted(root.rglob("*.set"))]
    found += [(p, "daa") for p in sorted(root.rglob("*.daa"))]
    out = []
    for path, kind in found:
        folder = path.parent.relative_to(root).as_posix()
        out.append(ShippedFile(path.stem, "" if folder == "." else folder, path, kind))
    return out


def find_campaign(given: str | Path) -> Path:
    """The campaign file a command was given: a path, or a shipped campaign's name.

    Raises
    ------
    HarnessError
        When it is neither, naming the closest shipped names.
    """
    path = Path(given)
    if path.exists():
        return path
    text = str(given).removesuffix(".yaml").removeprefix(f"{CAMPAIGNS_FOLDER}/")
    campaigns = [f for f in shipped_files() if f.kind == "campaign"]
    for f in campaigns:
        if f.name == text:
            return f.path
    raise _not_found(given, text, [f.name for f in campaigns], "campaign")


def _not_found(given: str | Path, name: str, names: list[str], kind: str) -> HarnessError:
    """The error for a name that is no file and no shipped one, with the closest names."""
    close = difflib.get_close_matches(name, names, n=3)
    hint = f" (did you mean {', '.join(close)}?)" if close else ""
    return HarnessError(
        f"{given}: no such {kind} file or shipped {kind}{hint}; harness scenarios lists"
        " the shipped ones"
    )


def _leading_comment(path: Path) -> str:
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except (OSError, UnicodeDecodeError):
        return ""
    out = []
    for line in lines:
        if not line.startswith("#"):
            break
        out.append(line.lstrip("#").strip())
    return " ".join(out)


def _daa_description(path: Path) -> str:
    """A ``.daa`` file's row in its folder's README table (``| `NAME.daa`, ... | what |``)."""
    try:
        readme = (path.parent / "README.md").read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError):
        return ""
    for line in readme.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 2 and f"`{path.name}`" in cells[0]:
            return cells[1][:1].upper() + cells[1][1:]
    return ""


def find_scenario(given: str | Path) -> Path:
    """The scenario file a command was given: a path, or a shipped scenario's name.

    ``NAME`` and ``FOLDER/NAME`` (with or without ``.yaml``) name shipped scenarios; a path
    that exists is taken as it is.

    Raises
    ------
    HarnessError
        When it is neither, naming the closest shipped names and ``harness scenarios``.
    """
    path = Path(given)
    if path.exists():
        return path
    text = str(given).removesuffix(".yaml")
    shipped = shipped_scenarios()
    matches = [s.path for s in shipped if text in (s.name, f"{s.folder}/{s.name}")]
    if len(matches) == 1:
        return matches[0]
    names = [s.name for s in shipped]
    if len(matches) > 1:
        folders = ", ".join(f"{s.folder}/{s.name}" for s in shipped if s.name == text)
        raise HarnessError(f"{given}: more than one shipped scenario has that name: {folders}")
    raise _not_found(given, text.rpartition("/")[2], names, "scenario")


def _first_sentence(path: Path) -> str:
    """The first sentence of a shipped file's ``description:`` (empty if it has none).

    Only the top-level ``description:`` entry is read (its line and the indented lines under
    it), not the whole file: ``harness scenarios`` reads every shipped file. A block scalar
    (``>`` or ``|``) whose lines are all indented is read as text (its words are what the
    sentence keeps); any other form is parsed as YAML.
    """
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
        start = next(i for i, line in enumerate(lines) if line.startswith("description:"))
    except (OSError, UnicodeDecodeError, StopIteration):
        return ""
    end = start + 1
    while end < len(lines) and (not lines[end].strip() or lines[end][0] in " \t#"):
        end += 1
    block = lines[start:end]
    head = block[0].removeprefix("description:").strip()
    if head in (">", ">-", "|", "|-") and all(not x.strip() or x[0] in " \t" for x in block[1:]):
        return _sentence(" ".join(" ".join(block[1:]).split()))
    return _sentence(_parsed_description("\n".join(block)))


def _parsed_description(text: str) -> str:
    """The ``description:`` entry of ``text`` parsed as YAML, its whitespace collapsed."""
    from ruamel.yaml import YAML
    from ruamel.yaml.error import YAMLError

    try:
        data = YAML(typ="safe").load(text)
    except YAMLError:
        return ""
    return " ".join(str(data.get("description", "")).split()) if isinstance(data, dict) else ""


# Abbreviations after which ". " does not end a sentence.
_ABBREVIATIONS = ("Fig.", "Figs.", "Eq.", "Eqs.", "eq.", "eqs.", "e.g.", "i.e.", "cf.", "vs.",
                  "et al.", "No.", "Sec.", "Ch.", "approx.")  # fmt: skip


def _sentence(text: str) -> str:
    """The first sentence of ``text``: up to the first ". " that does not follow one of the
    usual abbreviations ("Fig.", "eq.", "e.g.", ...)."""
    at = 0
    while (dot := text.find(". ", at)) >= 0:
        head = text[: dot + 1]
        if not head.endswith(_ABBREVIATIONS):
            return head
        at = dot + 2
    return text


def docs_dir() -> Path | None:
    """The documentation: the checkout's ``docs/`` or the installed package's copy."""
    package = Path(__file__).resolve().parent
    checkout = package.parent
    if (checkout / "pyproject.toml").is_file() and (checkout / "docs").is_dir():
        return checkout / "docs"
    installed = package / "_docs"
    return installed if installed.is_dir() else None
