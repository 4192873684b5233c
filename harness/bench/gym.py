"""``harness bench gym``: the environment's steps per second, against the same encounters
flown by ``harness run``'s loop with no agent.

The small UAV's CI campaign encounters (``scenarios/campaigns/small_uav_ci.yaml``: the
Aerosonde against a Cessna 172 or a jet, 90 s each) are flown, one at a time in this process:

- by the environment with a random agent (continuous actions, 1 Hz, memory transport),
  timed from ``reset`` to the last ``step``: steps (decisions) per wall second and simulated
  seconds per wall second;
- by the campaign's ``none`` method (the same loop, link and tracker, no planner), timed
  around ``run_scenario``.

The ratio of the two is the environment's cost over the bare loop: the agent's observation,
the reward's true-state geometry and the generator hand-off at each sense tick. One episode
of each is flown first, untimed (imports and numba kernels).
"""

import json
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
from rich.console import Console
from rich.table import Table

from harness.campaign.encounters import build_encounters
from harness.campaign.spec import load_campaign
from harness.campaign.task import RunTask, flown_scenario
from harness.gym.env import EncounterEnv
from harness.run.runner import run_scenario

CAMPAIGN = Path(__file__).resolve().parents[2] / "scenarios" / "campaigns" / "small_uav_ci.yaml"


@dataclass(frozen=True)
class GymBench:
    """The measured speeds.

    Attributes
    ----------
    episodes : int
        Timed episodes (each flown by both).
    steps : int
        Environment steps taken.
    sim_s : float
        Simulated time of the timed episodes [s].
    env_wall_s, loop_wall_s : float
        Wall time of the environment's episodes and of the bare runs [s].
    """

    episodes: int
    steps: int
    sim_s: float
    env_wall_s: float
    loop_wall_s: float

    @property
    def steps_per_s(self) -> float:
        """Environment steps per wall second."""
        return self.steps / self.env_wall_s

    @property
    def env_real_time(self) -> float:
        """Simulated seconds per wall second in the environment."""
        return self.sim_s / self.env_wall_s

    @property
    def loop_real_time(self) -> float:
        """Simulated seconds per wall second of the bare loop."""
        return self.sim_s / self.loop_wall_s

    def to_json(self) -> dict[str, float]:
        """Every figure, the derived ones too."""
        return {**asdict(self), "steps_per_s": self.steps_per_s,
                "env_real_time": self.env_real_time, "loop_real_time": self.loop_real_time,
                "env_over_loop": self.env_wall_s / self.loop_wall_s}  # fmt: skip


def measure(episodes: int = 3, campaign: Path = CAMPAIGN) -> GymBench:
    """Fly ``episodes`` encounters of ``campaign`` (cycled) both ways, after one untimed."""
    encounters = build_encounters(load_campaign(campaign), campaign.parent)
    env = EncounterEnv(campaign=campaign)
    env.action_space.seed(1)
    steps, sim_s, env_wall, loop_wall = 0, 0.0, 0.0, 0.0
    for k in range(episodes + 1):
        i = k % len(encounters)
        t0 = time.perf_counter()
        env.reset(seed=k, options={"episode": i})
        n, done = 0, False
        while not done:
            _, _, terminated, truncated, _ = env.step(env.action_space.sample())
            n, done = n + 1, terminated or truncated
        t1 = time.perf_counter()
        assert env.result is not None
        scenario = flown_scenario(RunTask("bench", encounters[i], "none", None, k))
        t2 = time.perf_counter()
        run_scenario(scenario, encounters[i].text, None)
        t3 = time.perf_counter()
        if k:
            steps += n
            sim_s += env.result.summary.t_end_s
            env_wall += t1 - t0
            loop_wall += t3 - t2
    env.close()
    return GymBench(episodes, steps, sim_s, env_wall, loop_wall)


def doc_block(data: dict[str, float]) -> str:
    """The Markdown of docs/gym.md's measured block from ``harness bench gym``'s JSON."""
    episodes = int(data["episodes"])
    return (
        "| | steps/s | × real time | wall per episode [s] |\n|---|---|---|---|\n"
        f"| environment, random agent | {data['steps_per_s']:.1f} | {data['env_real_time']:.1f} "
        f"| {data['env_wall_s'] / episodes:.2f} |\n"
        f"| bare loop, no avoidance | — | {data['loop_real_time']:.1f} "
        f"| {data['loop_wall_s'] / episodes:.2f} |\n\n"
        f"{episodes} episodes of 90 s ({int(data['steps'])} steps at 1 Hz): the environment takes "
        f"{data['env_over_loop']:.2f}× the bare loop's wall time "
        "(docs/gym/bench.json, `scripts/gym_doc.py`).\n"
    )


def bench_gym(console: Console, episodes: int = 3, json_out: Path | None = None) -> int:
    """Print the table (and write its JSON to ``json_out``)."""
    console.print(f"harness/Encounter-v0: {episodes} episodes of {CAMPAIGN.name} (+1 untimed)")
    b = measure(episodes)
    table = Table(title="environment against the bare loop")
    for col in ("", "steps/s", "× real time", "wall per episode [s]"):
        table.add_column(col, justify="right")
    table.add_row("environment (random agent)", f"{b.steps_per_s:.1f}", f"{b.env_real_time:.1f}",
                  f"{b.env_wall_s / episodes:.2f}")  # fmt: skip
    table.add_row("bare loop (none)", "—", f"{b.loop_real_time:.1f}",
                  f"{b.loop_wall_s / episodes:.2f}")  # fmt: skip
    console.print(table)
    console.print(f"environment / bare loop: {b.env_wall_s / b.loop_wall_s:.2f}× the wall time")
    if json_out is not None:
        data = {k: float(np.round(v, 6)) for k, v in b.to_json().items()}
        json_out.write_text(json.dumps(data, indent=1, sort_keys=True) + "\n", encoding="utf-8")
        console.print(f"wrote {json_out}")
    return 0
