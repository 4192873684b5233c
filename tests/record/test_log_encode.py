"""The compiled Foxglove messages are the SDK's bytes.

``harness/record/_log_encode.c`` writes each aircraft's ``LocationFix`` and the
``FrameTransforms`` of all of them without the foxglove SDK's message objects. Over random
states — ordinary flight, zeros of either sign (proto3 leaves them out), NaN and infinities,
extreme magnitudes, frame ids in and out of ASCII, stamps at the edges of a uint32 second,
position vectors as float64 arrays, strided views, float32 arrays and lists — both paths must
give the same bytes, and refuse the same out-of-range stamps.
"""

import math
from dataclasses import replace

import numpy as np
import pytest

import harness.compiled as compiled
from harness.record import channels as ch
from harness.record.foxglove_encode import (
    LOG_ENCODE,
    frame_transforms,
    frame_transforms_reference,
    location_fix,
    location_fix_reference,
)
from harness.world.state import AircraftState, kinematic_state

_STATUS = compiled.statuses()[LOG_ENCODE]
pytestmark = pytest.mark.skipif(
    not _STATUS.startswith(("compiled", "stale")), reason=f"the compiled encoder is {_STATUS}"
)

_SPECIAL = [0.0, -0.0, math.nan, math.inf, -math.inf, 5e-324, 1.7976931348623157e308, -1e-300]


def _value(rng: np.random.Generator, scale: float) -> float:
    if rng.random() < 0.2:
        return float(rng.choice(_SPECIAL))
    return float(rng.normal(0.0, scale))


def _state(rng: np.random.Generator) -> AircraftState:
    s = kinematic_state(float(rng.uniform(0.0, 1e4)), [0.0, 0.0, 0.0], [1.0, 150.0, 0.0])
    pos = np.array([_value(rng, 2e4), _value(rng, 2e4), _value(rng, 3e3)])
    kind = rng.integers(0, 4)
    vector: object = pos
    if kind == 1:
        vector = np.repeat(pos, 2)[::2]  # a strided view
    elif kind == 2:
        with np.errstate(over="ignore"):  # 1.8e308 is inf as a float32
            vector = pos.astype(np.float32)
    elif kind == 3:
        vector = pos.tolist()
    return replace(
        s,
        pos_enu_m=vector,
        lat_deg=_value(rng, 60.0),
        lon_deg=_value(rng, 120.0),
        alt_msl_m=_value(rng, 3e3),
        heading_rad=_value(rng, 3.0),
        pitch_rad=_value(rng, 0.3),
        roll_rad=_value(rng, 0.5),
    )


def _stamp(rng: np.random.Generator) -> int:
    if rng.random() < 0.1:
        edges = [0, 1, 999_999_999, 1_000_000_000, (2**32 - 1) * 10**9 + 999_999_999]
        return int(rng.choice(edges))
    return ch.LOG_EPOCH_NS + int(rng.integers(0, 10**13))


@pytest.mark.parametrize("seed", range(3))
def test_the_compiled_messages_are_the_sdks_bytes(seed: int) -> None:
    assert not _STATUS.startswith("stale"), f"the compiled encoder is {_STATUS}"
    rng = np.random.default_rng(seed)
    names = ["uav_b", "aircraft_a", "", "intrus-é", "機", "x" * 300]
    for _ in range(300):
        t_ns = _stamp(rng)
        s = _state(rng)
        frame_id = str(rng.choice(names))
        assert location_fix(t_ns, frame_id, s) == location_fix_reference(t_ns, frame_id, s)
        states = {str(n): _state(rng) for n in rng.choice(names, int(rng.integers(0, 4)), False)}
        try:
            want = frame_transforms_reference(t_ns, states)
        except ValueError:  # an infinite angle: math.cos refuses it, and so does the C
            with pytest.raises(ValueError, match="math domain error"):
                frame_transforms(t_ns, states)
            continue
        assert frame_transforms(t_ns, states) == want


@pytest.mark.parametrize("t_ns", [-1, 2**32 * 10**9, 10**30])
def test_a_stamp_out_of_range_is_refused_by_both(t_ns: int) -> None:
    s = kinematic_state(1.0, [1.0, 2.0, 3.0], [0.0, 100.0, 0.0])
    for encode in (location_fix, location_fix_reference):
        with pytest.raises(OverflowError):
            encode(t_ns, "a", s)
    for transforms in (frame_transforms, frame_transforms_reference):
        with pytest.raises(OverflowError):
            transforms(t_ns, {"a": s})
