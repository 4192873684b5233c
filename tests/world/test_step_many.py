"""``World.step_many(n)`` flies each aircraft's ``n`` steps one after another: the states are
those of ``n`` calls of ``World.step()``, bit for bit, in calm air and in varying air (a
wind profile and a gust, set per aircraft step)."""

from pathlib import Path

import numpy as np
import pytest

from harness.scenario.loader import load_scenario
from harness.world.state import AircraftState
from harness.world.world import World

HEAD_ON = Path(__file__).resolve().parents[2] / "scenarios" / "encounters" / "head_on.yaml"
VARYING_AIR = [
    "atmosphere.wind.profile=[{altitude_m: 0, from_deg: 270, speed_mps: 5},"
    " {altitude_m: 4000, from_deg: 300, speed_mps: 20}]",
    "atmosphere.gusts=[{start_s: 0.2, amplitude_mps: 8, length_m: 60}]",
    "atmosphere.turbulence.model=milspec",
    "atmosphere.turbulence.severity=moderate",
]


def _flat(states: dict[str, AircraftState]) -> list[float]:
    out: list[float] = []
    for s in states.values():
        out += [s.t_s, *s.pos_enu_m, *s.vel_enu_mps, s.roll_rad, s.pitch_rad, s.heading_rad]
        out += [*s.rates_radps, s.airspeed_mps, s.alpha_rad, s.beta_rad]
        out += [] if s.wind_enu_mps is None else list(s.wind_enu_mps)
    return out


@pytest.mark.parametrize("overrides", [[], VARYING_AIR], ids=["calm", "varying air"])
def test_step_many_flies_the_steps_of_step(overrides: list[str]) -> None:
    one, many = World(load_scenario(HEAD_ON, overrides)), World(load_scenario(HEAD_ON, overrides))
    assert many.weather is None or many.weather.varying == bool(overrides)
    for n in (1, 6, 13, 6):
        for _ in range(n):
            one.step()
        many.step_many(n)
        a, b = _flat(one.states()), _flat(many.states())
        assert a == b or np.array_equal(a, b, equal_nan=True)
    assert many.states()["ownship"].t_s == pytest.approx(26 / 120)
