"""harness/Encounter-v0: Gymnasium's own checks, reproducible episodes, an agent that sees
tracks and not truth, rewards that punish what they say, a vector of two workers, and a
scripted policy flying as a campaign method beside the built-ins (docs/gym.md)."""

import shutil
import subprocess
import sys
from pathlib import Path

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from harness.campaign.dataset import read_rows
from harness.gym import ENV_ID, EncounterEnv, feature_names

REPO = Path(__file__).resolve().parents[2]
EPISODES = Path(__file__).with_name("encounters.yaml")  # head-on (0) and crossing (1)
SCRIPTED = REPO / "docs" / "gym" / "scripted_agent.py"
RANDOM = REPO / "docs" / "gym" / "random_agent.py"
NAMES = feature_names(1)


def fly(env: EncounterEnv, policy, seed: int, episode: int):
    """One episode: observations, rewards and the last info."""
    obs, _ = env.reset(seed=seed, options={"episode": episode})
    seen, rewards = [obs], []
    while True:
        obs, reward, terminated, truncated, info = env.step(policy(obs))
        seen.append(obs)
        rewards.append(reward)
        if terminated or truncated:
            return np.array(seen), np.array(rewards), info


@pytest.fixture(scope="module")
def scripted():
    sys.path.insert(0, str(SCRIPTED.parent))
    try:
        import scripted_agent

        yield scripted_agent
    finally:
        sys.path.remove(str(SCRIPTED.parent))


@pytest.mark.parametrize("action", ["continuous", "acas_xu"])
def test_gymnasium_checks_the_environment(action: str) -> None:
    env = gymnasium.make(f"harness.gym:{ENV_ID}", campaign=str(EPISODES), action=action)
    check_env(env.unwrapped)
    assert env.observation_space.shape == (5 + 3 * 9,)
    env.close()


def test_a_seed_repeats_an_episode_and_another_seed_differs() -> None:
    env = EncounterEnv(campaign=EPISODES, tracks=1)
    turn = np.array([0.5, 0.2], dtype=np.float32)
    a = fly(env, lambda o: turn, seed=7, episode=0)
    b = fly(env, lambda o: turn, seed=7, episode=0)
    c = fly(env, lambda o: turn, seed=8, episode=0)
    env.close()
    assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])
    assert not np.array_equal(a[0], c[0])  # another draw of the sensor noise
    assert a[2]["summary"] == b[2]["summary"]


def test_the_agent_sees_tracks_not_truth() -> None:
    """The observed range of the nearest track carries the ADS-B report's noise: close to
    the true range in info, never equal to it."""
    env = EncounterEnv(campaign=EPISODES, tracks=1)
    obs, info = env.reset(seed=1, options={"episode": 0})
    errors = []
    for _ in range(20):
        obs, _, _, _, info = env.step(np.zeros(2, dtype=np.float32))
        if obs[NAMES.index("track0.present")] > 0:
            errors.append(abs(obs[NAMES.index("track0.range_m")] - info["horizontal_m"]))
    env.close()
    assert len(errors) >= 15
    assert 0.0 < np.median(errors) < 100.0


def test_a_scripted_agent_keeps_well_clear_that_clear_of_conflict_loses(scripted) -> None:
    """Head-on with a 30 m miss: COC alone flies into an NMAC and is charged for it; the
    scripted strong right turn passes beyond 300 m at a small cost off the route."""
    env = EncounterEnv(campaign=EPISODES, action="acas_xu", tracks=1)
    _, coc_rewards, coc = fly(env, lambda o: 0, seed=1, episode=0)
    _, sr_rewards, sr = fly(env, lambda o: int(scripted.policy(o)), seed=1, episode=0)
    env.close()
    coc_pair, sr_pair = coc["summary"]["pairs"][0], sr["summary"]["pairs"][0]
    assert coc_pair["nmac"] and coc_pair["min_3d_m"] < 100.0
    assert not sr_pair["nmac"] and sr_pair["min_3d_m"] > 300.0
    assert coc_rewards.sum() <= -100.0  # the NMAC's weight
    assert sr_rewards.sum() > coc_rewards.sum() + 50.0
    assert min(sr_rewards) < 0.0 and "deviation" in sr["reward_terms"]


def test_a_bad_action_is_refused_with_the_space_it_expected() -> None:
    env = EncounterEnv(campaign=EPISODES, action="acas_xu")
    env.reset(seed=1)
    with pytest.raises(ValueError, match="0–4"):
        env.step(7)
    env.close()
    with pytest.raises(ValueError, match="no episodes"):
        EncounterEnv()


def test_two_workers_step_a_vector_of_environments() -> None:
    make = lambda: gymnasium.make(f"harness.gym:{ENV_ID}", campaign=str(EPISODES))  # noqa: E731
    envs = gymnasium.vector.AsyncVectorEnv([make, make])
    obs, _ = envs.reset(seed=3)
    assert obs.shape == (2, 32)
    envs.action_space.seed(3)
    for _ in range(10):
        obs, reward, _, _, _ = envs.step(envs.action_space.sample())
    envs.close()
    assert obs.shape == (2, 32) and reward.shape == (2,)


def test_the_random_agent_of_the_docs_runs(tmp_path: Path) -> None:
    proc = subprocess.run([sys.executable, str(RANDOM), str(EPISODES)], capture_output=True,
                          text=True, cwd=tmp_path, timeout=300)  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    assert "episode return" in proc.stdout


def test_a_scripted_policy_is_a_campaign_method(tmp_path: Path) -> None:
    """The docs' scripted agent as a plug-in beside `none` on the same encounters: rows name
    it as built, and it keeps the separation `none` loses."""
    shutil.copy(SCRIPTED, tmp_path / "scripted_agent.py")
    text = EPISODES.read_text(encoding="utf-8").replace(
        "methods: [none]",
        "methods: [none, scripted]\nplanners:\n"
        '  scripted: {type: plugin, entry: "scripted_agent:build"}',
    )
    (tmp_path / "c.yaml").write_text(text, encoding="utf-8")
    proc = subprocess.run(
        [sys.executable, "-m", "harness", "campaign", "run", "c.yaml", "--out", "out",
         "--workers", "1"], capture_output=True, text=True, cwd=tmp_path, timeout=600,
    )  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    rows = {(r["encounter_id"], r["method"]): r for r in read_rows(tmp_path / "out").to_pylist()}
    assert len(rows) == 4
    for (eid, method), r in rows.items():
        assert r["status"] == "ok", r["error"]
        if method == "scripted":
            assert (r["planner"], r["planner_entry"]) == ("scripted", "scripted_agent:build")
            assert r["min_3d_m"] > rows[(eid, "none")]["min_3d_m"] + 200.0
