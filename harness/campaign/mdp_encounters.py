"""``ch4_geometry``-class encounters for the grid-MDP planners' encounter mode: the campaign
generator's defaults (the RCAM at 150 m/s against a 737, d_safe 1852 m) at a few geometries,
the ownship's planner section alone (``harness.bench.mdp.encounter_plan_times`` times them;
``tests/plan/test_mdp_encounters.py`` flies them)."""

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from harness.campaign.generator import build_scenario
from harness.campaign.spec import GeneratorSource
from harness.campaign.values import flatten
from harness.run.runner import RunResult, run_scenario
from harness.scenario import load_scenario_text
from harness.scenario.model import Scenario, without_avoidance

__all__ = ["ENCOUNTERS", "Encounter", "ch4_scenarios", "encounter_scenario", "fly_encounter"]


@dataclass(frozen=True)
class Encounter:
    """One ``ch4_geometry``-class encounter.

    Attributes
    ----------
    relative_heading_deg : float
        The intruder's heading less the ownship's [deg] (180 head-on).
    horizontal_miss_m : float
        The straight-line miss, positive on the ownship's right [m].
    speed_change_mps : float
        The intruder's speed change when 14 km away [m/s].
    """

    relative_heading_deg: float
    horizontal_miss_m: float
    speed_change_mps: float = 0.0


ENCOUNTERS = (
    Encounter(180.0, 0.0),
    Encounter(180.0, 1500.0, 20.0),
    Encounter(120.0, -900.0, -20.0),
    Encounter(90.0, 0.0),
    Encounter(225.0, 600.0, 20.0),
)
"""Head-on, offset head-on speeding up, crossing from the left slowing down, crossing at
right angles, crossing from the right speeding up: each comes within d_safe unavoided."""


def encounter_scenario(
    encounter: Encounter, planner: dict[str, Any] | None, after_cpa_s: float = 60.0
) -> Scenario:
    """The scenario of an encounter, the ownship's planner ``planner`` (None: flown without
    avoidance), flown ``after_cpa_s`` [s] past the straight-line closest approach."""
    src = GeneratorSource(type="generator")
    values = flatten({k: v for k, v in dict(src).items() if k not in ("type", "samples", "seed")})
    p = {k: v for k, v in values.items() if v is not None}
    p.update(
        {
            "ownship.heading_deg": 161.0,  # ch4_geometry's
            "relative_heading_deg": encounter.relative_heading_deg,
            "horizontal_miss_m": encounter.horizontal_miss_m,
            "intruder.speed_change_mps": encounter.speed_change_mps,
            "after_cpa_s": after_cpa_s,
        }
    )
    text = build_scenario(p, "mdp-encounter", planner or {"type": "mdp"})
    scenario = load_scenario_text(text, "mdp-encounter.yaml")
    return without_avoidance(scenario) if planner is None else scenario


def fly_encounter(
    encounter: Encounter, planner: dict[str, Any] | None, after_cpa_s: float = 60.0
) -> RunResult:
    """Fly one encounter (no log)."""
    return run_scenario(encounter_scenario(encounter, planner, after_cpa_s), "", None)


def ch4_scenarios(planner: str, encounters: Sequence[Encounter] = ENCOUNTERS) -> list[Scenario]:
    """The scenarios of ``encounters`` with ``{type: planner}`` alone."""
    return [encounter_scenario(e, {"type": planner}) for e in encounters]
