"""The headless run: the one place where the loop's step order is written.

Each FDM step, in this order:

1. at the sense-and-avoid rate: the traffic feed sends the intruders' ADS-B reports, the
   station tracks them and predicts conflicts, and the ownship's pilot perceives the result
   (the records of any plans its planner made are logged on ``/planner``);
2. at the pilot rate (and, in a scenario with runways, at the FDM step a contact point first
   touches the ground): read every aircraft's true state; update the separation and tracking
   monitors; check for touchdown, ground contact and divergence; scripted pilots get the true
   states for their triggers; each pilot computes its controls from its own state;
3. at the log rate: record states, controls, pilot targets, frame transforms;
4. step every JSBSim FDM once (lock step).

A run that is interrupted (Ctrl-C), crashes inside the loop, or whose aircraft hits the
ground or diverges still finishes its log, with a summary saying why and when it stopped.
With runways, the first touchdown ends the run as landed or crashed (``TouchdownMonitor``).
"""

from collections.abc import Callable, Generator, Mapping
from pathlib import Path
from typing import TYPE_CHECKING

import harness
from harness.errors import LogError
from harness.link.ownship import CollisionAction
from harness.metrics.avoidance import PlannerTiming, avoidance_summaries
from harness.metrics.control import control_summaries
from harness.metrics.goal import GoalMonitor
from harness.metrics.landing import LandingRecord, Outcome, TouchdownMonitor
from harness.metrics.path_tracking import path_tracking_summaries
from harness.metrics.route import RouteMonitor
from harness.metrics.separation import SeparationMonitor
from harness.metrics.summary import RunSummary, StopReason
from harness.metrics.timed_tracking import timed_tracking_summaries
from harness.metrics.tracking import TrackingMonitor
from harness.pilots.base import Pilot, PlanRecordingPilot, TruthFedPilot
from harness.pilots.events import PilotTargets
from harness.pilots.registry import build_pilot
from harness.pilots.sense_avoid import SenseAvoidPilot
from harness.randomness import RandomStreams
from harness.record import channels as ch
from harness.run.flight_watch import check_flight, touchdown_record
from harness.run.loop_log import (
    finish_log,
    log_events,
    log_plan_records,
    log_targets,
    start_log,
)
from harness.run.nmac import nmac_volume
from harness.run.results import RunResult, SenseTick
from harness.run.signals import StopFlag
from harness.scenario.model import Role, Scenario
from harness.sense.loop import SensingLoop
from harness.world.aircraft import ControlCommand
from harness.world.state import AircraftState
from harness.world.world import World

if TYPE_CHECKING:
    from harness.record.live import LiveServer

ProgressFn = Callable[[float], None]
# Below a watch height an aircraft's ground contact is checked every FDM step: the height it
# could lose between two pilot ticks at this sink rate, and at least this floor.
CONTACT_WATCH_SINK_MPS = 150.0  # [m/s] faster than anything here sinks
CONTACT_WATCH_M = 50.0  # [m]


class Flight:
    """One run, built and ready to fly: :meth:`ticks` flies it, yielding at each
    sense-and-avoid tick, and returns its :class:`RunResult` (:func:`run_scenario` flies a
    flight through without stopping).

    Parameters are those of :func:`run_scenario`.

    Attributes
    ----------
    world : World
        The aircraft and their FDMs.
    pilots : dict[str, Pilot]
        Every aircraft's pilot, by id.
    sensing : SensingLoop | None
        The link, station and detection, None in a scenario without a link.

    Raises
    ------
    ModelError, TrimError
        While building; nothing is left on disk then.
    """

    def __init__(
        self,
        scenario: Scenario,
        scenario_text: str,
        log_path: Path | None,
        progress: ProgressFn | None = None,
        stop: StopFlag | None = None,
        pace: ProgressFn | None = None,
        live: "LiveServer | None" = None,
    ) -> None:
        self.scenario = scenario
        self._args = (scenario_text, log_path, progress, stop, pace, live)
        self.world = world = World(scenario)
        start = world.states()
        streams = RandomStreams(scenario.seed)
        self.pilots = {
            spec.id: build_pilot(
                spec,
                world.aircraft[spec.id],
                start[spec.id],
                world.frame,
                streams.pilot(spec.id),
                world.runways,
            )
            for spec in scenario.aircraft
        }
        self.sensing = SensingLoop.build(scenario, world.frame, streams) if scenario.link else None

    def ticks(self) -> Generator[SenseTick, None, RunResult]:
        """Fly the run to its end, yielding at each sense-and-avoid tick; returns the result
        (``StopIteration.value``). The link is closed when the generator ends or is closed.

        Raises
        ------
        LogError
            The log could not be started; nothing is left on disk then.
        """
        text, log_path, progress, stop, pace, live = self._args
        try:
            return (
                yield from _fly(
                    self.scenario, text, log_path, progress, self.world, self.pilots,
                    self.sensing, stop, pace, live,
                )
            )  # fmt: skip
        finally:
            self.close()

    def close(self) -> None:
        """Close the link's sockets (idempotent)."""
        if self.sensing is not None:
            self.sensing.close()


def run_scenario(
    scenario: Scenario,
    scenario_text: str,
    log_path: Path | None,
    progress: ProgressFn | None = None,
    stop: StopFlag | None = None,
    pace: ProgressFn | None = None,
    live: "LiveServer | None" = None,
) -> RunResult:
    """Fly a scenario to its end and write its log.

    Parameters
    ----------
    scenario : Scenario
        The validated scenario (with the run's seed already applied).
    scenario_text : str
        The scenario file's text, recorded in the log's metadata.
    log_path : pathlib.Path | None
        Where to write the MCAP log; None writes none.
    progress : callable, optional
        Called with the simulation time [s] about once per simulated second.
    stop : StopFlag, optional
        Read once a step; when a stop signal has set it the run ends there with
        ``StopReason.INTERRUPTED`` and a finished log (``harness.run.signals``).
    pace : callable, optional
        Called with the simulation time [s] at every log tick, before the step; a pacer
        (:func:`wall_clock_pacer`) sleeps there to hold the run to the wall clock.
    live : LiveServer, optional
        A Foxglove WebSocket server the log's channels and messages are sent to as they are
        written (``harness.record.live``; needs a ``log_path``).

    Raises
    ------
    ModelError, TrimError, LogError
        Before the loop starts; nothing is left on disk then.
    """
    flight = Flight(scenario, scenario_text, log_path, progress, stop, pace, live)
    ticks = flight.ticks()
    try:
        while True:
            next(ticks)
    except StopIteration as done:
        result: RunResult = done.value
        return result
    finally:
        flight.close()


def _fly(
    scenario: Scenario,
    scenario_text: str,
    log_path: Path | None,
    progress: ProgressFn | None,
    world: World,
    pilots: dict[str, Pilot],
    sensing: SensingLoop | None,
    stop: StopFlag | None,
    pace: ProgressFn | None,
    live: "LiveServer | None" = None,
) -> Generator[SenseTick, None, RunResult]:
    ids = list(world.aircraft)
    ownship = next((a.id for a in scenario.aircraft if a.role == Role.OWNSHIP), None)
    nmac = nmac_volume(scenario, world)
    separation = SeparationMonitor(ids, ownship, scenario.detect.d_safe_m, nmac)
    tracking_spec = scenario.expect.tracking if scenario.expect else {}
    tracking = {
        i: TrackingMonitor(i, tracking_spec[i].settle_s if i in tracking_spec else 5.0) for i in ids
    }
    first = world.states()
    routes = []
    if ownship is not None:
        # The pilot's waypoints as flown, when it has them; else the line it starts on.
        route_track = getattr(pilots.get(ownship), "route_track", None)
        track = route_track() if callable(route_track) else None
        routes.append(RouteMonitor(ownship, first[ownship], track))
    goal = scenario.expect.goal if scenario.expect else None
    goals = [GoalMonitor(goal.aircraft, goal.position_enu_m, goal.within_m)] if goal else []
    touchdown = TouchdownMonitor(world.runways, scenario.runways) if scenario.runways else None
    landing: LandingRecord | None = None
    with_reference = [aid for aid, p in pilots.items() if p.reference() is not None]
    log = None
    if log_path:
        from harness.record.writer import LogWriter  # mcap and foxglove: only with a log

        log = LogWriter(log_path, ids, f"harness {harness.__version__}", with_reference, live)
    # Pilots whose planners keep a record of each plan, logged on /planner.
    recorders = [
        p for p in pilots.values() if isinstance(p, PlanRecordingPilot) and p.records_plans()
    ]
    try:
        if log is not None:
            start_log(log, scenario, scenario_text, ids, sensing)
            if recorders:
                log.register_json(ch.PLANNER_TOPIC, ch.PLANNER_SCHEMA)
    except BaseException:
        # Nothing was simulated: leave no log behind.
        if log is not None:
            log.discard()
        raise

    clock = world.clock
    n_steps = round(scenario.duration_s * clock.fdm_hz)
    pilot_every = clock.every(scenario.rates.pilot_hz)
    log_every = clock.every(scenario.rates.log_hz)
    sense_every = clock.every(scenario.detect.rate_hz)
    progress_every = max(1, round(clock.fdm_hz))
    reason, detail = StopReason.COMPLETED, "reached the scenario duration"
    error: BaseException | None = None
    commands: dict[str, ControlCommand] = {}
    states: dict[str, AircraftState] = world.states()
    n_events = 0
    events = _EventBus(pilots)
    held: dict[str, PilotTargets] = {}  # each pilot's targets at its last tick (step held_k)
    held_k = -1
    # Decided once: a protocol isinstance check is too slow for every pilot tick.
    truth_fed = {aid: p for aid, p in pilots.items() if isinstance(p, TruthFedPilot)}
    near_ground = list(world.aircraft.values())
    watch_m = max(CONTACT_WATCH_M, CONTACT_WATCH_SINK_MPS * pilot_every * clock.dt_s)
    k = 0
    # What the ownship is doing about its threats, for the ground station (its pilot says).
    own_action = getattr(pilots[sensing.ownship], "collision_action", None) if sensing else None
    # The loop visits only the steps at which something happens: a tick (pilot, log, sense),
    # the progress report, the last step; between two, the world flies on its own
    # (World.step_many). With runways every step is visited: a touchdown is judged the step
    # it happens. A stop asked for (a signal) is seen at the next step visited.
    periods = [pilot_every, log_every]
    if sensing is not None:
        periods.append(sense_every)
    if progress is not None:
        periods.append(progress_every)
    try:
        while True:
            pilot_tick = k % pilot_every == 0
            log_tick = k % log_every == 0
            sense_tick = sensing is not None and k % sense_every == 0
            last = k == n_steps
            if stop is not None and stop.signum is not None:
                reason, detail, last = StopReason.INTERRUPTED, f"stopped by {stop.name}", True
            # With runways, a touchdown is judged at the very step it happens; only aircraft
            # near the ground (as of the last pilot tick) can touch it before the next one.
            touched = touchdown is not None and any(
                c.gear or c.structure for c in (a.contact() for a in near_ground)
            )
            pilot_tick = pilot_tick or touched
            if pilot_tick or log_tick or sense_tick or last:
                states = world.states()
            # A state that has diverged (or left the sky) is never sensed: the pilot tick of
            # this step or the next ends the run, and a planner fed a state of 10¹⁹ m/s fails.
            # The check is made once a step: its sense and pilot ticks see the same states and
            # the same ground (nothing flies between them).
            sensed = sensing is not None and sense_tick and not last
            ended = check_flight(world, states) if sensed else None
            if sensing is not None and sensed and ended is None:
                action = own_action() if own_action is not None else CollisionAction.REPORT
                sent, station_tick = sensing.tick(states[ids[0]].t_s, states, action)
                if log is not None:
                    sensing.record(log, sent, station_tick)
                own = sensing.ownship
                perception = sensing.perception(station_tick)
                yield SenseTick(states[own].t_s, own, states, perception)
                pilots[own].perceive(states[own], perception)
                if log is not None:
                    log_plan_records(log, recorders)
            if pilot_tick or last:
                if touchdown is not None:
                    near_ground = [a for a in world.aircraft.values() if a.height_agl_m() < watch_m]
                if touched:
                    ended = None
                elif not sensed:
                    ended = check_flight(world, states)
                # A diverged state is no aircraft's: it ends the run, and no metric sees it.
                if ended is None or ended[0] != StopReason.DIVERGED:
                    separation.update(states)
                    for route in routes:
                        route.update(states[route.aircraft])
                    for g in goals:
                        g.update(states[g.aircraft])
                if touched and touchdown is not None:
                    landing = touchdown_record(world, states, touchdown)
                    reason = (
                        StopReason.LANDED
                        if landing.outcome == Outcome.LANDED
                        else StopReason.CRASHED
                    )
                    detail = f"aircraft {landing.aircraft!r}: {landing.detail}"
                    last = True
                if ended is not None:
                    reason, detail = ended
                    last = True
                if not last:
                    if truth_fed:
                        truth = pilot_truth(states)
                        for fed in truth_fed.values():
                            fed.see_truth(truth)
                    for aid, pilot in pilots.items():
                        commands[aid] = cmd = pilot.update(states[aid])
                        world.aircraft[aid].command(cmd)
                        held[aid] = targets = pilot.targets()
                        tracking[aid].update(states[aid], targets)
                    held_k = k
                    if events.broadcast():
                        held_k = -1  # an event observed may have moved a pilot's targets
            if log is not None and (log_tick or last):
                t = states[ids[0]].t_s
                for aid in ids:
                    # The targets of this step's pilot tick, unless an event came after it.
                    logged = log_targets(pilots[aid], held.get(aid) if held_k == k else None)
                    log.aircraft(aid, states[aid], commands.get(aid), logged)
                    reference = pilots[aid].reference()
                    if reference is not None:
                        log.json(ch.reference_topic(aid), t, {"t_s": t, **reference})
                log.transforms(t, states)
                n_events = log_events(log, pilots, n_events)
            if last:
                break
            if progress is not None and k % progress_every == 0:
                progress(k * clock.dt_s)
            if pace is not None and log_tick:
                pace(k * clock.dt_s)
            after = (
                k + 1
                if touchdown is not None
                else min(n_steps, *((k // p + 1) * p for p in periods))
            )
            world.step_many(after - k)
            k = after
    except KeyboardInterrupt as exc:
        reason, detail, error = StopReason.INTERRUPTED, "interrupted by the user", exc
    except GeneratorExit:  # Flight.ticks() closed before the end: finish the log all the same
        reason, detail = StopReason.INTERRUPTED, "closed by its caller"
    except Exception as exc:  # the log must still be finished; the caller reports the error
        reason, detail, error = StopReason.ERROR, f"{type(exc).__name__}: {exc}", exc
    t_end = next(iter(world.aircraft.values())).sim_time_s()
    if reason != StopReason.COMPLETED and reason != StopReason.ERROR:
        detail = f"{detail} at t = {t_end:.2f} s"
    elif reason == StopReason.ERROR:
        detail = f"{detail} (at t = {t_end:.2f} s)"
    summary = RunSummary(
        scenario=scenario.name,
        seed=scenario.seed,
        duration_s=scenario.duration_s,
        t_end_s=round(t_end, 6),
        stop_reason=reason,
        stop_detail=detail,
        pairs=separation.summaries(),
        nmac_definition=separation.nmac,
        tracking=[m.summary() for m in tracking.values()],
        route=[r.summary() for r in routes],
        link=sensing.monitor.link_summary(sensing.station.counts) if sensing else None,
        detection=sensing.monitor.summaries(separation.summaries()) if sensing else [],
        control=control_summaries(pilots.values()),
        avoidance=avoidance_summaries(pilots.values()),
        landing=landing,
        path_tracking=path_tracking_summaries(pilots.values()),
        path_tracking_strict=timed_tracking_summaries(pilots.values()),
        goals=[g.summary() for g in goals],
    )
    path = None
    log_error: LogError | None = None
    if log is not None:
        try:
            path = finish_log(log, pilots, n_events, landing, t_end, summary)
        except LogError as exc:
            log_error = exc
    timing = {
        aid: pt
        for aid, p in pilots.items()
        if isinstance(pt := getattr(p, "planner_timing", None), PlannerTiming)
    }
    plans = {aid: list(p.plans) for aid, p in pilots.items() if isinstance(p, SenseAvoidPilot)}
    return RunResult(summary, path, error, timing, plans, log_error)


def pilot_truth(states: dict[str, AircraftState]) -> Mapping[str, AircraftState]:
    """The true states handed to scripted pilots (:class:`TruthFedPilot`) for their
    triggers; no other pilot receives them."""
    return states


class _EventBus:
    """Hands every pilot the events the others reported since the last tick."""

    def __init__(self, pilots: dict[str, Pilot]) -> None:
        self._pilots = pilots
        self._seen = {aid: 0 for aid in pilots}

    def broadcast(self) -> bool:
        """Deliver the events reported since the last call; True if there were any."""
        fresh = []
        for aid, pilot in self._pilots.items():
            n = len(pilot.events)
            if n != self._seen[aid]:
                fresh.extend(pilot.events[self._seen[aid] :])
                self._seen[aid] = n
        if fresh:
            for pilot in self._pilots.values():
                pilot.observe(fresh)
        return bool(fresh)
