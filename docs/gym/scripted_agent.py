"""A scripted agent for harness/Encounter-v0 (docs/gym.md): ACAS Xu's advisories, a strong
right turn while the nearest track is predicted to pass within 2000 ft in the next 40 s,
clear of conflict otherwise; and the same policy as a planner plug-in for campaigns."""

from harness.gym import Advisory, PolicyPlanner, feature_names

NAMES = feature_names(1)
CPA, TAU = NAMES.index("track0.cpa_distance_m"), NAMES.index("track0.tau_s")
PRESENT = NAMES.index("track0.present")


def policy(obs):
    threat = obs[PRESENT] > 0 and obs[CPA] < 609.6 and 0 < obs[TAU] < 40
    return Advisory.SR if threat else Advisory.COC


def build(params, context):
    return PolicyPlanner(policy, context, tracks=1, action="acas_xu")
