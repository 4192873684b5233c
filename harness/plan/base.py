"""What a planner is given, what it returns, and what it may ask of the pilot that flies it.

A planner sees the ownship's own navigation state and the :class:`Perception` (tracks and
predicted conflicts, never intruder truth) and answers with a :class:`Plan` whose target is
one of three kinds — a :class:`HeadingTarget`, an :class:`AltitudeProfile` or a
:class:`PathTarget` — which the pilot's plan follower (``harness.pilots.follower``) smooths
with the flatness formulas and flies, or a :class:`GoAround` of the approach being flown.
Planners are built by name (``harness.plan.registry``).
"""

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Protocol, runtime_checkable

import numpy as np

from harness.detect.conflicts import ConflictSet
from harness.plan.route import FlightRoute
from harness.tracks.track import Track
from harness.world.frames import EnuFrame
from harness.world.limits import AircraftLimits
from harness.world.runway import Runway
from harness.world.state import AircraftState


@dataclass(frozen=True)
class Perception:
    """What the sense-and-avoid side knows of the traffic at one instant.

    Attributes
    ----------
    t_s : float
        Time [s].
    tracks : tuple[Track, ...]
        Perceived intruders.
    conflicts : ConflictSet
        Predicted conflicts among them (the thesis's Col set).
    d_safe_m : float
        The separation the conflicts are judged against [m].
    """

    t_s: float
    tracks: tuple[Track, ...]
    conflicts: ConflictSet
    d_safe_m: float


@dataclass(frozen=True)
class HeadingTarget:
    """Fly a heading (plan kind a).

    Attributes
    ----------
    heading_rad : float
        Commanded heading, clockwise from north [rad].
    heading_rate_radps : float
        Largest heading rate to reach it with [rad/s] (the smoother's bound, eq. 37).
    """

    heading_rad: float
    heading_rate_radps: float


@dataclass(frozen=True)
class AltitudeProfile:
    """Fly an altitude profile (plan kind b): piecewise linear between knots, MSL.

    Attributes
    ----------
    knots : tuple[tuple[float, float], ...]
        (time [s], altitude MSL [m]) in time order; the altitude is held after the last.
        The follower starts the profile from the present reference, so the first knot's
        time should not lie in the past.
    """

    knots: tuple[tuple[float, float], ...]

    def __post_init__(self) -> None:
        if not self.knots:
            raise ValueError("an altitude profile needs at least one knot")
        times = [t for t, _ in self.knots]
        if times != sorted(times):
            raise ValueError(f"altitude profile times must not decrease, got {times}")

    @classmethod
    def flight_path(
        cls, t_s: float, altitude_m: float, gamma_rad: float, speed_mps: float, to_m: float
    ) -> "AltitudeProfile":
        """A constant flight-path angle γ [rad] at a speed [m/s] from ``altitude_m`` at
        ``t_s`` until the altitude ``to_m`` [m] (a climb or a descent)."""
        rate = speed_mps * float(np.sin(gamma_rad))
        if (to_m - altitude_m) * rate <= 0.0:
            raise ValueError(
                f"a flight-path angle of {np.degrees(gamma_rad):.2f}° never reaches "
                f"{to_m:.1f} m from {altitude_m:.1f} m"
            )
        return cls(((t_s, altitude_m), (t_s + (to_m - altitude_m) / rate, to_m)))


@dataclass(frozen=True)
class PathTarget:
    """Fly a path of waypoints (plan kind c), 2-D or 3-D, optionally timed.

    Attributes
    ----------
    waypoints_enu_m : numpy.ndarray
        Waypoints in the scenario's ENU frame, shape (K, 2) (east, north; the altitude is
        kept) or (K, 3) (with the height above the origin) [m].
    times_s : numpy.ndarray | None
        When each waypoint should be reached, shape (K,) [s]; None flies the path at the
        present ground speed. Times pace the altitude profile of a 3-D path.
    altitudes_msl_m : numpy.ndarray | None
        Altitude MSL of each waypoint, shape (K,) [m], for (K, 2) waypoints: the altitudes
        the follower flies, as a planner that plans in altitude writes them (ENU "up" falls
        away from the altitude with the distance from the origin, ≈ 45 m at 24 km). None:
        the heights of (K, 3) waypoints, or the altitude kept.
    """

    waypoints_enu_m: np.ndarray
    times_s: np.ndarray | None = None
    altitudes_msl_m: np.ndarray | None = None

    def __post_init__(self) -> None:
        wp = np.asarray(self.waypoints_enu_m, dtype=float)
        if wp.ndim != 2 or wp.shape[1] not in (2, 3) or wp.shape[0] < 1:
            raise ValueError(f"waypoints must have shape (K, 2) or (K, 3), got {wp.shape}")
        if self.times_s is not None and np.shape(self.times_s) != (wp.shape[0],):
            raise ValueError(
                f"times_s must have shape ({wp.shape[0]},), got {np.shape(self.times_s)}"
            )
        if self.altitudes_msl_m is not None and (
            wp.shape[1] != 2 or np.shape(self.altitudes_msl_m) != (wp.shape[0],)
        ):
            raise ValueError(
                f"altitudes_msl_m needs (K, 2) waypoints and shape (K,); got waypoints "
                f"{wp.shape} and altitudes {np.shape(self.altitudes_msl_m)}"
            )


@dataclass(frozen=True)
class GoAround:
    """Abandon the approach in progress (a planner's choice on a landing): climb to the
    pattern altitude, fly the circuit and approach again (``harness.pilots.approach``).

    Attributes
    ----------
    reason : str
        Why, for the log.
    """

    reason: str


@dataclass(frozen=True)
class Rejoin:
    """The avoidance is over: fly the landing references again (the approach guidance a
    plan took over from, or the scenario's schedules), joined smoothly from the present
    references.

    Attributes
    ----------
    reason : str
        Why, for the log.
    """

    reason: str


PlanTarget = HeadingTarget | AltitudeProfile | PathTarget | GoAround | Rejoin
"""The kinds of plan a follower flies: three kinds of reference, and the go-around."""


@dataclass(frozen=True)
class Plan:
    """A planner's output: what the ownship should now fly.

    Attributes
    ----------
    t_s : float
        When it was made [s].
    phase : str
        The planner's phase this plan begins (one of the planner's ``phases``); logged as
        the ``/events`` kind.
    target : PlanTarget
        What to fly; the axes a target does not name keep their present reference.
    airspeed_mps : float | None
        Commanded airspeed [m/s], None to keep the present one.
    note : str
        Why, for the log.
    revises : bool
        True when the plan only corrects the one in force towards the same goal (a return's
        intercept course re-aimed as the cross-track distance shrinks), not a new decision:
        it is flown and logged like any plan, and counted apart from the decisions
        (``AvoidanceSummary.revisions``), so that a count of plan changes counts decisions.
    """

    t_s: float
    phase: str
    target: PlanTarget
    airspeed_mps: float | None = None
    note: str = ""
    revises: bool = False


CourseProfile = Callable[[np.ndarray], np.ndarray]
"""Course over ground [rad] at times [s] (vectorised)."""


class ManoeuvrePredictor(Protocol):
    """What a planner may ask of the pilot that will fly its plans: the course it would fly
    after a further heading change (handed to the planner when it is built)."""

    def predict_course(
        self, own: AircraftState, change_rad: float, rate_radps: float
    ) -> CourseProfile:
        """The course [rad] after a further heading change of ``change_rad`` [rad] from the
        present heading target, at most ``rate_radps`` [rad/s]."""
        ...


class Planner(Protocol):
    """A collision-avoidance planner.

    ``update`` is called at every sense-and-avoid tick with the ownship's own navigation
    state and the perception (never intruder truth); it returns a new plan when the plan
    changes and None otherwise.

    Attributes
    ----------
    name : str
        Its registry name (e.g. ``dgg``).
    phases : tuple[str, ...]
        Its phase names, the idle one first; logged on ``/events`` and shown by the replay.
    phase : str
        The present phase.

    **The hand-back.** When the pilot flies waypoints (``PlannerContext.route``), a planner
    hands the ownship back to them by returning to its idle phase, ``phases[0]`` (or to one
    of the optional ``holding_phases``, the phases that only hold the route): the pilot then
    flies its waypoints again from the leg reached, and plans made in those phases are not
    flown while it does. A planner with the optional :class:`HandsBack` method hears of it.
    """

    name: str
    phases: tuple[str, ...]
    phase: str

    def update(self, own: AircraftState, perception: Perception) -> Plan | None:
        """A new plan, or None to keep the current one."""
        ...

    def summary(self) -> dict[str, float | None]:
        """Its own figures for the run summary (SI or named with their unit)."""
        ...


@runtime_checkable
class HandsBack(Protocol):
    """A planner told when the pilot takes its waypoints back (optional beside
    :class:`Planner`): the next avoidance fixes its route afresh, from the leg active then."""

    def hand_back(self, own: AircraftState) -> None:
        """The pilot flies its waypoints again from now."""
        ...


PlanRecordMessage = dict[str, Any]
"""One plan's record as a JSON-able object: ``t_s`` [s] and the planner's own fields (SI,
named with their unit), logged on ``/planner`` (docs/log-format.md)."""


@runtime_checkable
class RecordingPlanner(Protocol):
    """A planner that offers a record of each plan it makes, for the log and the figures.

    Optional beside :class:`Planner`: the sense-and-avoid pilot asks for the records after
    each ``update`` when its planner has this method; a planner without it logs nothing on
    ``/planner``. The pilot adds ``aircraft`` and ``planner`` (the registry name) to each.
    """

    def drain_records(self) -> list[PlanRecordMessage]:
        """The records of the plans made since the last call, oldest first, each with
        ``t_s`` [s]; the planner's fields must be JSON-able (numbers, strings, lists,
        dicts, None), never arrays."""
        ...


@dataclass(frozen=True)
class PlannerContext:
    """What a planner is built with, besides its own section.

    Attributes
    ----------
    aircraft_id : str
        The ownship.
    start : AircraftState
        The ownship's state at the start.
    max_heading_rate_radps : float
        Largest heading rate of its manoeuvres [rad/s].
    predictor : ManoeuvrePredictor
        The pilot's prediction of the course it would fly.
    approach : Runway | None
        The runway the pilot flies an approach to, None without one.
    rng : numpy.random.Generator | None
        The planner's own random stream, derived from the run's seed (None: a planner that
        needs one draws from a fresh unseeded generator).
    reference_climb : Callable[[float], float] | None
        The climb rate [m/s] the pilot's landing references fly at a time [s] (its
        schedules), None when it has none.
    frame : EnuFrame | None
        The scenario's ENU frame, for a planner that plans in altitude (None: ENU heights
        are taken for altitudes).
    limits : AircraftLimits | None
        The envelope the plan follower flies within (``aircraft/<model>/limits.yaml``, its
        roll and roll-rate limits scaled by the pilot's ``path_limit_fraction``): the bank
        limit sets the turn radius at a speed, the pitch limits the steepest climb and
        descent. None: a planner falls back on its own defaults.
    route : FlightRoute | None
        The pilot's waypoint route, shared with the pilot (which keeps its active leg): an
        avoidance leaves and returns to the active leg
        (:func:`harness.plan.route.route_of`). None: the pilot flies no waypoints, and an
        avoidance returns to the track flown when it began.
    """

    aircraft_id: str
    start: AircraftState
    max_heading_rate_radps: float
    predictor: ManoeuvrePredictor
    approach: Runway | None = None
    rng: np.random.Generator | None = None
    reference_climb: Callable[[float], float] | None = None
    frame: EnuFrame | None = None
    limits: AircraftLimits | None = None
    route: FlightRoute | None = None
