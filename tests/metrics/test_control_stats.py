"""The compiled control-statistics tick gives the reference's bits.

``harness/metrics/_control_stats.c`` is :func:`~harness.pilots.energy_report.control_sample`
followed by :meth:`ControlMonitor.update` in one call. Two monitors, one fed by the compiled
tick and one by the reference, take the same random ticks — saturated and not, NaN demands
and altitude references (skipped), the heading settled and not, throttles as angles and not,
both models' throttle maps — and must give the same roll rates and the same summary, bit for
bit.
"""

import math
from dataclasses import astuple

import numpy as np
import pytest

import harness.compiled as compiled
from harness.control.aerosonde import AerosondeModel
from harness.control.controller import ControlOutput
from harness.control.longitudinal import PitchReference
from harness.control.model import Surfaces
from harness.control.rcam import RcamModel
from harness.metrics.control import CONTROL_STATS, ControlMonitor
from harness.pilots.energy_report import record_tick
from harness.smooth.flight import FlightSample
from harness.world.aircraft import Controls
from harness.world.state import AircraftState

_STATUS = compiled.statuses()[CONTROL_STATS]
pytestmark = pytest.mark.skipif(
    not _STATUS.startswith(("compiled", "stale")), reason=f"the compiled tick is {_STATUS}"
)


def _maybe_nan(rng: np.random.Generator, x: float, p: float = 0.05) -> float:
    return math.nan if rng.random() < p else x


@pytest.mark.parametrize("model", [RcamModel(), AerosondeModel()], ids=["rcam", "aerosonde"])
def test_the_compiled_tick_gives_the_reference_bits(model: object) -> None:
    assert not _STATUS.startswith("stale"), f"the compiled tick is {_STATUS}"
    rng = np.random.default_rng(7)
    u = rng.uniform
    fast, reference = ControlMonitor("uav", "rcam", 60.0), ControlMonitor("uav", "rcam", 60.0)
    reference.compiled_tick = None
    assert fast.compiled_tick is not None
    angle = isinstance(model, RcamModel)
    for k in range(3000):
        s = AircraftState(
            t_s=k / 60.0,
            pos_enu_m=np.zeros(3),
            vel_enu_mps=np.zeros(3),
            lat_deg=0.0,
            lon_deg=0.0,
            alt_msl_m=u(500.0, 3500.0),
            roll_rad=u(-0.6, 0.6),
            pitch_rad=u(-0.3, 0.3),
            heading_rad=u(0.0, 2 * math.pi),
            rates_radps=np.array((u(-0.1, 0.1), u(-0.1, 0.1), u(-0.1, 0.1))),
            airspeed_mps=u(100.0, 170.0),
            alpha_rad=0.0,
            beta_rad=0.0,
            controls=Controls(0.0, 0.0, 0.0, (0.5,)),
        )
        heading = u(0.0, 2 * math.pi)
        target = heading + (u(-0.001, 0.001) if rng.random() < 0.5 else u(-1.0, 1.0))
        ref = FlightSample(
            s.t_s, heading, 0.0, 0.0, u(-0.4, 0.4), u(-0.05, 0.05), 0.0, math.nan, math.nan,
            math.nan, _maybe_nan(rng, u(500.0, 3500.0), 0.3), 0.0, 0.0, 0.0, 0.0, 150.0, 0.0,
        )  # fmt: skip
        demand = Surfaces(
            _maybe_nan(rng, u(-0.5, 0.3)), u(-0.5, 0.5), u(-0.5, 0.5), _maybe_nan(rng, u(0, 0.2))
        )
        clipped = [float(np.clip(x, -0.3, 0.2)) if x == x else 0.0 for x in astuple(demand)]
        surfaces = demand if rng.random() < 0.5 else Surfaces(*clipped)
        out = ControlOutput(surfaces, demand, PitchReference(u(-0.2, 0.2), 0.0, 0.0))
        args = (s, ref, out, target, u(0.0, 60.0), angle, model)
        got, want = record_tick(fast, *args), record_tick(reference, *args)  # type: ignore[arg-type]
        assert got.hex() == want.hex(), f"tick {k}"
    a, b = fast.summary(), reference.summary()
    assert a.samples == b.samples == 3000
    for name, x in vars(a).items():
        y = getattr(b, name)
        assert (repr(x) if not isinstance(x, float) else x.hex()) == (
            repr(y) if not isinstance(y, float) else y.hex()
        ), name
    assert 0.0 < a.saturated_fraction < 1.0 and a.settled_heading_error_deg > 0.0
