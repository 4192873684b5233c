"""The compiled per-tick steps: which C extensions are loaded, and why not.

Each step has its Python reference beside it (the code that documents the equations) and a C
extension built at install (``hatch_build.py``) that computes the same bits faster; a test
holds the two together. An extension is used only when it was built from the sources beside
it: the SHA-256 compiled into it must match that of the shared ``_compiled.h`` and its ``.c``
file, so a source edited since the build (an editable install not yet rebuilt:
``scripts/setup``) falls back to the reference with a warning rather than flying stale code.
``HARNESS_PURE_PYTHON=1`` in the environment turns every extension off (the reference everywhere).
"""

import hashlib
import importlib
import os
import warnings
from functools import cache
from pathlib import Path
from types import ModuleType

PURE_PYTHON_ENV = "HARNESS_PURE_PYTHON"

# Extension module → its C source inside the package (as hatch_build.py builds them).
EXTENSIONS = {
    "harness.control._energy_step": "control/_energy_step.c",
    "harness.world._state_read": "world/_state_read.c",
    "harness.pilots._autopilot_step": "pilots/_autopilot_step.c",
    "harness.metrics._control_stats": "metrics/_control_stats.c",
    "harness.smooth._reference_step": "smooth/_reference_step.c",
    "harness.metrics._separation_step": "metrics/_separation_step.c",
    "harness.record._log_encode": "record/_log_encode.c",
    "harness.record._mcap_chunk": "record/_mcap_chunk.c",
}

_PACKAGE = Path(__file__).resolve().parent
HEADER = _PACKAGE / "_compiled.h"  # shared by every extension, hashed with each source


def _sha256(source: Path) -> str:
    """What hatch_build.py compiles into an extension: the SHA-256 of the shared header and
    its source."""
    return hashlib.sha256(HEADER.read_bytes() + source.read_bytes()).hexdigest()


def _status(name: str) -> tuple[ModuleType | None, str]:
    if os.environ.get(PURE_PYTHON_ENV, "") not in ("", "0"):
        return None, f"off ({PURE_PYTHON_ENV} is set)"
    try:
        module = importlib.import_module(name)
    except ImportError:
        return None, "not built (no C compiler at install?): the Python reference runs"
    source = _PACKAGE / EXTENSIONS[name]
    built = getattr(module, "SOURCE_SHA256", "")
    if not (source.is_file() and HEADER.is_file()) or _sha256(source) != built:
        return None, f"stale (built from another {source.name}: run scripts/setup)"
    return module, "compiled"


@cache
def extension(name: str) -> ModuleType | None:
    """The extension ``name`` when it is built from its source beside it, else None (with a
    warning when it is stale)."""
    module, status = _status(name)
    if status.startswith("stale"):
        warnings.warn(f"harness: {name} is {status}; the Python reference runs", stacklevel=2)
    return module


def statuses() -> dict[str, str]:
    """Each extension's state: ``compiled``, ``off``, ``not built`` or ``stale`` (with why)."""
    return {name: _status(name)[1] for name in EXTENSIONS}
