"""Aircraft models loaded into a silent JSBSim ``FGFDMExec`` (found by ``harness.catalog``)."""

import contextlib
import os
import sys
from collections.abc import Iterator

import jsbsim

from harness.catalog import (
    ModelLocation,
    available_models,
    project_aircraft_dir,
    resolve_model,
    stock_root_dir,
)
from harness.errors import ModelError

__all__ = [
    "ModelLocation",
    "available_models",
    "new_fdm",
    "project_aircraft_dir",
    "quiet_native_output",
    "resolve_model",
    "stock_root_dir",
]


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
