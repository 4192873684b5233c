"""The per-tick frozen values' fast ``__init__`` (harness.values) builds what the dataclass's
own ``__init__`` builds, and the values stay frozen."""

import dataclasses
import math

import numpy as np
import pytest

from harness.control.controller import ControlOutput
from harness.control.measure import Measurement
from harness.control.model import FlightCondition, Surfaces
from harness.metrics.control import ControlSample
from harness.pilots.events import PilotTargets
from harness.smooth.flight import FlightSample
from harness.values import fast_init
from harness.world.aircraft import ControlCommand
from harness.world.state import AircraftState, Controls, kinematic_state


def _same(a: object, b: object) -> None:
    assert type(a) is type(b)
    for f in dataclasses.fields(a):  # type: ignore[arg-type]
        x, y = getattr(a, f.name), getattr(b, f.name)
        if isinstance(x, np.ndarray):
            assert np.array_equal(x, y)
        elif isinstance(x, float) and math.isnan(x):
            assert math.isnan(y)
        else:
            assert x == y, f.name


def _reference(cls: type, *args: object, **kwargs: object) -> object:
    """An instance built by the dataclass's own generated ``__init__``."""
    obj = object.__new__(cls)
    cls.__dataclass_init__(obj, *args, **kwargs)  # type: ignore[attr-defined]
    return obj


def test_fast_init_builds_what_the_dataclass_init_builds() -> None:
    state = kinematic_state(3.0, [10.0, 20.0, 300.0], [50.0, 5.0, -1.0])
    fields = {f.name: getattr(state, f.name) for f in dataclasses.fields(state)}
    _same(AircraftState(**fields), _reference(AircraftState, **fields))
    _same(Controls(0.1, 0.2, 0.3, (0.4, 0.5)), _reference(Controls, 0.1, 0.2, 0.3, (0.4, 0.5)))
    m_args = dict(t_s=1.0, airspeed_mps=150.0, alpha_rad=0.05, beta_rad=0.01, roll_rad=0.2,
                  pitch_rad=0.04, heading_rad=1.0, rates_radps=np.array([0.01, 0.02, 0.03]),
                  altitude_m=3000.0, climb_rate_mps=1.5, density_kgm3=0.9)  # fmt: skip
    fast, ref = Measurement(**m_args), _reference(Measurement, **m_args)
    _same(fast, ref)  # defaults, and the __post_init__'s cached rates and condition
    assert fast.euler_rates() == ref.euler_rates() and fast.condition() == ref.condition()
    s = FlightSample(*[0.1 * k for k in range(len(dataclasses.fields(FlightSample)))])
    _same(s, _reference(FlightSample, *[0.1 * k for k in range(len(dataclasses.fields(s)))]))
    _same(Surfaces(0.1, 0.2, 0.3, 0.4), _reference(Surfaces, 0.1, 0.2, 0.3, 0.4))
    cmd = ControlCommand(0.1, -0.2, 0.0, 0.7)
    assert cmd == _reference(ControlCommand, 0.1, -0.2, 0.0, 0.7) and hash(cmd) == hash(
        _reference(ControlCommand, 0.1, -0.2, 0.0, 0.7)
    )


def test_the_fast_values_stay_frozen_and_replaceable() -> None:
    cmd = ControlCommand(0.1, -0.2, 0.0, 0.7)
    with pytest.raises(dataclasses.FrozenInstanceError):
        cmd.throttle_norm = 1.0  # type: ignore[misc]
    state = kinematic_state(0.0, [0.0, 0.0, 100.0], [0.0, 50.0, 0.0])
    with pytest.raises(dataclasses.FrozenInstanceError):
        state.t_s = 1.0  # type: ignore[misc]
    assert dataclasses.replace(state, t_s=2.0).t_s == 2.0
    with pytest.raises(TypeError, match="missing"):
        Surfaces(0.1, 0.2)  # type: ignore[call-arg]


def test_every_per_tick_value_has_the_fast_init() -> None:
    for cls in (AircraftState, Controls, ControlCommand, PilotTargets, FlightCondition, Surfaces,
                FlightSample, Measurement, ControlOutput, ControlSample):  # fmt: skip
        assert hasattr(cls, "__dataclass_init__"), cls.__qualname__


def test_fast_init_refuses_what_it_does_not_cover() -> None:
    @dataclasses.dataclass
    class Mutable:
        x: float

    with pytest.raises(TypeError, match="frozen"):
        fast_init(Mutable)

    @dataclasses.dataclass(frozen=True, kw_only=True)
    class KwOnly:
        x: float

    with pytest.raises(TypeError, match="keyword-only"):
        fast_init(KwOnly)


def test_defaults_and_factories_are_kept() -> None:
    @fast_init
    @dataclasses.dataclass(frozen=True)
    class V:
        a: float
        b: float = 2.0
        c: list[int] = dataclasses.field(default_factory=list)
        d: float = dataclasses.field(init=False, default=4.0)

    v = V(1.0)
    assert (v.a, v.b, v.c, v.d) == (1.0, 2.0, [], 4.0)
    assert V(1.0).c is not V(1.0).c
    assert V(1.0, 3.0, [1]) == V(a=1.0, b=3.0, c=[1])


def test_a_compiled_step_is_refused_a_class_it_would_make_wrongly() -> None:
    """compiled_layout refuses what a compiled step cannot make as the class's own __init__
    does (fields out of order, a __post_init__, a class that is not a frozen dataclass), and
    gives slot descriptors for slots and names for a __dict__."""
    from dataclasses import dataclass

    from harness.values import compiled_layout

    @dataclass(frozen=True, slots=True)
    class Slotted:
        a: float
        b: float

    @dataclass(frozen=True)
    class Plain:
        a: float
        b: float

    @dataclass(frozen=True)
    class Checked:
        a: float

        def __post_init__(self) -> None:
            pass

    @dataclass
    class Mutable:
        a: float

    assert compiled_layout(Plain, ("a", "b")) == (Plain, ("a", "b"))
    cls, fields = compiled_layout(Slotted, ("a", "b"))
    assert cls is Slotted and fields == (Slotted.__dict__["a"], Slotted.__dict__["b"])
    for bad, names in ((Plain, ("b", "a")), (Checked, ("a",)), (Mutable, ("a",)), (int, ())):
        with pytest.raises(RuntimeError, match="cannot make"):
            compiled_layout(bad, names)
