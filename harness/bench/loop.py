"""What ``harness bench`` measures of a run: bare JSBSim, the harness's loop, per-run start-up.

The bare baseline is fair to JSBSim: it steps the same aircraft, trimmed the same way, for
the same number of FDM steps, and interleaves the same property traffic as the harness's
loop (:mod:`harness.run.runner`) — every state property :class:`~harness.world.aircraft.Aircraft`
reads, at every pilot, log and sense tick; the ground-contact reads of each pilot tick (and
of every step near a runway); the four control writes of each pilot tick — so JSBSim's
property tree and caches are exercised as in a real run. What remains between the two is the
harness's own work: pilots, sensing, metrics, the log.

The harness's loop time is a run's wall time less that of the same run with zero duration
(model load, trim, pilots, sensing and the log opened and closed, no steps), so start-up is
reported on its own and not folded into the real-time factor.
"""

import os
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass
from functools import partial
from pathlib import Path

from harness.run.runner import Flight, run_scenario
from harness.scenario.model import Scenario
from harness.world.aircraft import _STATE_PROPS, ControlCommand
from harness.world.models import new_fdm, resolve_model
from harness.world.world import World

# What a campaign worker imports before its first run (harness.campaign.task's imports and
# the runner it calls); paid once per worker process.
RUN_IMPORTS = "import harness.campaign.task, harness.run.runner"
STARTUP_REPEATS = 5  # best of this many warm starts


@dataclass(frozen=True)
class LoopTiming:
    """Wall time of a loop over a scenario.

    Attributes
    ----------
    wall_s : float
        Wall time of the stepping loop [s] (start-up excluded).
    sim_s : float
        Simulated time [s].
    aircraft_steps : int
        FDM steps times aircraft.
    """

    wall_s: float
    sim_s: float
    aircraft_steps: int

    @property
    def real_time_factor(self) -> float:
        """Simulated seconds per wall-clock second."""
        return self.sim_s / self.wall_s

    @property
    def us_per_aircraft_step(self) -> float:
        """Wall time per FDM step of one aircraft [µs]."""
        return 1e6 * self.wall_s / max(1, self.aircraft_steps)


@dataclass(frozen=True)
class StartupTiming:
    """Per-run start-up costs [s].

    Attributes
    ----------
    imports_s : float
        Importing the run's modules in a fresh interpreter (once per process: a campaign
        worker pays it once, not per encounter).
    interpreter_s : float
        Starting the fresh interpreter itself, before any harness import.
    model_load_s : float
        Loading every aircraft's JSBSim model (all aircraft of the scenario).
    trim_s : float
        Trimming every aircraft at its initial condition, with the property lookups.
    run_setup_s : float
        A zero-duration run: the world (load and trim), pilots, sensing, the log closed.
    parse_s : float
        Validating the scenario text (a campaign task parses its encounter each run).
    """

    imports_s: float
    interpreter_s: float
    model_load_s: float
    trim_s: float
    run_setup_s: float
    parse_s: float

    @property
    def campaign_task_s(self) -> float:
        """What a campaign task pays before its first step: parse and run set-up [s] (the
        parse only for the first method and seed of an encounter on a worker)."""
        return self.parse_s + self.run_setup_s


def bare_stepping(scenario: Scenario) -> LoopTiming:
    """JSBSim stepping with the harness's property traffic and nothing else.

    Parameters
    ----------
    scenario : Scenario
        The scenario; its aircraft are trimmed as for a run and fly fixed trimmed controls.
    """
    world = World(scenario)
    clock = world.clock
    n_steps = round(scenario.duration_s * clock.fdm_hz)
    pilot_every = clock.every(scenario.rates.pilot_hz)
    log_every = clock.every(scenario.rates.log_hz)
    sense_every = clock.every(scenario.detect.rate_hz) if scenario.link else 0
    aircraft = list(world.aircraft.values())
    getters: list[Callable[[], float]] = []
    for a in aircraft:
        manager = a.fdm.get_property_manager()
        paths = [*_STATE_PROPS, *(f"fcs/throttle-pos-norm[{i}]" for i in range(a.n_engines))]
        for p in paths:
            node = manager.get_node(p, False)
            if node is None:  # Aircraft() has already refused a model without it
                raise RuntimeError(f"no property {p!r}")
            getters.append(node.get_double_value)
    trimmed = [ControlCommand(0.0, 0.0, 0.0, a.trim.throttle_norm) for a in aircraft]
    pairs = list(zip(aircraft, trimmed, strict=True))
    fdms = [a.fdm for a in aircraft]
    runways = bool(scenario.runways)
    sink = 0.0
    t0 = time.perf_counter()
    for k in range(n_steps):
        pilot_tick = k % pilot_every == 0
        if runways:
            for a in aircraft:
                a.contact()
        if pilot_tick or k % log_every == 0 or (sense_every and k % sense_every == 0):
            for get in getters:
                sink += get()
        if pilot_tick:
            for a, cmd in pairs:
                a.on_ground()
                a.command(cmd)
        for fdm in fdms:
            fdm.run()
    wall = time.perf_counter() - t0
    if sink != sink:  # a NaN state: the values were read, and JSBSim diverged
        raise RuntimeError("bare stepping diverged")
    return LoopTiming(wall, scenario.duration_s, n_steps * len(aircraft))


def bare_run_only(scenario: Scenario) -> LoopTiming:
    """``FGFDMExec.run()`` alone: the same trimmed aircraft stepped for the same number of
    steps, with no property read or write between steps (the floor no loop can beat)."""
    world = World(scenario)
    n_steps = round(scenario.duration_s * world.clock.fdm_hz)
    fdms = [a.fdm for a in world.aircraft.values()]
    t0 = time.perf_counter()
    for _ in range(n_steps):
        for fdm in fdms:
            fdm.run()
    wall = time.perf_counter() - t0
    return LoopTiming(wall, scenario.duration_s, n_steps * len(fdms))


def harness_command() -> list[str]:
    """The ``harness`` command as a user runs it: the console script beside this
    interpreter, or ``python -m harness`` when there is none."""
    script = Path(sys.executable).with_name("harness")
    return [str(script)] if script.is_file() else [sys.executable, "-m", "harness"]


def process_wall_s(*args: str, repeats: int = 2) -> float:
    """Wall time of ``harness ARGS`` as a whole process, as ``time`` gives it: start-up, the
    command, its end (best of ``repeats``, after one untimed run) [s].

    Raises
    ------
    RuntimeError
        The command failed.
    """
    # As a user's Python leaves it after a first run: bytecode written and read back (an
    # environment that forbids writing it, PYTHONDONTWRITEBYTECODE, would compile every
    # module at every start, about 0.2 s), so one untimed run comes first.
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    subprocess.run([*harness_command(), *args], capture_output=True, env=env)
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        done = subprocess.run([*harness_command(), *args], capture_output=True, text=True, env=env)
        wall = time.perf_counter() - t0
        if done.returncode != 0:
            raise RuntimeError(f"harness {' '.join(args)}: exit {done.returncode}: {done.stderr}")
        best = min(best, wall)
    return best


def _zero_duration(scenario: Scenario) -> Scenario:
    return scenario.model_copy(update={"duration_s": 0.0})


def harness_loop(scenario: Scenario, text: str, with_log: bool) -> LoopTiming:
    """The harness's loop over the scenario, with or without its MCAP log.

    Parameters
    ----------
    scenario : Scenario
        The scenario.
    text : str
        Its file's text (recorded in the log).
    with_log : bool
        Write the MCAP log (into a temporary folder) or none.
    """
    clock_hz = scenario.rates.fdm_hz
    n_steps = round(scenario.duration_s * clock_hz)
    with tempfile.TemporaryDirectory() as tmp:
        log = Path(tmp) / "bench.mcap" if with_log else None
        zero = Path(tmp) / "zero.mcap" if with_log else None
        t0 = time.perf_counter()
        run_scenario(_zero_duration(scenario), text, zero)
        setup = time.perf_counter() - t0
        t0 = time.perf_counter()
        run_scenario(scenario, text, log)
        total = time.perf_counter() - t0
    return LoopTiming(
        max(total - setup, 1e-9), scenario.duration_s, n_steps * len(scenario.aircraft)
    )


def fdm_in_loop(scenario: Scenario, text: str) -> LoopTiming:
    """JSBSim's own steps timed inside the harness's loop (with its log): the wall time of
    the world's steps alone (``World.step`` and ``World.step_many``), summed over a whole run.

    Set beside :func:`bare_run_only`'s per aircraft-step, it shows what the loop's own work
    costs the flight models: the Python between two of their steps displaces their data from
    the processor's caches, and their steps take longer than the same steps run back to back.
    """
    with tempfile.TemporaryDirectory() as tmp:
        flight = Flight(scenario, text, Path(tmp) / "fdm.mcap")
        world = flight.world
        step, step_many = world.step, world.step_many
        spent = 0.0

        def timed_step() -> None:
            nonlocal spent
            t0 = time.perf_counter()
            step()
            spent += time.perf_counter() - t0

        def timed_step_many(n: int) -> None:
            nonlocal spent
            t0 = time.perf_counter()
            step_many(n)
            spent += time.perf_counter() - t0

        world.step, world.step_many = timed_step, timed_step_many  # type: ignore[method-assign]
        ticks = flight.ticks()
        try:
            while True:
                next(ticks)
        except StopIteration:
            pass
    n_steps = round(scenario.duration_s * scenario.rates.fdm_hz)
    return LoopTiming(max(spent, 1e-9), scenario.duration_s, n_steps * len(scenario.aircraft))


def _wall_s(fn: Callable[[], object]) -> float:
    t0 = time.perf_counter()
    fn()
    return time.perf_counter() - t0


def _fresh_interpreter_s(code: str) -> float:
    """Wall time of ``python -c code`` in a fresh interpreter with this one's path, bytecode
    written as a user's Python writes it (:func:`process_wall_s`) [s]."""
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    env["PYTHONPATH"] = os.pathsep.join(p for p in sys.path if p)
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-c", code], check=True, env=env, capture_output=True)
    return time.perf_counter() - t0


def startup(scenario: Scenario, text: str) -> StartupTiming:
    """Per-run start-up costs of a scenario (see :class:`StartupTiming`)."""
    from harness.scenario.loader import load_scenario_text

    bare = min(_fresh_interpreter_s("pass") for _ in range(2))
    imports = min(_fresh_interpreter_s(RUN_IMPORTS) for _ in range(2)) - bare
    # Best of a few warm starts: one start is a few tens of milliseconds, within the noise of
    # a shared machine.
    World(scenario)
    world_s = min(_wall_s(lambda: World(scenario)) for _ in range(STARTUP_REPEATS))
    dt_s = 1.0 / scenario.rates.fdm_hz
    load = 0.0
    for spec in scenario.aircraft:
        location = resolve_model(spec.model)
        load += min(_wall_s(partial(new_fdm, location, dt_s)) for _ in range(STARTUP_REPEATS))
    trim = max(0.0, world_s - load)  # World() loads every model, then trims each aircraft
    zero = _zero_duration(scenario)
    setup = min(_wall_s(lambda: run_scenario(zero, text, None)) for _ in range(STARTUP_REPEATS))
    parse = min(
        _wall_s(lambda: load_scenario_text(text, "bench.yaml")) for _ in range(STARTUP_REPEATS)
    )
    return StartupTiming(imports, bare, load, trim, setup, parse)
