"""The compiled state read gives :meth:`Aircraft.state_reference`'s bits.

``harness/world/_state_read.c`` reads the same JSBSim properties in the same order and does
the same unit and frame arithmetic (:meth:`EnuFrame.position_and_vectors`). Both reads of the
same aircraft at the same instant must agree in every field, bit for bit: the RCAM and a
two-engine 737, in calm air and in a crosswind with moderate turbulence (a wind vector that
moves), at origins north, south, east and west.
"""

from dataclasses import fields
from pathlib import Path

import numpy as np
import pytest

import harness.compiled as compiled
from harness.scenario.loader import load_scenario
from harness.world.aircraft import STATE_READ, state_read_frame
from harness.world.state import AircraftState
from harness.world.world import World

ROOT = Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / "scenarios"
_STATUS = compiled.statuses()[STATE_READ]
pytestmark = pytest.mark.skipif(
    not _STATUS.startswith(("compiled", "stale")), reason=f"the compiled read is {_STATUS}"
)


def _bits(s: AircraftState) -> dict[str, object]:
    out: dict[str, object] = {}
    for f in fields(s):
        v = getattr(s, f.name)
        if isinstance(v, np.ndarray):
            out[f.name] = (v.dtype.str, v.shape, v.tobytes())
        elif isinstance(v, float):
            out[f.name] = v.hex()
        else:
            out[f.name] = repr(v)  # Controls: its floats' repr is exact
    return out


@pytest.mark.parametrize(
    ("origin", "weather"),
    [
        ("lat_deg=45.5 origin.lon_deg=-73.6", ()),
        ("lat_deg=-33.9 origin.lon_deg=151.2", ("scenarios/weather/moderate_turbulence.set",)),
        ("lat_deg=64.1 origin.lon_deg=-21.9", ("scenarios/weather/crosswind_ch4.set",)),
    ],
)
def test_the_compiled_read_gives_the_reference_bits(origin: str, weather: tuple[str, ...]) -> None:
    assert not _STATUS.startswith("stale"), f"the compiled read is {_STATUS}"
    overrides = [f"origin.{o}" for o in origin.split(" origin.")]
    for set_file in weather:
        text = (ROOT / set_file).read_text(encoding="utf-8")
        overrides += [ln for ln in text.splitlines() if ln and not ln.startswith("#")]
    world = World(load_scenario(SCENARIOS / "thesis" / "ch4_s1.yaml", overrides))
    aircraft = list(world.aircraft.values())
    assert {a.model for a in aircraft} == {"rcam", "737"}
    for k in range(600):
        world.step()
        if k % 37 == 0:
            for a in aircraft:
                assert a._read is not None
                assert _bits(a.state()) == _bits(a.state_reference()), f"{a.id} step {k}"
    winds = [float(np.linalg.norm(a.state().wind_enu_mps)) for a in aircraft]
    assert (max(winds) > 1.0) == bool(weather)


def test_the_read_s_constants_are_in_the_extension_s_order() -> None:
    module = compiled.extension(STATE_READ)
    assert module is not None
    world = World(load_scenario(SCENARIOS / "encounters" / "head_on.yaml"))
    frame = state_read_frame(world.frame)
    assert len(frame) == len(module.FRAME_NAMES) == 16
    assert frame[:3] == world.frame._origin


def test_the_compiled_state_is_the_dataclass_the_reference_builds() -> None:
    """The state the extension makes itself behaves as the one ``AircraftState(...)`` makes:
    frozen, its vectors float64 arrays of their own (writable, contiguous, not views), its
    controls a Controls, equal field for field, the same repr, and it pickles."""
    import copy
    import dataclasses
    import pickle

    world = World(load_scenario(SCENARIOS / "encounters" / "head_on.yaml"))
    world.step()
    for a in world.aircraft.values():
        fast, ref = a.state(), a.state_reference()
        assert type(fast) is AircraftState and type(fast.controls) is type(ref.controls)
        assert repr(fast) == repr(ref)
        assert fast.controls == ref.controls
        for name in ("pos_enu_m", "vel_enu_mps", "rates_radps", "wind_enu_mps"):
            v, w = getattr(fast, name), getattr(ref, name)
            assert v.flags["OWNDATA"] and v.flags["WRITEABLE"] and v.flags["C_CONTIGUOUS"]
            assert v.dtype == w.dtype and v.shape == w.shape and v.base is None
        others = [getattr(fast, n) for n in ("pos_enu_m", "vel_enu_mps", "rates_radps")]
        assert len({id(v) for v in others}) == 3  # three arrays, none shared
        with pytest.raises(dataclasses.FrozenInstanceError):
            fast.t_s = 0.0  # type: ignore[misc]
        back = pickle.loads(pickle.dumps(fast))
        assert _bits(back) == _bits(fast) == _bits(copy.deepcopy(fast))
        assert _bits(dataclasses.replace(fast, t_s=1.0)) == _bits(dataclasses.replace(ref, t_s=1.0))
