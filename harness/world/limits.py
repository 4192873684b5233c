"""Control-surface, throttle and state limits of an aircraft model, from its ``limits.yaml``.

Every project model keeps its limits in one place, ``aircraft/<name>/limits.yaml``, in degrees
(the unit its sources print) with the unit in each key; they are converted to radians here.
Stock JSBSim models have no such file and get generic defaults, marked by ``generic=True``
and a ``source`` that says so.
"""

import functools
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ruamel.yaml import YAML
from ruamel.yaml.error import YAMLError

from harness.errors import ModelError
from harness.world.models import resolve_model

LIMITS_FILE = "limits.yaml"

_REQUIRED_DEG = (
    "aileron_max_deg",
    "elevator_min_deg",
    "elevator_max_deg",
    "rudder_max_deg",
    "pitch_min_deg",
    "pitch_max_deg",
    "pitch_rate_max_deg_s",
    "roll_max_deg",
    "roll_rate_max_deg_s",
)
_REQUIRED_OTHER = ("source", "throttle_min_norm", "throttle_max_norm")
_OPTIONAL = ("throttle_min_deg", "throttle_max_deg")
_KNOWN = frozenset(_REQUIRED_DEG + _REQUIRED_OTHER + _OPTIONAL)


@dataclass(frozen=True)
class AircraftLimits:
    """Limits of one aircraft model.

    Surface limits are positions of the surfaces JSBSim reports (``fcs/*-pos-rad``) at the
    ends of the normalised commands; state limits are the envelope a controller must keep.

    Attributes
    ----------
    model : str
        Model name.
    source : str
        Where the numbers come from (a report, a book, or "generic defaults").
    generic : bool
        True when the numbers are generic defaults, not the model's own.
    aileron_max_rad : float
        Aileron deflection limit, symmetric [rad].
    elevator_min_rad, elevator_max_rad : float
        Elevator (tailplane) deflection limits, positive trailing edge down [rad].
    rudder_max_rad : float
        Rudder deflection limit, symmetric [rad].
    throttle_min_norm, throttle_max_norm : float
        Normalised throttle command range [-].
    throttle_min_rad, throttle_max_rad : float or None
        Throttle limits in radians, for models whose throttle is an angle (the RCAM's δ_th)
        [rad]; None otherwise.
    pitch_min_rad, pitch_max_rad : float
        Pitch attitude limits [rad].
    pitch_rate_max_rps : float
        Pitch rate limit, symmetric [rad/s].
    roll_max_rad : float
        Roll (bank) attitude limit, symmetric [rad].
    roll_rate_max_rps : float
        Roll rate limit, symmetric [rad/s].
    """

    model: str
    source: str
    generic: bool
    aileron_max_rad: float
    elevator_min_rad: float
    elevator_max_rad: float
    rudder_max_rad: float
    throttle_min_norm: float
    throttle_max_norm: float
    throttle_min_rad: float | None
    throttle_max_rad: float | None
    pitch_min_rad: float
    pitch_max_rad: float
    pitch_rate_max_rps: float
    roll_max_rad: float
    roll_rate_max_rps: float


def generic_limits(model_name: str) -> AircraftLimits:
    """Generic defaults for a model without a ``limits.yaml`` (flagged ``generic=True``).

    Surface limits are typical of the stock JSBSim transports (the 737's ±0.3 rad elevator,
    ±0.35 rad aileron and rudder, rounded to 20°); the state limits are a conservative
    normal-operations envelope (pitch −15°…+25°, bank ±30°, pitch rate ±10°/s, roll rate
    ±15°/s). They are placeholders, not properties of the model.
    """
    d = math.radians
    return AircraftLimits(
        model=model_name,
        source=f"generic defaults: model {model_name!r} has no {LIMITS_FILE}",
        generic=True,
        aileron_max_rad=d(20.0),
        elevator_min_rad=d(-20.0),
        elevator_max_rad=d(20.0),
        rudder_max_rad=d(20.0),
        throttle_min_norm=0.0,
        throttle_max_norm=1.0,
        throttle_min_rad=None,
        throttle_max_rad=None,
        pitch_min_rad=d(-15.0),
        pitch_max_rad=d(25.0),
        pitch_rate_max_rps=d(10.0),
        roll_max_rad=d(30.0),
        roll_rate_max_rps=d(15.0),
    )


def _line_of(data: Any, key: str) -> int | None:
    try:
        return int(data.lc.key(key)[0]) + 1
    except (AttributeError, KeyError, TypeError):
        return None


def _number(data: Any, key: str, path: Path) -> float:
    value = data[key]
    if isinstance(value, bool) or not isinstance(value, int | float):
        line = _line_of(data, key)
        where = f"{path}:{line}" if line else str(path)
        raise ModelError(f"{where}: field {key!r} must be a number, got {value!r}")
    return float(value)


def read_limits_file(path: Path, model_name: str) -> AircraftLimits:
    """Read and validate one ``limits.yaml``.

    Parameters
    ----------
    path : pathlib.Path
        The file.
    model_name : str
        Model name recorded in the result.

    Raises
    ------
    ModelError
        When the file cannot be parsed, misses a field, has an unknown one, or holds a value
        that is not a number or out of order (a minimum above its maximum, a negative
        symmetric limit); the message names the file, line and field.
    """
    try:
        data = YAML(typ="rt").load(path.read_text(encoding="utf-8"))
    except (OSError, YAMLError) as exc:
        raise ModelError(f"{path}: cannot read limits: {exc}") from exc
    if not hasattr(data, "keys"):
        raise ModelError(f"{path}: expected a mapping of limit fields, got {type(data).__name__}")
    unknown = sorted(set(data.keys()) - _KNOWN)
    if unknown:
        key = unknown[0]
        raise ModelError(
            f"{path}:{_line_of(data, key)}: unknown field {key!r}; expected {sorted(_KNOWN)}"
        )
    missing = [k for k in _REQUIRED_DEG + _REQUIRED_OTHER if k not in data]
    if missing:
        raise ModelError(f"{path}: missing field(s) {missing}")
    if not isinstance(data["source"], str) or not data["source"].strip():
        raise ModelError(f"{path}:{_line_of(data, 'source')}: field 'source' must be a text")
    if ("throttle_min_deg" in data) != ("throttle_max_deg" in data):
        raise ModelError(f"{path}: give both throttle_min_deg and throttle_max_deg, or neither")

    deg = {k: _number(data, k, path) for k in _REQUIRED_DEG}
    thr_deg = {k: _number(data, k, path) for k in _OPTIONAL if k in data}
    thr_norm = {k: _number(data, k, path) for k in ("throttle_min_norm", "throttle_max_norm")}
    for low, high in (
        ("elevator_min_deg", "elevator_max_deg"),
        ("pitch_min_deg", "pitch_max_deg"),
    ):
        if deg[low] >= deg[high]:
            raise ModelError(f"{path}: {low} = {deg[low]} must be below {high} = {deg[high]}")
    if thr_norm["throttle_min_norm"] >= thr_norm["throttle_max_norm"]:
        raise ModelError(f"{path}: throttle_min_norm must be below throttle_max_norm")
    if thr_deg and thr_deg["throttle_min_deg"] >= thr_deg["throttle_max_deg"]:
        raise ModelError(f"{path}: throttle_min_deg must be below throttle_max_deg")
    for key in (
        "aileron_max_deg",
        "rudder_max_deg",
        "pitch_rate_max_deg_s",
        "roll_max_deg",
        "roll_rate_max_deg_s",
    ):
        if deg[key] <= 0.0:
            raise ModelError(
                f"{path}:{_line_of(data, key)}: field {key!r} must be positive, got {deg[key]}"
            )

    r = math.radians
    return AircraftLimits(
        model=model_name,
        source=str(data["source"]).strip(),
        generic=False,
        aileron_max_rad=r(deg["aileron_max_deg"]),
        elevator_min_rad=r(deg["elevator_min_deg"]),
        elevator_max_rad=r(deg["elevator_max_deg"]),
        rudder_max_rad=r(deg["rudder_max_deg"]),
        throttle_min_norm=thr_norm["throttle_min_norm"],
        throttle_max_norm=thr_norm["throttle_max_norm"],
        throttle_min_rad=r(thr_deg["throttle_min_deg"]) if thr_deg else None,
        throttle_max_rad=r(thr_deg["throttle_max_deg"]) if thr_deg else None,
        pitch_min_rad=r(deg["pitch_min_deg"]),
        pitch_max_rad=r(deg["pitch_max_deg"]),
        pitch_rate_max_rps=r(deg["pitch_rate_max_deg_s"]),
        roll_max_rad=r(deg["roll_max_deg"]),
        roll_rate_max_rps=r(deg["roll_rate_max_deg_s"]),
    )


def load_limits(model_name: str) -> AircraftLimits:
    """The limits of a model: its ``limits.yaml``, or generic defaults for a model without one.

    Parameters
    ----------
    model_name : str
        A model name :func:`harness.world.models.resolve_model` knows.

    Raises
    ------
    ModelError
        When the model is unknown or its ``limits.yaml`` is invalid.
    """
    location = resolve_model(model_name)
    path = location.aircraft_dir / model_name / LIMITS_FILE
    if location.project and path.is_file():
        stat = path.stat()
        return _read_limits_cached(path, model_name, stat.st_mtime_ns, stat.st_size)
    return generic_limits(model_name)


@functools.lru_cache(maxsize=64)
def _read_limits_cached(path: Path, model_name: str, mtime_ns: int, size: int) -> AircraftLimits:
    """:func:`read_limits_file` once per file version (a run's pilots each load their model's
    limits; the result is frozen). An edited file (its time or size) is read again."""
    return read_limits_file(path, model_name)
