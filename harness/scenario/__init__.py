"""Scenario files: YAML loaded once into validated, typed models."""

from harness.scenario.loader import load_scenario, load_scenario_text
from harness.scenario.model import Scenario

__all__ = ["Scenario", "load_scenario", "load_scenario_text"]
