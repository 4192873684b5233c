"""How well each pilot holds its targets: worst errors while a target is steady."""

import math
from dataclasses import dataclass
from typing import Protocol

from harness.geometry import wrap_pi
from harness.world.state import AircraftState


class HeldTargets(Protocol):
    """What a pilot reports of its targets (``harness.pilots.events.PilotTargets`` is one)."""

    @property
    def heading_target_rad(self) -> float:
        """Target heading [rad]."""

    @property
    def altitude_target_m(self) -> float:
        """Target altitude MSL [m]."""

    @property
    def airspeed_target_mps(self) -> float:
        """Target true airspeed [m/s]."""

    @property
    def heading_steady(self) -> bool:
        """True when the heading reference sits on its target."""

    @property
    def altitude_steady(self) -> bool:
        """True when the altitude reference sits on its target."""

    @property
    def airspeed_steady(self) -> bool:
        """True when the airspeed reference sits on its target."""


@dataclass(frozen=True)
class TrackingSummary:
    """Worst hold errors of one aircraft's pilot over a run.

    Errors are measured whenever the pilot's reference for that axis sits on its target,
    after ``settle_s``; NaN when the axis was never steady.

    Attributes
    ----------
    aircraft : str
        Aircraft id.
    max_heading_error_rad : float
        Largest |heading − target| [rad].
    max_altitude_error_m : float
        Largest |altitude − target| [m].
    max_airspeed_error_mps : float
        Largest |airspeed − target| [m/s].
    settle_s : float
        Time from the start before errors count [s].
    """

    aircraft: str
    max_heading_error_rad: float
    max_altitude_error_m: float
    max_airspeed_error_mps: float
    settle_s: float


class TrackingMonitor:
    """Accumulates one aircraft's hold errors.

    Parameters
    ----------
    aircraft : str
        Aircraft id.
    settle_s : float
        Errors before this time [s] are not counted.
    """

    def __init__(self, aircraft: str, settle_s: float) -> None:
        self.aircraft = aircraft
        self.settle_s = settle_s
        self._h = math.nan
        self._a = math.nan
        self._v = math.nan

    def update(self, s: AircraftState, t: HeldTargets) -> None:
        """Add one sample."""
        if s.t_s < self.settle_s:
            return
        if t.heading_steady:
            e = abs(wrap_pi(t.heading_target_rad - s.heading_rad))
            self._h = e if math.isnan(self._h) else max(self._h, e)
        if t.altitude_steady:
            e = abs(t.altitude_target_m - s.alt_msl_m)
            self._a = e if math.isnan(self._a) else max(self._a, e)
        if t.airspeed_steady:
            e = abs(t.airspeed_target_mps - s.airspeed_mps)
            self._v = e if math.isnan(self._v) else max(self._v, e)

    def summary(self) -> TrackingSummary:
        """The worst errors so far."""
        return TrackingSummary(self.aircraft, self._h, self._a, self._v, self.settle_s)
