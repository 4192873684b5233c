"""Gymnasium: the encounter environment and a policy as a planner.

- ``harness/Encounter-v0`` (:class:`EncounterEnv`): one encounter per episode in JSBSim with
  the full sense-and-avoid loop; registered when this package is imported, so
  ``gymnasium.make("harness.gym:harness/Encounter-v0", scenario=...)`` needs no import first
  (Gymnasium imports the module named before the colon).
- :class:`PolicyPlanner`: a policy (trained or scripted) flying as the ownship's planner, in
  a scenario or as a campaign method through a plug-in's ``build``.

docs/gym.md describes both.
"""

import gymnasium

from harness.gym.actions import Advisory
from harness.gym.env import EncounterEnv
from harness.gym.observation import OWN_FEATURES, TRACK_FEATURES, feature_names
from harness.gym.policy import PolicyParams, PolicyPlanner
from harness.gym.reward import RewardWeights

ENV_ID = "harness/Encounter-v0"
"""The environment's Gymnasium id."""

__all__ = [
    "ENV_ID",
    "OWN_FEATURES",
    "TRACK_FEATURES",
    "Advisory",
    "EncounterEnv",
    "PolicyParams",
    "PolicyPlanner",
    "RewardWeights",
    "feature_names",
    "register_envs",
]


def register_envs() -> None:
    """Register ``harness/Encounter-v0`` with Gymnasium (once)."""
    if ENV_ID not in gymnasium.registry:
        gymnasium.register(id=ENV_ID, entry_point="harness.gym.env:EncounterEnv")


register_envs()
