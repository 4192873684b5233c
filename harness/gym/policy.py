"""A policy as a planner: :class:`PolicyPlanner` asks a policy for an action at its decision
rate, from the observation of :mod:`harness.gym.observation`, and flies it as plans
(:mod:`harness.gym.actions`). The Gymnasium environment flies its agent's actions through
it, and a trained or scripted policy flies through it as a campaign method, so a policy sees
in a campaign exactly what it saw in training.

As a plug-in (docs/gym.md)::

    # mypolicy.py
    from harness.gym import PolicyPlanner

    def build(params, context):
        return PolicyPlanner(my_policy, context, **params)

    # campaign: planners: {learned: {type: plugin, entry: "mypolicy:build"}}
"""

import math
from collections.abc import Callable
from typing import Any

import numpy as np
from gymnasium import spaces
from pydantic import Field

from harness.gym.actions import ActionKind, Command, CommandFlier, decode
from harness.gym.observation import feature_names, observation_bounds, observe
from harness.plan.base import Perception, Plan, PlannerContext, PlanTarget
from harness.scenario.base import StrictModel
from harness.world.state import AircraftState

Policy = Callable[[np.ndarray], Any]
"""An observation → an action; an object with ``predict(obs, deterministic=True)``
returning ``(action, state)`` (Stable-Baselines3's models) is taken as well."""

IDLE, ACT = "idle", "act"
_EPS_S = 1e-6


class PolicyParams(StrictModel):
    """The plug-in section of :func:`build` (the environment's planner).

    Attributes
    ----------
    tracks : int
        Track slots in the observation.
    action : str
        ``continuous`` or ``acas_xu``.
    decision_hz : float
        Decisions per second [Hz].
    max_vertical_speed_mps : float
        The vertical speed of a continuous ``climb`` of ±1 [m/s].
    """

    tracks: int = Field(3, ge=1, le=32)
    action: ActionKind = "continuous"
    decision_hz: float = Field(1.0, gt=0.0, le=10.0)
    max_vertical_speed_mps: float = Field(5.0, gt=0.0, le=50.0)


def observation_space(tracks: int) -> spaces.Box:
    """The observation space for ``tracks`` slots."""
    low, high = observation_bounds(tracks)
    return spaces.Box(low, high, dtype=np.float32)


def action_space(kind: ActionKind) -> spaces.Space[Any]:
    """The action space of ``kind``."""
    if kind == "acas_xu":
        return spaces.Discrete(5)
    return spaces.Box(-1.0, 1.0, shape=(2,), dtype=np.float32)


class PolicyPlanner:
    """A planner that flies a policy's actions (see the module docstring).

    Parameters
    ----------
    policy : callable | None
        Observation → action (or a model with ``predict``); None until one is set
        (:attr:`policy`), as the environment does.
    context : PlannerContext
        The planner's context: the ownship's start (the route) and heading-rate bound.
    tracks, action, decision_hz, max_vertical_speed_mps
        As :class:`PolicyParams`.

    Attributes
    ----------
    observation_space, action_space : gymnasium.spaces.Space
        The spaces the policy sees and answers in.
    decisions : int
        Decisions taken so far.
    effort : float
        Effort of the last decision (:class:`harness.gym.actions.Command`).
    """

    name = "policy"
    phases = (IDLE, ACT)

    def __init__(
        self,
        policy: Policy | Any | None,
        context: PlannerContext,
        *,
        tracks: int = 3,
        action: ActionKind = "continuous",
        decision_hz: float = 1.0,
        max_vertical_speed_mps: float = 5.0,
    ) -> None:
        params = PolicyParams(
            tracks=tracks,
            action=action,
            decision_hz=decision_hz,
            max_vertical_speed_mps=max_vertical_speed_mps,
        )
        self.policy = policy
        self.tracks = params.tracks
        self.kind: ActionKind = params.action
        self.period_s = 1.0 / params.decision_hz
        self.max_vertical_speed_mps = params.max_vertical_speed_mps
        self.max_rate_radps = context.max_heading_rate_radps
        self.flier = CommandFlier(context.start, self.max_rate_radps, self.max_vertical_speed_mps)
        self.observation_space = observation_space(self.tracks)
        self.action_space = action_space(self.kind)
        self.labels = feature_names(self.tracks)
        self.phase = IDLE
        self.decisions = 0
        self.effort = 0.0
        self._next_s = -math.inf
        self._queued: list[Plan] = []

    def due(self, t_s: float) -> bool:
        """Whether a decision falls at time ``t_s`` [s] (the first sense tick, then every
        decision period)."""
        return t_s + _EPS_S >= self._next_s

    def observe(self, own: AircraftState, perception: Perception) -> np.ndarray:
        """The observation the policy is given now."""
        return observe(own, perception, self.flier.route, self.tracks)

    def _act(self, obs: np.ndarray) -> Any:
        policy = self.policy
        if policy is None:
            raise RuntimeError("PolicyPlanner has no policy to ask for an action")
        predict = getattr(policy, "predict", None)
        if callable(predict):
            return predict(obs, deterministic=True)[0]
        return policy(obs)

    def update(self, own: AircraftState, perception: Perception) -> Plan | None:
        """At a decision, ask the policy and fly its action; between decisions, send a
        plan the last decision left queued."""
        if not self.due(own.t_s):
            return self._queued.pop(0) if self._queued else None
        self._next_s = (own.t_s if self._next_s == -math.inf else self._next_s) + self.period_s
        action = self._act(self.observe(own, perception))
        cmd = decode(action, self.kind, self.period_s, self.max_rate_radps,
                     self.max_vertical_speed_mps)  # fmt: skip
        self.decisions += 1
        self.effort = cmd.effort
        self.phase = IDLE if cmd.to_route else ACT
        plans = [self._plan(own, cmd, t) for t in self.flier.targets(own, cmd)]
        self._queued = plans[1:]
        return plans[0] if plans else None

    def _plan(self, own: AircraftState, cmd: Command, target: PlanTarget) -> Plan:
        what = (
            "back to the route"
            if cmd.to_route
            else f"turn {math.degrees(cmd.turn_rad):+.2f}°, {cmd.vertical_speed_mps:+.2f} m/s"
        )
        return Plan(own.t_s, self.phase, target, note=f"decision {self.decisions}: {what}")

    def summary(self) -> dict[str, float | None]:
        """The decisions taken."""
        return {"decisions": float(self.decisions)}


def build(params: PolicyParams, context: PlannerContext) -> PolicyPlanner:
    """The environment's planner: a :class:`PolicyPlanner` without a policy yet."""
    return PolicyPlanner(
        None,
        context,
        tracks=params.tracks,
        action=params.action,
        decision_hz=params.decision_hz,
        max_vertical_speed_mps=params.max_vertical_speed_mps,
    )


build.Params = PolicyParams  # type: ignore[attr-defined]
