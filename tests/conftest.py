"""Shared fixtures: repository paths, small scenario files and flights shared across tests."""

import fcntl
import os
import pickle
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import hypothesis
import pytest

from harness.run.runner import RunResult, run_scenario
from harness.scenario import load_scenario, load_scenario_text
from harness.scenario.model import Scenario
from harness.world.state import AircraftState
from harness.world.world import World

# Property tests draw their examples from a fixed seed, so a run of the suite is repeatable
# (the same examples every time) and a failure found once is found again.
hypothesis.settings.register_profile("repeatable", derandomize=True)
hypothesis.settings.load_profile("repeatable")

REPO = Path(__file__).resolve().parent.parent


@pytest.fixture
def repo() -> Path:
    """The repository root."""
    return REPO


@pytest.fixture
def write_scenario(tmp_path: Path) -> Callable[[str, str], Path]:
    """Write YAML text into a scenario file in a temporary folder; returns its path."""

    def write(text: str, name: str = "scenario.yaml") -> Path:
        path = tmp_path / name
        path.write_text(text, encoding="utf-8")
        return path

    return write


SHORT_HEAD_ON = """\
schema_version: 1
name: short_head_on
seed: 7
duration_s: {duration}
origin: {{lat_deg: 45.5, lon_deg: -73.6, alt_m: 0}}
aircraft:
  - id: own
    role: ownship
    model: "737"
    initial:
      position: {{enu_m: [0, -3000, 3000]}}
      heading_deg: 0
      airspeed_mps: 150
  - id: intr
    role: intruder
    model: "737"
    initial:
      position: {{enu_m: [200, 3000, 3000]}}
      heading_deg: 180
      airspeed_mps: 150
expect:
  min_separation_3d_m: {min_sep}
"""


@pytest.fixture
def short_head_on() -> Callable[..., str]:
    """Text of a short 737 head-on scenario (closest approach 200 m at about 20 s)."""

    def make(duration: float = 30.0, min_sep: float = 100.0) -> str:
        return SHORT_HEAD_ON.format(duration=duration, min_sep=min_sep)

    return make


@dataclass(frozen=True)
class Flight:
    """One finished run of a scenario, with its log and every true state the loop read.

    Attributes
    ----------
    text : str
        The scenario's YAML text.
    scenario : Scenario
        The scenario as loaded.
    result : RunResult
        The run's summary, log path and error.
    states : dict[str, dict[float, AircraftState]]
        Per aircraft, the states the loop read from JSBSim, by simulation time [s] (empty
        unless the flight was flown to keep them).
    """

    text: str
    scenario: Scenario
    result: RunResult
    states: dict[str, dict[float, AircraftState]]


def fly(scenario: Scenario, text: str, log_path: Path | None, keep_states: bool = False) -> Flight:
    """Fly a scenario, with a log when ``log_path`` is given; with ``keep_states``, keep the
    states the loop read (``World.states``) as well."""
    seen: dict[str, dict[float, AircraftState]] = {}
    if not keep_states:
        return Flight(text, scenario, run_scenario(scenario, text, log_path), seen)
    read = World.states

    def recorded(world: World) -> dict[str, AircraftState]:
        states = read(world)
        for aid, s in states.items():
            seen.setdefault(aid, {})[s.t_s] = s
        return states

    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(World, "states", recorded)
        result = run_scenario(scenario, text, log_path)
    return Flight(text, scenario, result, seen)


def shared_flight(
    tmp_path_factory: pytest.TempPathFactory, key: str, make: Callable[[Path], Flight]
) -> Flight:
    """The flight ``key``, flown by the first test process that asks and read by the others.

    ``make`` flies it, given a path for its log. Under pytest-xdist the workers' temporary folders
    share a parent, where the first worker leaves the pickled flight and its log; a file lock
    (POSIX ``flock``) makes the others wait for it instead of flying it again.
    """
    base = tmp_path_factory.getbasetemp()
    folder = (base.parent if os.environ.get("PYTEST_XDIST_WORKER") else base) / "flights"
    own = folder / key  # one folder per flight: a log being written leaves no stray .part
    own.mkdir(parents=True, exist_ok=True)
    data = own / "flight.pickle"
    with open(own / "lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if data.exists():
            flight: Flight = pickle.loads(data.read_bytes())
            return flight
        flight = make(own / f"{key}.mcap")
        data.write_bytes(pickle.dumps(flight))
        return flight


@pytest.fixture(scope="session")
def scenario_flight(tmp_path_factory: pytest.TempPathFactory) -> Callable[..., Flight]:
    """Fly ``scenarios/<relative path>`` once per test run and share the finished flight.

    Call it as ``scenario_flight(relative, log=False)``; ``log=True`` flies it with an MCAP
    log (``result.log_path``). The flights are expensive and deterministic, so every test that
    asks for the same scenario and log gets the same :class:`Flight` (read it, do not change
    it), across pytest-xdist workers too (:func:`shared_flight`).
    """
    flights: dict[tuple[str, bool], Flight] = {}

    def get(relative: str, log: bool = False) -> Flight:
        if (relative, log) not in flights:
            path = REPO / "scenarios" / relative
            text = path.read_text(encoding="utf-8")
            key = relative.replace("/", "__").removesuffix(".yaml") + ("-log" if log else "")
            flights[relative, log] = shared_flight(
                tmp_path_factory,
                key,
                lambda out: fly(load_scenario(path), text, out if log else None),
            )
        return flights[relative, log]

    return get


@pytest.fixture(scope="session")
def head_on_flight(tmp_path_factory: pytest.TempPathFactory) -> Flight:
    """The short head-on (10 s, seed 7) with its log, flown once for the whole test run."""
    text = SHORT_HEAD_ON.format(duration=10.0, min_sep=100.0)
    return shared_flight(
        tmp_path_factory,
        "short_head_on",
        lambda out: fly(load_scenario_text(text), text, out, keep_states=True),
    )
