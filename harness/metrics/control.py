"""Flight-control statistics of a run: actuator use, envelope, tracking errors; their checks.

A pilot with a flight controller (the energy pilot) feeds a :class:`ControlMonitor` every
control tick with the *true* state, its reference and its commands; the run's summary
collects the result (:func:`control_summaries`) and ``expect.control`` bounds it
(:func:`check_control`).
"""

import math
from array import array
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, fields
from typing import Any, Protocol, runtime_checkable

from harness.compiled import extension
from harness.geometry import wrap_pi
from harness.metrics.check import Check
from harness.scenario.control_expect import ControlExpect
from harness.values import fast_init

_DEG = 180.0 / math.pi
CONTROL_STATS = "harness.metrics._control_stats"  # the compiled tick (harness.compiled)


@dataclass(frozen=True)
class ControlSummary:
    """One controlled aircraft's statistics over a run (NaN: not measured).

    Actuator figures are the controller's demands before clipping, so a demand outside the
    limits shows as saturation. Errors are true state minus reference.

    Attributes
    ----------
    aircraft, model : str
        Aircraft id and JSBSim model.
    control_hz : float
        Control rate [Hz].
    samples : int
        Control ticks counted.
    elevator_min_deg, elevator_max_deg : float
        Elevator demand range [deg].
    throttle_min_deg, throttle_max_deg : float
        Throttle demand range for throttles that are angles (RCAM δ_th) [deg]; NaN otherwise.
    throttle_min_norm, throttle_max_norm : float
        Throttle demand range as JSBSim's normalised command [-].
    aileron_max_deg, rudder_max_deg : float
        Largest |aileron| and |rudder| demand [deg].
    saturated_fraction : float
        Fraction of ticks with any demand clipped [-].
    pitch_min_deg, pitch_max_deg : float
        Pitch range [deg].
    pitch_rate_max_dps : float
        Largest |θ̇| [deg/s].
    airspeed_min_mps, airspeed_max_mps : float
        Airspeed range [m/s].
    roll_max_deg, roll_rate_max_dps : float
        Largest |φ| [deg] and |φ̇| [deg/s].
    pitch_error_rms_deg, pitch_error_max_deg : float
        θ − θ_d [deg].
    altitude_error_rms_m, altitude_error_max_m : float
        h − h_d [m] (NaN without an altitude reference).
    heading_error_rms_deg, heading_error_max_deg : float
        ψ − ψ_d, wrapped [deg].
    roll_error_rms_deg, roll_error_max_deg : float
        φ − φ_d [deg].
    settled_heading_error_deg : float
        Largest |ψ − ψ_target| once the heading reference is within 0.1° of its last target
        [deg]; NaN if it never was.
    """

    aircraft: str
    model: str
    control_hz: float
    samples: int
    elevator_min_deg: float
    elevator_max_deg: float
    throttle_min_deg: float
    throttle_max_deg: float
    throttle_min_norm: float
    throttle_max_norm: float
    aileron_max_deg: float
    rudder_max_deg: float
    saturated_fraction: float
    pitch_min_deg: float
    pitch_max_deg: float
    pitch_rate_max_dps: float
    airspeed_min_mps: float
    airspeed_max_mps: float
    roll_max_deg: float
    roll_rate_max_dps: float
    pitch_error_rms_deg: float
    pitch_error_max_deg: float
    altitude_error_rms_m: float
    altitude_error_max_m: float
    heading_error_rms_deg: float
    heading_error_max_deg: float
    roll_error_rms_deg: float
    roll_error_max_deg: float
    settled_heading_error_deg: float

    @classmethod
    def from_json(cls, d: Mapping[str, Any]) -> "ControlSummary":
        """Rebuild from ``RunSummary.to_json`` output (null becomes NaN)."""
        values: dict[str, Any] = {}
        for f in fields(cls):
            v = d[f.name]
            if f.name in ("aircraft", "model"):
                values[f.name] = str(v)
            elif f.name == "samples":
                values[f.name] = int(v)
            else:
                values[f.name] = math.nan if v is None else float(v)
        return cls(**values)


class _Stat:
    """Running min, max, max |x| and mean square of one quantity (NaN samples skipped).

    Plain comparisons, no builtins: the monitor adds fifteen samples per control tick.
    """

    __slots__ = ("amax", "hi", "lo", "n", "sq")

    def __init__(self) -> None:
        self.n = 0
        self.lo = math.inf
        self.hi = -math.inf
        self.amax = 0.0
        self.sq = 0.0

    def add(self, x: float) -> None:
        if x != x:  # NaN
            return
        self.n += 1
        if x < self.lo:
            self.lo = x
        if x > self.hi:
            self.hi = x
        a = -x if x < 0.0 else x
        if a > self.amax:
            self.amax = a
        self.sq += x * x

    @property
    def abs_max(self) -> float:
        return float(self.amax) if self.n else math.nan

    @property
    def rms(self) -> float:
        return math.sqrt(self.sq / self.n) if self.n else math.nan

    def low(self) -> float:
        return float(self.lo) if self.n else math.nan

    def high(self) -> float:
        return float(self.hi) if self.n else math.nan


@fast_init
@dataclass(frozen=True)
class ControlSample:
    """One control tick as the monitor needs it (SI; true state, not the measurement).

    Attributes
    ----------
    pitch_rad, pitch_rate_radps, roll_rad, roll_rate_radps, heading_rad : float
        True attitude and Euler rates.
    airspeed_mps, altitude_m : float
        True airspeed and altitude.
    pitch_ref_rad, roll_ref_rad, heading_ref_rad, altitude_ref_m : float
        The reference (altitude NaN without one).
    heading_target_rad : float
        The heading schedule's current target [rad].
    heading_settled : bool
        True once the heading reference is within 0.1° of its last target.
    elevator_rad, aileron_rad, rudder_rad : float
        Demands before clipping [rad].
    throttle_rad : float
        Throttle demand as an angle [rad], NaN for throttles that are not angles.
    throttle_norm : float
        Throttle demand as JSBSim's normalised command.
    saturated : bool
        Whether any demand was clipped.
    """

    pitch_rad: float
    pitch_rate_radps: float
    roll_rad: float
    roll_rate_radps: float
    heading_rad: float
    airspeed_mps: float
    altitude_m: float
    pitch_ref_rad: float
    roll_ref_rad: float
    heading_ref_rad: float
    altitude_ref_m: float
    heading_target_rad: float
    heading_settled: bool
    elevator_rad: float
    aileron_rad: float
    rudder_rad: float
    throttle_rad: float
    throttle_norm: float
    saturated: bool


class ControlMonitor:
    """Accumulates one aircraft's :class:`ControlSummary`.

    Parameters
    ----------
    aircraft, model : str
        Aircraft id and model name.
    control_hz : float
        Control rate [Hz].
    """

    _NAMES = (
        "elevator", "throttle", "throttle_norm", "aileron", "rudder", "pitch", "pitch_rate",
        "airspeed", "roll", "roll_rate", "e_pitch", "e_alt", "e_heading", "e_roll", "settled",
    )  # fmt: skip

    def __init__(self, aircraft: str, model: str, control_hz: float) -> None:
        self.aircraft, self.model, self.control_hz = aircraft, model, control_hz
        self._s = {k: _Stat() for k in self._NAMES}
        self._n = 0
        self._saturated = 0
        # The compiled tick (control_sample and update in one call), where it is built: its
        # ticks, saturated ticks and per-statistic n, min, max, max |x|, Σx² (_Stat's).
        module = extension(CONTROL_STATS)
        if module is not None and tuple(module.STAT_NAMES) != self._NAMES:
            raise RuntimeError("the compiled control statistics' names differ")
        self.compiled_tick = module.tick if module is not None else None
        self.flat = array("d", [0.0, 0.0, *(0.0, math.inf, -math.inf, 0.0, 0.0) * 15])

    def _stats(self) -> tuple[dict[str, _Stat], int, int]:
        """The statistics, the ticks and the saturated ticks, from whichever path added them
        (the compiled tick's array or :meth:`update`'s)."""
        flat = self.flat
        if flat[0] == 0.0:
            return self._s, self._n, self._saturated
        stats = {}
        for k, name in enumerate(self._NAMES):
            st = stats[name] = _Stat()
            n, st.lo, st.hi, st.amax, st.sq = flat[2 + 5 * k : 7 + 5 * k]
            st.n = int(n)
        return stats, int(flat[0]), int(flat[1])

    def update(self, x: ControlSample) -> None:
        """Add one control tick (the reference of the compiled tick: ``compiled_tick``)."""
        s = self._s
        self._n += 1
        if x.saturated:
            self._saturated += 1
        s["elevator"].add(x.elevator_rad * _DEG)
        s["throttle"].add(x.throttle_rad * _DEG)
        s["throttle_norm"].add(x.throttle_norm)
        s["aileron"].add(x.aileron_rad * _DEG)
        s["rudder"].add(x.rudder_rad * _DEG)
        s["pitch"].add(x.pitch_rad * _DEG)
        s["pitch_rate"].add(x.pitch_rate_radps * _DEG)
        s["airspeed"].add(x.airspeed_mps)
        s["roll"].add(x.roll_rad * _DEG)
        s["roll_rate"].add(x.roll_rate_radps * _DEG)
        s["e_pitch"].add((x.pitch_rad - x.pitch_ref_rad) * _DEG)
        s["e_alt"].add(x.altitude_m - x.altitude_ref_m)
        s["e_heading"].add(wrap_pi(x.heading_rad - x.heading_ref_rad) * _DEG)
        s["e_roll"].add((x.roll_rad - x.roll_ref_rad) * _DEG)
        if x.heading_settled:
            s["settled"].add(wrap_pi(x.heading_rad - x.heading_target_rad) * _DEG)

    def summary(self) -> ControlSummary:
        """The statistics so far."""
        s, n, saturated = self._stats()
        return ControlSummary(
            aircraft=self.aircraft,
            model=self.model,
            control_hz=float(self.control_hz),
            samples=n,
            elevator_min_deg=s["elevator"].low(),
            elevator_max_deg=s["elevator"].high(),
            throttle_min_deg=s["throttle"].low(),
            throttle_max_deg=s["throttle"].high(),
            throttle_min_norm=s["throttle_norm"].low(),
            throttle_max_norm=s["throttle_norm"].high(),
            aileron_max_deg=s["aileron"].abs_max,
            rudder_max_deg=s["rudder"].abs_max,
            saturated_fraction=float(saturated / n) if n else math.nan,
            pitch_min_deg=s["pitch"].low(),
            pitch_max_deg=s["pitch"].high(),
            pitch_rate_max_dps=s["pitch_rate"].abs_max,
            airspeed_min_mps=s["airspeed"].low(),
            airspeed_max_mps=s["airspeed"].high(),
            roll_max_deg=s["roll"].abs_max,
            roll_rate_max_dps=s["roll_rate"].abs_max,
            pitch_error_rms_deg=s["e_pitch"].rms,
            pitch_error_max_deg=s["e_pitch"].abs_max,
            altitude_error_rms_m=s["e_alt"].rms,
            altitude_error_max_m=s["e_alt"].abs_max,
            heading_error_rms_deg=s["e_heading"].rms,
            heading_error_max_deg=s["e_heading"].abs_max,
            roll_error_rms_deg=s["e_roll"].rms,
            roll_error_max_deg=s["e_roll"].abs_max,
            settled_heading_error_deg=s["settled"].abs_max,
        )


@runtime_checkable
class ControlledPilot(Protocol):
    """A pilot with a flight controller that reports its statistics."""

    def control_summary(self) -> ControlSummary | None:
        """The controller's statistics so far (None when it has no flight controller)."""
        ...


def control_summaries(pilots: Iterable[object]) -> list[ControlSummary]:
    """The statistics of every pilot that has a flight controller, in the given order."""
    out = []
    for p in pilots:
        if isinstance(p, ControlledPilot):
            summary = p.control_summary()
            if summary is not None:
                out.append(summary)
    return out


# (expect field, summary field, "min" or "max", unit shown)
_CRITERIA: tuple[tuple[str, str, str, str], ...] = (
    ("min_elevator_deg", "elevator_min_deg", "min", "°"),
    ("max_elevator_deg", "elevator_max_deg", "max", "°"),
    ("min_throttle_deg", "throttle_min_deg", "min", "°"),
    ("max_throttle_deg", "throttle_max_deg", "max", "°"),
    ("min_throttle_norm", "throttle_min_norm", "min", ""),
    ("max_throttle_norm", "throttle_max_norm", "max", ""),
    ("max_aileron_deg", "aileron_max_deg", "max", "°"),
    ("max_rudder_deg", "rudder_max_deg", "max", "°"),
    ("max_saturated_fraction", "saturated_fraction", "max", ""),
    ("min_pitch_deg", "pitch_min_deg", "min", "°"),
    ("max_pitch_deg", "pitch_max_deg", "max", "°"),
    ("max_pitch_rate_dps", "pitch_rate_max_dps", "max", "°/s"),
    ("min_airspeed_mps", "airspeed_min_mps", "min", " m/s"),
    ("max_airspeed_mps", "airspeed_max_mps", "max", " m/s"),
    ("max_roll_deg", "roll_max_deg", "max", "°"),
    ("max_roll_rate_dps", "roll_rate_max_dps", "max", "°/s"),
    ("max_pitch_error_rms_deg", "pitch_error_rms_deg", "max", "°"),
    ("max_pitch_error_deg", "pitch_error_max_deg", "max", "°"),
    ("max_altitude_error_rms_m", "altitude_error_rms_m", "max", " m"),
    ("max_altitude_error_m", "altitude_error_max_m", "max", " m"),
    ("max_heading_error_rms_deg", "heading_error_rms_deg", "max", "°"),
    ("max_heading_error_deg", "heading_error_max_deg", "max", "°"),
    ("max_roll_error_rms_deg", "roll_error_rms_deg", "max", "°"),
    ("max_roll_error_deg", "roll_error_max_deg", "max", "°"),
    ("max_settled_heading_error_deg", "settled_heading_error_deg", "max", "°"),
)


def check_control(
    summaries: Iterable[ControlSummary], expect: Mapping[str, ControlExpect]
) -> list[Check]:
    """The ``expect.control`` checks, per aircraft in the block's order, per criterion.

    A bound on a quantity that was not measured (NaN), or on an aircraft without a flight
    controller, fails and says so.
    """
    by_id = {s.aircraft: s for s in summaries}
    checks: list[Check] = []
    for aid, spec in expect.items():
        summary = by_id.get(aid)
        for name, field, kind, unit in _CRITERIA:
            bound = getattr(spec, name)
            if bound is None:
                continue
            shown_bound = f"{'>=' if kind == 'min' else '<='} {bound:g}{unit}"
            if summary is None:
                checks.append(Check(f"{name}[{aid}]", "no flight controller", shown_bound, False))
                continue
            value = float(getattr(summary, field))
            if math.isnan(value):
                checks.append(Check(f"{name}[{aid}]", "not measured", shown_bound, False))
                continue
            ok = value >= bound if kind == "min" else value <= bound
            checks.append(Check(f"{name}[{aid}]", f"{value:.3f}{unit}", shown_bound, ok))
    return checks
