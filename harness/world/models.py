"""Finding aircraft models by name: the project's ``aircraft/`` folder, then JSBSim's own."""

import contextlib
import os
import sys
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import jsbsim

from harness.errors import ModelError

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
    package = Path(__file__).resolve().parent.parent
    checkout = package.parent
    if (checkout / "pyproject.toml").is_file() and (checkout / "aircraft").is_dir():
        return checkout / "aircraft"
    installed = package / "_aircraft"
    return installed if installed.is_dir() else None


def stock_root_dir() -> Path:
    """JSBSim's shipped data folder (aircraft, engine, systems)."""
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
        When no model of that name exists; the message lists a few that do.
    """
    project = project_aircraft_dir()
    if project is not None and (project / name / f"{name}.xml").is_file():
        return ModelLocation(name, project, stock_root_dir(), True)
    stock = stock_root_dir() / "aircraft"
    if (stock / name / f"{name}.xml").is_file():
        return ModelLocation(name, stock, stock_root_dir(), False)
    known = available_models()
    hint = ", ".join(known[:12]) + (", …" if len(known) > 12 else "")
    raise ModelError(f"unknown aircraft model {name!r}: expected one of {hint}")


def new_fdm(location: ModelLocation, dt_s: float) -> "jsbsim.FGFDMExec":
    """A silent ``FGFDMExec`` with the model loaded and the time step set.

    Parameters
    ----------
    location : ModelLocation
        The model to load.
    dt_s : float
        FDM time step [s].
    """
    jsbsim.FGJSBBase().debug_lvl = 0
    fdm = jsbsim.FGFDMExec(str(location.root_dir))
    fdm.set_debug_level(0)
    fdm.disable_output()
    # Stock models may declare <input> sockets (the 737 opens a telnet port on 0.0.0.0:5137
    # in run_ic): a harness accepts no commands from outside its own loop.
    fdm.disable_input()
    fdm.set_aircraft_path(str(location.aircraft_dir))
    with quiet_native_output():
        loaded = fdm.load_model(location.name)
    if not loaded:
        raise ModelError(
            f"aircraft model {location.name!r} in {location.aircraft_dir} failed to load"
        )
    fdm.set_dt(dt_s)
    return fdm


@contextlib.contextmanager
def quiet_native_output() -> Iterator[None]:
    """Silence what JSBSim's C++ code prints to the process's stdout and stderr."""
    streams = []
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
            streams.append(stream.fileno())
        except (AttributeError, OSError, ValueError):
            continue
    saved = [os.dup(fd) for fd in streams]
    try:
        with open(os.devnull, "wb") as devnull:
            for fd in streams:
                os.dup2(devnull.fileno(), fd)
        yield
    finally:
        for fd, copy in zip(streams, saved, strict=True):
            os.dup2(copy, fd)
            os.close(copy)
