"""What a run gives back: its result when it ends (:class:`RunResult`) and, at each
sense-and-avoid tick of a :class:`harness.run.runner.Flight`, what the ownship is about to
perceive (:class:`SenseTick`)."""

from dataclasses import dataclass, field
from pathlib import Path

from harness.errors import LogError
from harness.metrics.avoidance import PlannerTiming
from harness.metrics.summary import RunSummary
from harness.plan.base import Perception, Plan
from harness.world.state import AircraftState


@dataclass(frozen=True)
class RunResult:
    """What :func:`run_scenario` returns.

    Attributes
    ----------
    summary : RunSummary
        The run's metrics and stop reason.
    log_path : pathlib.Path | None
        The finished MCAP log, if one was written.
    error : BaseException | None
        The exception that stopped the loop, for ``StopReason.ERROR`` and ``INTERRUPTED``.
    planner_timing : dict[str, PlannerTiming]
        Wall-clock cost of each sense-and-avoid pilot's planner, by aircraft id (not in the
        summary: it differs from run to run).
    plans : dict[str, list[Plan]]
        The plans each sense-and-avoid pilot's planner returned, in order, by aircraft id.
    log_error : LogError | None
        Why the log could not be written (a full disk), with ``log_path`` None; the summary
        is the run's all the same.
    """

    summary: RunSummary
    log_path: Path | None
    error: BaseException | None = None
    planner_timing: dict[str, PlannerTiming] = field(default_factory=dict)
    plans: dict[str, list[Plan]] = field(default_factory=dict)
    log_error: LogError | None = None


@dataclass(frozen=True)
class SenseTick:
    """What a :class:`Flight` yields at each sense-and-avoid tick, before the ownship's pilot
    perceives it (so that a caller may decide what the ownship's planner does with it).

    Attributes
    ----------
    t_s : float
        Simulation time [s].
    ownship : str
        The ownship's id.
    states : dict[str, AircraftState]
        Every aircraft's true state, by id: for metrics and rewards, never for a planner.
    perception : Perception
        What the ownship's station perceives (tracks and predicted conflicts), which its pilot
        is handed next.
    """

    t_s: float
    ownship: str
    states: dict[str, AircraftState]
    perception: Perception
