"""``AircraftState.with_wind`` is ``dataclasses.replace`` of the wind: every other field the
same object, the new wind the one given, the result equal to replace's and as frozen."""

import dataclasses
from dataclasses import fields, replace

import numpy as np
import pytest

from harness.world.state import AircraftState, Controls, kinematic_state


def _states() -> list[AircraftState]:
    plain = kinematic_state(12.5, [100.0, -250.0, 3000.0], [40.0, 140.0, -1.5])
    return [
        plain,
        replace(
            plain, climb_mps=-1.25, density_kgm3=0.9093, wind_enu_mps=np.array([3.0, -4.0, 0.5])
        ),
        replace(plain, controls=Controls(0.01, -0.02, 0.0, (0.6, 0.61))),
    ]


@pytest.mark.parametrize("state", _states())
@pytest.mark.parametrize("wind", [np.array([-7.5, 2.25, 0.125]), None])
def test_with_wind_is_replace(state: AircraftState, wind: np.ndarray | None) -> None:
    got = state.with_wind(wind)
    want = replace(state, wind_enu_mps=wind)
    assert type(got) is AircraftState
    assert got.wind_enu_mps is wind
    for f in fields(AircraftState):
        if f.name != "wind_enu_mps":
            assert getattr(got, f.name) is getattr(state, f.name), f.name
    assert repr(got) == repr(want)
    with pytest.raises(dataclasses.FrozenInstanceError):
        got.t_s = 0.0  # type: ignore[misc]
