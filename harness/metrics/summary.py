"""A run's summary: why and when it stopped, separation per pair, pilot tracking, control."""

import math
from dataclasses import asdict, dataclass, field
from enum import StrEnum
from typing import Any

from harness.metrics.avoidance import AvoidanceSummary
from harness.metrics.control import ControlSummary
from harness.metrics.detection import DetectionSummary, LinkSummary
from harness.metrics.goal import GoalSummary
from harness.metrics.landing import LandingRecord, Outcome
from harness.metrics.path_tracking import PathTrackingSummary
from harness.metrics.route import RouteSummary
from harness.metrics.separation import MANNED_NMAC, NmacVolume, PairSummary
from harness.metrics.timed_tracking import TimedTrackingSummary
from harness.metrics.tracking import TrackingSummary


class StopReason(StrEnum):
    """Why a run ended."""

    COMPLETED = "completed"
    INTERRUPTED = "interrupted"
    GROUND_CONTACT = "ground_contact"
    LANDED = "landed"
    CRASHED = "crashed"
    DIVERGED = "diverged"
    ERROR = "error"


@dataclass(frozen=True)
class RunSummary:
    """Everything a run measured, as logged on ``/summary``.

    Attributes
    ----------
    scenario : str
        Scenario name.
    seed : int
        The run's seed.
    duration_s : float
        Scenario duration [s].
    t_end_s : float
        Simulation time at which the run ended [s].
    stop_reason : StopReason
        Why it ended.
    stop_detail : str
        Human-readable detail of the stop.
    pairs : list[PairSummary]
        Separation minima per pair.
    tracking : list[TrackingSummary]
        Pilot hold errors per aircraft.
    route : list[RouteSummary]
        Ownship distance from its initial track.
    link : LinkSummary | None
        Link totals, when the scenario has a ``link:`` section.
    detection : list[DetectionSummary]
        Per intruder: alerts against the true closest approach (with a link).
    control : list[ControlSummary]
        Flight-control statistics of the pilots that have a flight controller.
    avoidance : list[AvoidanceSummary]
        Sense-and-avoid manoeuvres of the ownship.
    landing : LandingRecord | None
        The touchdown that ended the run, in a scenario with runways.
    path_tracking : list[PathTrackingSummary]
        The flown track against the smoothed path, for pilots that flew planned paths (the
        lenient reading: the nearest point of each plan's path).
    path_tracking_strict : list[TimedTrackingSummary]
        The same against the timed reference, along and across track, never reset.
    goals : list[GoalSummary]
        The approach to the goal point of ``expect.goal``.
    nmac_definition : NmacVolume
        The NMAC the pairs were judged by (older logs: the manned one).
    """

    scenario: str
    seed: int
    duration_s: float
    t_end_s: float
    stop_reason: StopReason
    stop_detail: str
    pairs: list[PairSummary]
    tracking: list[TrackingSummary]
    route: list[RouteSummary] = field(default_factory=list)
    link: LinkSummary | None = None
    detection: list[DetectionSummary] = field(default_factory=list)
    control: list[ControlSummary] = field(default_factory=list)
    avoidance: list[AvoidanceSummary] = field(default_factory=list)
    landing: LandingRecord | None = None
    path_tracking: list[PathTrackingSummary] = field(default_factory=list)
    path_tracking_strict: list[TimedTrackingSummary] = field(default_factory=list)
    goals: list[GoalSummary] = field(default_factory=list)
    nmac_definition: NmacVolume = MANNED_NMAC

    def to_json(self) -> dict[str, Any]:
        """A JSON-ready dict (NaN becomes null)."""
        return _nan_to_none(asdict(self))

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> "RunSummary":
        """Rebuild from :meth:`to_json` output."""
        pairs = [
            PairSummary(
                **{
                    **p,
                    "cpa_a_enu_m": tuple(p["cpa_a_enu_m"]),
                    "cpa_b_enu_m": tuple(p["cpa_b_enu_m"]),
                }
            )
            for p in d["pairs"]
        ]
        tracking = [
            TrackingSummary(
                aircraft=t["aircraft"],
                max_heading_error_rad=_nan(t["max_heading_error_rad"]),
                max_altitude_error_m=_nan(t["max_altitude_error_m"]),
                max_airspeed_error_mps=_nan(t["max_airspeed_error_mps"]),
                settle_s=float(t["settle_s"]),
            )
            for t in d["tracking"]
        ]
        return cls(
            scenario=d["scenario"],
            seed=int(d["seed"]),
            duration_s=float(d["duration_s"]),
            t_end_s=float(d["t_end_s"]),
            stop_reason=StopReason(d["stop_reason"]),
            stop_detail=d["stop_detail"],
            pairs=pairs,
            tracking=tracking,
            route=[RouteSummary(**r) for r in d.get("route", [])],
            link=LinkSummary(**d["link"]) if d.get("link") else None,
            detection=[DetectionSummary(**x) for x in d.get("detection", [])],
            control=[ControlSummary.from_json(c) for c in d.get("control", [])],
            avoidance=[AvoidanceSummary.from_json(a) for a in d.get("avoidance", [])],
            landing=_landing(d.get("landing")),
            path_tracking=[_path_tracking(x) for x in d.get("path_tracking", [])],
            path_tracking_strict=[_timed(x) for x in d.get("path_tracking_strict", [])],
            goals=[
                GoalSummary(
                    **{**g, "goal_enu_m": tuple(g["goal_enu_m"]), "t_min_s": _nan(g["t_min_s"])}
                )
                for g in d.get("goals", [])
            ],
            nmac_definition=NmacVolume(**d["nmac_definition"])
            if d.get("nmac_definition")
            else MANNED_NMAC,
        )


def _path_tracking(d: dict[str, Any]) -> PathTrackingSummary:
    nums = {k: _nan(v) for k, v in d.items() if k not in ("aircraft", "samples")}
    return PathTrackingSummary(aircraft=d["aircraft"], samples=int(d["samples"]), **nums)


def _timed(d: dict[str, Any]) -> TimedTrackingSummary:
    nums = {k: _nan(v) for k, v in d.items() if k not in ("xy", "plans")}
    return TimedTrackingSummary(xy=_path_tracking(d["xy"]), plans=int(d["plans"]), **nums)


def _landing(d: dict[str, Any] | None) -> LandingRecord | None:
    if not d:
        return None
    nums = ("t_s", "sink_rate_mps", "aim_point_distance_m", "centreline_offset_m")
    more = ("bank_deg", "pitch_deg", "ground_speed_mps")
    return LandingRecord(
        aircraft=d["aircraft"],
        runway=d["runway"],
        **{k: _nan(d[k]) for k in (*nums, *more)},
        outcome=Outcome(d["outcome"]),
        detail=d["detail"],
        threshold_distance_m=_nan(d.get("threshold_distance_m")),
    )


def _nan(x: float | None) -> float:
    return math.nan if x is None else float(x)


def _nan_to_none(x: Any) -> Any:
    if isinstance(x, float):
        return None if math.isnan(x) else round(x, 6)
    if isinstance(x, dict):
        return {k: _nan_to_none(v) for k, v in x.items()}
    if isinstance(x, list | tuple):
        return [_nan_to_none(v) for v in x]
    if isinstance(x, StrEnum):
        return str(x)
    return x
