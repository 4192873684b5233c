"""A random agent on harness/Encounter-v0 (docs/gym.md): python random_agent.py [CAMPAIGN]."""

import sys

import gymnasium

campaign = sys.argv[1] if len(sys.argv) > 1 else "scenarios/campaigns/small_uav_ci.yaml"
env = gymnasium.make("harness.gym:harness/Encounter-v0", campaign=campaign)
obs, info = env.reset(seed=1)
env.action_space.seed(1)
total, done = 0.0, False
while not done:
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
    total, done = total + float(reward), terminated or truncated
closest = info["summary"]["pairs"][0]["min_3d_m"]
print(f"episode return {total:.2f}, closest approach {closest:.0f} m")
env.close()
