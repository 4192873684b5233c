"""``harness/Encounter-v0``: one encounter per episode, flown in JSBSim with the full
sense-and-avoid loop — the link, the station's tracker and the conflict detection — the
agent deciding for the ownship's planner (:class:`harness.gym.policy.PolicyPlanner`) at its
decision rate. The agent sees the station's tracks, never intruder truth; the reward and
``info`` are computed from the true states (:mod:`harness.gym.reward`). docs/gym.md
describes the spaces, the reward and its measured speed.

Episodes end when the encounter does: ``truncated`` when the scenario's duration is reached
(time is not in the observation), ``terminated`` when the run stops for another reason (a
crash, a divergence, a landing, an error), with the run's summary in ``info["summary"]``.
"""

from pathlib import Path
from typing import Any, SupportsFloat

import gymnasium as gym
import numpy as np

from harness.campaign.task import RunTask, flown_scenario
from harness.gym.actions import ActionKind, decode
from harness.gym.episodes import EpisodeSource, episodes
from harness.gym.policy import PolicyParams, PolicyPlanner, action_space, observation_space
from harness.gym.reward import RewardMeter, RewardWeights
from harness.metrics.summary import StopReason
from harness.run.results import RunResult, SenseTick
from harness.run.runner import Flight
from harness.scenario.model import Role

ENTRY = "harness.gym.policy:build"
METHOD = "gym"


class EncounterEnv(gym.Env[np.ndarray, Any]):
    """The encounter environment (see the module docstring).

    Parameters
    ----------
    scenario : str | Path | Encounter | list, optional
        A shipped scenario's name, a scenario file, or a list of them: the episodes.
    campaign : str | Path, optional
        A campaign file whose encounters are episodes too.
    tracks : int
        Track slots in the observation (the nearest first).
    action : str
        ``continuous`` (``Box([-1, -1], [1, 1])``: turn, climb) or ``acas_xu``
        (``Discrete(5)``: COC, WL, WR, SL, SR) — :mod:`harness.gym.actions`.
    decision_hz : float
        Decisions (steps) per simulated second [Hz].
    max_vertical_speed_mps : float
        The vertical speed of a continuous ``climb`` of ±1 [m/s].
    lowc_weight, nmac_weight, deviation_weight, effort_weight : float
        The reward's weights (:class:`harness.gym.reward.RewardWeights`).
    transport : str
        The link transport: ``memory`` (in-process, the campaigns' default) or ``udp``.
    log_dir : str | Path, optional
        Where to write each episode's MCAP log (``episode-NNNNNN.mcap``); None writes none.

    Raises
    ------
    HarnessError, ValueError
        Episodes that cannot be found or read; parameters out of range.
    """

    metadata = {"render_modes": []}  # noqa: RUF012  (Gymnasium's own declaration)

    def __init__(
        self,
        scenario: EpisodeSource | list[EpisodeSource] | None = None,
        campaign: str | Path | None = None,
        *,
        tracks: int = 3,
        action: ActionKind = "continuous",
        decision_hz: float = 1.0,
        max_vertical_speed_mps: float = 5.0,
        lowc_weight: float = 1.0,
        nmac_weight: float = 100.0,
        deviation_weight: float = 0.01,
        effort_weight: float = 0.1,
        transport: str = "memory",
        log_dir: str | Path | None = None,
    ) -> None:
        self.params = PolicyParams(
            tracks=tracks,
            action=action,
            decision_hz=decision_hz,
            max_vertical_speed_mps=max_vertical_speed_mps,
        )
        self.weights = RewardWeights(lowc_weight, nmac_weight, deviation_weight, effort_weight)
        self.episodes = episodes(scenario, campaign)
        self.transport = transport
        self.log_dir = Path(log_dir) if log_dir is not None else None
        self.observation_space = observation_space(self.params.tracks)
        self.action_space = action_space(self.params.action)
        self.episode_count = 0
        self.result: RunResult | None = None
        self._flight: Flight | None = None
        self._ticks: Any = None
        self._planner: PolicyPlanner | None = None
        self._meter: RewardMeter | None = None
        self._pending: Any = None
        self._obs = np.zeros(self.observation_space.shape, dtype=np.float32)

    # -- the Gymnasium API ------------------------------------------------------------------
    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        """Start an episode: ``options={"episode": i}`` picks the i-th episode, otherwise one
        is drawn; the run's seed (its noise) is drawn too, so ``reset(seed=s)`` repeats."""
        super().reset(seed=seed)
        self._finish()
        options = options or {}
        n = len(self.episodes)
        index = options.get("episode")
        if index is None:
            index = int(self.np_random.integers(n))
        if not isinstance(index, int) or not 0 <= index < n:
            raise ValueError(f"options['episode'] must be an index 0–{n - 1}, got {index!r}")
        run_seed = int(self.np_random.integers(2**31 - 1))
        encounter = self.episodes[index]
        section = {"type": "plugin", "entry": ENTRY, "name": METHOD,
                   "params": self.params.model_dump()}  # fmt: skip
        task = RunTask("gym", encounter, METHOD, section, run_seed, transport=self.transport)
        scenario = flown_scenario(task)
        own = next(a.id for a in scenario.aircraft if a.role == Role.OWNSHIP)
        log_path = None
        if self.log_dir is not None:
            self.log_dir.mkdir(parents=True, exist_ok=True)
            log_path = self.log_dir / f"episode-{self.episode_count:06d}.mcap"
        self.episode_count += 1
        self.result = None
        self._flight = flight = Flight(scenario, encounter.text, log_path)
        planner = getattr(flight.pilots[own], "planner", None)
        assert isinstance(planner, PolicyPlanner)
        planner.policy = self._agent
        self._planner = planner
        self._meter = RewardMeter(self.weights, planner.flier.route, own)
        self._meter.start_step(0.0)
        self._ticks = flight.ticks()
        obs, info, done = self._advance()
        if done:
            raise RuntimeError(f"episode {index} ({encounter.filename}) ended before a decision")
        info.update({"episode": index, "seed": run_seed, "scenario": scenario.name})
        return obs, info

    def step(self, action: Any) -> tuple[np.ndarray, SupportsFloat, bool, bool, dict[str, Any]]:
        """Fly ``action`` until the next decision (or the end of the episode)."""
        if self._ticks is None or self._meter is None or self._planner is None:
            raise RuntimeError("call reset() before step()")
        p = self.params
        cmd = decode(action, p.action, 1.0 / p.decision_hz, self._planner.max_rate_radps,
                     p.max_vertical_speed_mps)  # fmt: skip
        self._pending = action
        self._meter.start_step(cmd.effort)
        obs, info, done = self._advance()
        reward = self._meter.total
        terminated = truncated = False
        if done:
            assert self.result is not None
            summary = self.result.summary
            truncated = summary.stop_reason == StopReason.COMPLETED
            terminated = not truncated
            info["summary"] = summary.to_json()
            info["stop_reason"] = str(summary.stop_reason)
            self._ticks = None
        return obs, reward, terminated, truncated, info

    def close(self) -> None:
        """End the episode in flight (its log finished) and release the link."""
        self._finish()
        super().close()

    # -- inside -----------------------------------------------------------------------------
    def _agent(self, obs: np.ndarray) -> Any:
        return self._pending

    def _advance(self) -> tuple[np.ndarray, dict[str, Any], bool]:
        """Fly to the next decision: its observation, ``info`` and False; or the last
        observation, ``info`` and True at the end of the episode."""
        assert self._meter is not None and self._planner is not None
        info: dict[str, Any] = {}
        while True:
            try:
                tick: SenseTick = next(self._ticks)
            except StopIteration as done:
                self.result = done.value
                info["reward_terms"] = dict(self._meter.terms)
                return self._obs, info, True
            info = dict(self._meter.tick(tick.t_s, tick.states))
            info["t_s"] = tick.t_s
            if self._planner.due(tick.t_s):
                self._obs = self._planner.observe(tick.states[tick.ownship], tick.perception)
                info["reward_terms"] = dict(self._meter.terms)
                return self._obs, info, False

    def _finish(self) -> None:
        if self._ticks is not None:
            self._ticks.close()  # the run stops there and finishes its log
            self._ticks = None
        if self._flight is not None:
            self._flight.close()
            self._flight = None
