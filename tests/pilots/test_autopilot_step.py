"""The compiled autopilot law gives :meth:`Autopilot.update_reference`'s bits.

Two autopilots, one compiled and one on the reference, fly the same random sequence of
states (banked, climbing, slow and fast, headings across north) while their targets change
(turns either way, climbs, descents, speed changes, an outside heading and altitude followed):
every command and every integrator must agree exactly at every tick.
"""

import math

import numpy as np
import pytest

import harness.compiled as compiled
from harness.pilots.autopilot import AUTOPILOT_STEP, Autopilot
from harness.world.aircraft import ControlCommand, Controls, TrimResult
from harness.world.state import AircraftState

_STATUS = compiled.statuses()[AUTOPILOT_STEP]
pytestmark = pytest.mark.skipif(
    not _STATUS.startswith(("compiled", "stale")), reason=f"the compiled law is {_STATUS}"
)


def _state(rng: np.random.Generator, t: float) -> AircraftState:
    u = rng.uniform
    v = u(0.5, 250.0)  # below 1 m/s too: max(V, 1)
    return AircraftState(
        t_s=t,
        pos_enu_m=np.array((u(-1e4, 1e4), u(-1e4, 1e4), u(100.0, 9000.0))),
        vel_enu_mps=np.array((u(-200, 200), u(-200, 200), u(-20, 20))),
        lat_deg=45.0,
        lon_deg=-73.0,
        alt_msl_m=u(100.0, 9000.0),
        roll_rad=u(-0.8, 0.8),
        pitch_rad=u(-0.3, 0.3),
        heading_rad=u(0.0, 2 * math.pi),
        rates_radps=np.array((u(-0.3, 0.3), u(-0.1, 0.1), u(-0.1, 0.1))),
        airspeed_mps=v,
        alpha_rad=u(-0.05, 0.2),
        beta_rad=u(-0.05, 0.05),
        controls=Controls(0.0, 0.0, 0.0, (0.5,)),
        climb_mps=u(-30.0, 30.0) if rng.random() < 0.9 else None,
        density_kgm3=1.0,
        wind_enu_mps=np.zeros(3),
    )


def _bits(c: ControlCommand) -> list[str]:
    return [c.aileron_norm.hex(), c.elevator_norm.hex(), c.rudder_norm.hex(),
            c.throttle_norm.hex()]  # fmt: skip


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_the_compiled_law_gives_the_reference_bits(seed: int) -> None:
    assert not _STATUS.startswith("stale"), f"the compiled law is {_STATUS}"
    rng = np.random.default_rng(seed)
    trim = TrimResult(pitch_trim_norm=0.0, throttle_norm=0.62, pitch_rad=0.03, alpha_rad=0.03)
    start = _state(rng, 0.0)
    fast, reference = Autopilot(trim, start), Autopilot(trim, start)
    reference._law = None  # the Python law
    assert fast._law is not None
    t = 0.0
    for k in range(1500):
        if k % 150 == 0:  # new targets, the same for both
            heading, rate = rng.uniform(0, 2 * math.pi), math.radians(rng.uniform(0.5, 3))
            turn = int(rng.integers(-1, 2))
            alt, vs = rng.uniform(500, 8000), rng.uniform(2, 15)
            speed, accel = rng.uniform(60, 230), rng.uniform(0.2, 1.5)
            for ap in (fast, reference):
                ap.set_heading(heading, rate, turn)
                ap.set_altitude(alt, vs)
                ap.set_airspeed(speed, accel)
                if k == 900:
                    ap.follow_heading(heading, 0.01, heading + 0.3)
                    ap.follow_altitude(alt, 1.0, alt + 50.0)
        t += 1.0 / 60.0 if k % 11 else 0.0  # a repeated time: dt = 0
        s = _state(rng, t)
        assert _bits(fast.update(s)) == _bits(reference.update(s)), f"tick {k}"
        assert [x.hex() for x in fast.integrals()] == [x.hex() for x in reference.integrals()], (
            f"tick {k}"
        )
        assert fast.targets() == reference.targets()
    assert any(abs(x) > 0 for x in fast.integrals())
