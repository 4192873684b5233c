"""The compiled separation sample gives the float pair tracker's bits.

``harness/metrics/_separation_step.c`` is :meth:`harness.metrics.pair_tracker._PairTracker
.update` in one call. Both trackers take the same samples — curved, noisy encounters through
the loss threshold, NMAC, DO-365 and small-UAS well clear, level and crossing vertically,
co-moving pairs, repeated times, coincident aircraft — and must give the same summary, bit
for bit (``float.hex``: −0.0 is not 0.0). States whose vectors are lists, float32 arrays or
strided views go through the step's generic path and must give the same bits too.
"""

import importlib
import math
from dataclasses import astuple
from types import SimpleNamespace

import numpy as np
import pytest

import harness.compiled as compiled
from harness.metrics.pair_summary import MANNED_NMAC, NmacVolume
from harness.metrics.pair_tracker import SEPARATION_STEP, _CompiledPairTracker, _PairTracker
from harness.metrics.separation import SeparationMonitor
from harness.world.state import kinematic_state

_STATUS = compiled.statuses()[SEPARATION_STEP]
pytestmark = pytest.mark.skipif(
    not _STATUS.startswith(("compiled", "stale")), reason=f"the compiled step is {_STATUS}"
)


def _bits(x: object) -> object:
    if isinstance(x, float):
        return x.hex()
    if isinstance(x, tuple):
        return tuple(_bits(v) for v in x)
    return x


def _pair(
    loss_m: float = 1852.0, nmac: NmacVolume = MANNED_NMAC
) -> tuple[_PairTracker, _CompiledPairTracker]:
    module = importlib.import_module(SEPARATION_STEP)
    plain = _PairTracker("a", "b", loss_m, nmac)
    return plain, _CompiledPairTracker("a", "b", loss_m, nmac, module)


def _encounter(rng: np.random.Generator, kind: str) -> list[tuple[object, object]]:
    """Samples of one random encounter, 40 s through its closest approach: (state of a,
    state of b) per tick."""
    miss = rng.choice([0.0, 50.0, 300.0, 900.0, 3000.0])
    p_a = rng.normal(0, 200, 3) + np.array([0.0, 0.0, 1000.0])
    p_b = p_a + np.array([miss, 6000.0, rng.choice([0.0, 20.0, -60.0, 200.0])])
    v_a = rng.normal([0, 120, 0], [3, 15, 0.5])
    v_b = v_a.copy() if kind == "co-moving" else -v_a + rng.normal(0.0, 2.0, 3)
    climb = rng.normal(0.0, 3.0) if kind == "crossing" else 0.0
    turn = rng.normal(0.0, 0.002)
    dt = rng.choice([0.05, 1 / 60, 0.1, 0.7])
    out = []
    for k in range(math.ceil(40.0 / dt) * (3 if kind == "repeats" else 1)):
        t = k * dt if kind != "repeats" else (k // 3) * dt
        c, s = math.cos(turn * t), math.sin(turn * t)
        va = np.array([c * v_a[0] - s * v_a[1], s * v_a[0] + c * v_a[1], v_a[2] + climb])
        pa = p_a + va * t + rng.normal(0.0, 0.5, 3)
        pb = p_b + v_b * t if kind != "coincident" else pa.copy()
        sa = kinematic_state(t, pa, va, alt_msl_m=float(pa[2]) + rng.normal(0.0, 0.2))
        sb = kinematic_state(t, pb, v_b, alt_msl_m=float(pb[2]))
        out.append((sa, sb))
    return out


@pytest.mark.parametrize("kind", ["level", "crossing", "co-moving", "repeats", "coincident"])
def test_the_compiled_sample_gives_the_float_trackers_bits(kind: str) -> None:
    rng = np.random.default_rng(hash(kind) % 2**32)
    events = {"nmac": 0, "lowc": 0, "lowc_small_uas": 0, "lost": 0}
    for _ in range(25):
        nmac = NmacVolume(rng.choice([152.4, 500.0]), rng.choice([30.48, 100.0]), "test")
        plain, fast = _pair(float(rng.choice([500.0, 1852.0])), nmac)
        for sa, sb in _encounter(rng, kind):
            plain.update(sa, sb)
            fast.update(sa, sb)
        want, got = plain.summary(), fast.summary()
        assert _bits(astuple(got)) == _bits(astuple(want))
        events["nmac"] += want.nmac
        events["lowc"] += want.lowc
        events["lowc_small_uas"] += want.lowc_small_uas
        events["lost"] += want.time_lost_s > 0.0
    if kind in ("level", "crossing"):  # the comparison went through every judgement
        assert min(events.values()) > 0, events


def test_vectors_that_are_not_float64_arrays_give_the_same_bits() -> None:
    rng = np.random.default_rng(5)
    plain, fast = _pair()
    for sa, sb in _encounter(rng, "level"):
        plain.update(sa, sb)
        # The same values as lists, a strided float64 view and a float32 array's doubles.
        pos = np.empty(6)
        pos[::2] = sb.pos_enu_m
        a = SimpleNamespace(
            t_s=sa.t_s, pos_enu_m=sa.pos_enu_m.tolist(), alt_msl_m=sa.alt_msl_m,
            vel_enu_mps=tuple(sa.vel_enu_mps.tolist()),
        )  # fmt: skip
        b = SimpleNamespace(
            t_s=sb.t_s, pos_enu_m=pos[::2], alt_msl_m=sb.alt_msl_m,
            vel_enu_mps=sb.vel_enu_mps.astype(np.float32).astype(np.float64)[::1],
        )  # fmt: skip
        fast.update(a, b)
    want = plain.summary()
    # b's velocity went through float32: only the well-clear figures may differ; the minima
    # and CPA depend on positions alone.
    got = fast.summary()
    assert _bits((got.min_3d_m, got.t_min_3d_s, got.cpa_a_enu_m, got.cpa_b_enu_m)) == _bits(
        (want.min_3d_m, want.t_min_3d_s, want.cpa_a_enu_m, want.cpa_b_enu_m)
    )


def test_a_vector_of_the_wrong_length_is_an_error_not_a_guess() -> None:
    _, fast = _pair()
    a = SimpleNamespace(t_s=0.0, pos_enu_m=[0.0, 0.0], alt_msl_m=0.0, vel_enu_mps=[0.0] * 3)
    b = SimpleNamespace(t_s=0.0, pos_enu_m=[1.0, 0.0, 0.0], alt_msl_m=0.0, vel_enu_mps=[0.0] * 3)
    with pytest.raises(ValueError, match="3 floats"):
        fast.update(a, b)


def test_runs_use_the_compiled_sample_where_it_is_built() -> None:
    monitor = SeparationMonitor(["own", "a", "b"], "own")
    compiled_pairs = [p for p in monitor._pairs if isinstance(p, _CompiledPairTracker)]
    assert len(compiled_pairs) == 2 == len(monitor.summaries())
