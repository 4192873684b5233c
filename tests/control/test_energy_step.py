"""The compiled energy-controller tick gives the Python reference's bits.

``harness/control/_energy_step.c`` is a second implementation of
:meth:`EnergyController.update_reference` (the loops of ``controller``, ``longitudinal``,
``lateral``, ``disturbance``, ``reserve`` and the RCAM's terms). Two controllers, one compiled
and one on the reference, fly the same random sequence of measurements and references —
schedules in pitch and in altitude, calm and moving air, the stall polynomial, every filter,
integral, observer and reserve turned on in turn — and must agree exactly, output and state,
at every tick. A whole logged run must be byte-identical either way.
"""

import math
import os
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

import harness.compiled as compiled
from harness.control.controller import ControlOutput, EnergyController, TrimPoint
from harness.control.energy_step import EXTENSION
from harness.control.gains import EnergyGains
from harness.control.measure import Measurement
from harness.control.model import Surfaces
from harness.control.rcam import RcamModel
from harness.smooth.flight import FlightSample
from harness.world.limits import load_limits

ROOT = Path(__file__).resolve().parents[2]

# Skipped where no compiler built it (or HARNESS_PURE_PYTHON is set); a stale build fails.
_STATUS = compiled.statuses()[EXTENSION]
needs_extension = pytest.mark.skipif(
    not _STATUS.startswith(("compiled", "stale")), reason=f"the compiled step is {_STATUS}"
)


@pytest.fixture(autouse=True)
def _not_stale() -> None:
    assert not _STATUS.startswith("stale"), f"the compiled step is {_STATUS}"


_GAINS = {
    "default": EnergyGains(),
    "filters": EnergyGains(thrust_filter_tau_s=0.5, pitch_observer_tau_s=0.05),
    "full_reserve": EnergyGains(full_reserve_fraction=0.1, idle_reserve_fraction=0.2),
    "pitch_throttle": EnergyGains(
        throttle_pitch_mps2_per_rad=0.4, throttle_pitch_rate_mps2_per_radps=0.2
    ),
    "no_observers": EnergyGains(lateral_observer_tau_s=0.0, pitch_ki_ps3=0.0),
}


def _controllers(gains: EnergyGains) -> tuple[EnergyController, EnergyController]:
    model, limits = RcamModel(), load_limits("rcam")
    trim = TrimPoint(150.0, 0.909, 0.05, 0.05, Surfaces(-0.05, 0.0, 0.0, 0.08), (0.1, 0.0, 0.0))
    fast = EnergyController(model, limits, gains, trim)
    reference = EnergyController(model, limits, gains, trim, compiled=False)
    assert fast.compiled is not None and reference.compiled is None
    return fast, reference


def _nan_or(rng: np.random.Generator, p_nan: float, x: float) -> float:
    return math.nan if rng.random() < p_nan else x


def _tick(rng: np.random.Generator, k: int, schedule: str) -> tuple[Measurement, FlightSample]:
    u = rng.uniform
    moving = schedule != "calm" and rng.random() < 0.7
    m = Measurement(
        t_s=k / 60.0,
        airspeed_mps=u(70.0, 175.0),
        alpha_rad=u(-0.08, 0.3),  # past 14.5°: the stall polynomial
        beta_rad=u(-0.05, 0.05),
        roll_rad=u(-0.6, 0.6),
        pitch_rad=u(-0.3, 0.3),
        heading_rad=u(-4.0, 8.0),
        rates_radps=(u(-0.2, 0.2), u(-0.1, 0.1), u(-0.1, 0.1)),
        altitude_m=u(400.0, 5000.0),
        climb_rate_mps=u(-25.0, 25.0),
        density_kgm3=u(0.7, 1.225),
        gust_airspeed_mps=u(-3.0, 3.0) if moving else 0.0,
        gust_alpha_rad=u(-0.02, 0.02) if moving else 0.0,
        air_moving=moving,
        steady_up_mps=u(-1.0, 1.0) if moving else 0.0,
    )
    pitch = schedule == "pitch"
    altitude = u(400.0, 5000.0) if not pitch or rng.random() < 0.2 else math.nan
    ref = FlightSample(
        t_s=m.t_s,
        heading_rad=u(-4.0, 8.0),
        heading_rate_radps=u(-0.05, 0.05),
        heading_accel_radps2=u(-0.01, 0.01),
        roll_rad=u(-0.45, 0.45),
        roll_rate_radps=u(-0.05, 0.05),
        roll_accel_radps2=u(-0.02, 0.02),
        pitch_rad=u(-0.2, 0.2) if pitch else math.nan,
        pitch_rate_radps=u(-0.05, 0.05) if pitch else math.nan,
        pitch_accel_radps2=u(-0.02, 0.02) if pitch else math.nan,
        altitude_m=altitude,
        altitude_rate_mps=u(-15.0, 15.0) if not math.isnan(altitude) else math.nan,
        gamma_rad=_nan_or(rng, 0.2, u(-0.1, 0.1)),
        gamma_rate_radps=_nan_or(rng, 0.2, u(-0.01, 0.01)),
        gamma_accel_radps2=_nan_or(rng, 0.2, u(-0.01, 0.01)),
        airspeed_mps=u(80.0, 170.0),
        airspeed_rate_mps2=u(-1.0, 1.0),
    )
    return m, ref


def _bits(out: ControlOutput) -> list[str]:
    values = [*vars(out.surfaces).values(), *vars(out.demand).values(), *vars(out.pitch).values()]
    return [float(x).hex() for x in values]


def _reference_state(c: EnergyController) -> dict[str, float]:
    """The reference's integrals, filters and observers under the C step's state names."""
    loops, lat, pit = c.loops, c.observer, c.loops.pitch_observer

    state = {
        "LAST_ELEVATOR": c.last.elevator_rad,
        "SPEED_INTEGRAL": loops.speed_integral_m,
        "ALTITUDE_INTEGRAL": loops.altitude_integral_m_s,
        "PITCH_INTEGRAL": loops.pitch_integral_rad_s,
        "RESERVE_SURPLUS": loops.reserve_surplus_mps2,
        "ACCEL_FILTERED": loops.accel_filtered_mps2 or 0.0,
        "LOAD_FILTERED": loops.load_filtered_mps2 or 0.0,
    }
    for prefix, o in (("LAT", lat), ("PIT", pit)):
        state[f"{prefix}_EST_P"], state[f"{prefix}_EST_R"] = o.estimate_radps2
        if o.tau_s > 0.0:  # what the last tick asked for, if it was not saturated
            held = o._last
            state[f"{prefix}_HAS_LAST"] = 0.0 if held is None else 1.0
            if held is not None:
                names = ("P0", "R0", "PD", "RD")
                state.update({f"{prefix}_{n}": v for n, v in zip(names, held, strict=True)})
    return state


@needs_extension
@pytest.mark.parametrize("schedule", ["altitude", "pitch", "calm"])
@pytest.mark.parametrize("gains", sorted(_GAINS))
def test_the_compiled_tick_gives_the_reference_bits(gains: str, schedule: str) -> None:
    fast, reference = _controllers(_GAINS[gains])
    rng = np.random.default_rng(sorted(_GAINS).index(gains) * 10 + len(schedule))
    step = fast.compiled
    assert step is not None
    for k in range(400):
        m, ref = _tick(rng, k, schedule)
        dt = 1.0 / 60.0 if k % 7 else 0.0  # a zero-length tick: the observers skip it
        got, want = fast.update(m, ref, dt), reference.update(m, ref, dt)
        assert _bits(got) == _bits(want), f"tick {k}"
        assert fast.command(got.surfaces) == reference.command(want.surfaces)
        state = dict(zip(step.state_names, step.state, strict=True))
        for name, value in _reference_state(reference).items():
            assert float(state[name]).hex() == float(value).hex(), f"tick {k}: {name}"


@needs_extension
def test_an_error_is_python_s_error() -> None:
    """A zero airspeed: Python divides by zero in the RCAM's terms; so does the C step."""
    fast, reference = _controllers(EnergyGains())
    m, ref = _tick(np.random.default_rng(0), 0, "altitude")
    m = replace(m, airspeed_mps=0.0)
    with pytest.raises(ZeroDivisionError):
        reference.update(m, ref, 1 / 60)
    with pytest.raises(ZeroDivisionError):
        fast.update(m, ref, 1 / 60)


def test_the_reference_flies_when_asked_or_when_the_source_changed(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    monkeypatch.setenv(compiled.PURE_PYTHON_ENV, "1")
    assert compiled.statuses()[EXTENSION].startswith("off")
    monkeypatch.delenv(compiled.PURE_PYTHON_ENV)
    if compiled.extension(EXTENSION) is None:
        pytest.skip(f"the compiled step is {compiled.statuses()[EXTENSION]}")
    # An edited source: the extension no longer matches it, and is not used.
    edited = tmp_path / "_energy_step.c"
    edited.write_bytes((ROOT / "harness/control/_energy_step.c").read_bytes() + b"\n")
    monkeypatch.setitem(compiled.EXTENSIONS, EXTENSION, str(edited))
    assert compiled.statuses()[EXTENSION].startswith("stale")
    compiled.extension.cache_clear()
    try:
        with pytest.warns(UserWarning, match="stale"):
            assert compiled.extension(EXTENSION) is None
    finally:
        compiled.extension.cache_clear()


@needs_extension
def test_a_logged_run_is_byte_identical_compiled_or_not(tmp_path: Path) -> None:
    logs = {}
    for mode, pure in (("compiled", "0"), ("reference", "1")):
        env = {**os.environ, compiled.PURE_PYTHON_ENV: pure}
        out = tmp_path / f"{mode}.mcap"
        cmd = [sys.executable, "-m", "harness", "run", "ch4_s1", "--set", "duration_s=30",
               "--out", str(out)]  # fmt: skip
        done = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=300)
        assert done.returncode == 0, done.stderr
        logs[mode] = out.read_bytes()
    assert logs["compiled"] == logs["reference"]


@needs_extension
def test_the_measured_values_fly_as_the_measurement_does() -> None:
    """The energy pilot hands the compiled tick the measurement's values (no Measurement
    built): with the same noise draws, the same values and the same commands' bits."""
    from harness.pilots.energy_measure import ControllerSensors
    from harness.scenario.energy import NoiseSpec
    from harness.world.aircraft import Controls
    from harness.world.state import AircraftState

    noise = NoiseSpec(enabled=True, filter_tau_s=0.5)
    built = ControllerSensors(noise, np.random.default_rng(3), 10.0)
    values_only = ControllerSensors(noise, np.random.default_rng(3), 10.0)
    fast_a, _ = _controllers(EnergyGains())
    fast_b, _ = _controllers(EnergyGains())
    rng = np.random.default_rng(4)
    for k in range(300):
        m0, ref = _tick(rng, k, "altitude")
        s = AircraftState(
            t_s=m0.t_s,
            pos_enu_m=np.zeros(3),
            vel_enu_mps=np.array((rng.uniform(-5, 5), 150.0, m0.climb_rate_mps)),
            lat_deg=45.0,
            lon_deg=-73.0,
            alt_msl_m=m0.altitude_m,
            roll_rad=m0.roll_rad,
            pitch_rad=m0.pitch_rad,
            heading_rad=m0.heading_rad,
            rates_radps=np.array(m0.body_rates()),
            airspeed_mps=m0.airspeed_mps,
            alpha_rad=m0.alpha_rad,
            beta_rad=m0.beta_rad,
            controls=Controls(0.0, 0.0, 0.0, (0.5,)),
            climb_mps=m0.climb_rate_mps,
            density_kgm3=m0.density_kgm3,
            wind_enu_mps=np.array((rng.uniform(-8, 8), rng.uniform(-8, 8), 0.0)),
        )
        m = built.measure(s, 1 / 60)
        values = values_only.measure_values(s, 1 / 60)
        a = fast_a.update(m, ref, 1 / 60)
        b = fast_b.update_values(values, ref, 1 / 60)
        assert _bits(a) == _bits(b), f"tick {k}"
        # The step made b's ControlOutput itself: the same dataclasses, the same repr.
        assert type(b) is ControlOutput and type(b.surfaces) is type(b.demand) is Surfaces
        assert type(b.pitch) is type(a.pitch) and repr(b) == repr(a)


def test_the_package_lists_every_extension_the_build_compiles() -> None:
    """``harness.compiled.EXTENSIONS`` (what the harness loads and reports) names exactly the
    package's ``_*.c`` sources, which ``hatch_build.py`` compiles."""
    sources = sorted((ROOT / "harness").rglob("_*.c"))
    expected = {
        ".".join(p.relative_to(ROOT).with_suffix("").parts): p.relative_to(
            ROOT / "harness"
        ).as_posix()
        for p in sources
    }
    assert expected == compiled.EXTENSIONS
