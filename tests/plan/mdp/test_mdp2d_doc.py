"""docs/planning-mdp2d.md quotes the 2-D planner's reward weights and discount as the code has
them (``harness/plan/mdp/problems.py``'s ``REWARD_2D`` and ``GAMMA``): a changed default
fails here until the page is changed with it."""

from pathlib import Path

from harness.plan.mdp.problems import GAMMA, REWARD_2D

PAGE = Path(__file__).resolve().parents[3] / "docs" / "planning-mdp2d.md"


def test_the_page_quotes_the_reward_and_the_discount_the_code_uses() -> None:
    text = " ".join(PAGE.read_text(encoding="utf-8").split())
    r = REWARD_2D
    quoted = (
        f"`REWARD_2D` (w₁ = {r.w_intruder:g} /m, w₂ = {r.w_goal:g} /m, "
        f"D_max = {r.sensing_range_m:g} m, goal reward {r.goal_reward:g}, collision penalty "
        f"{r.collision_penalty:g}, step cost {r.step_cost:g}) with d_safe from the scenario, "
        f"and γ = {GAMMA:g} (`GAMMA`)"
    )
    assert quoted in text
