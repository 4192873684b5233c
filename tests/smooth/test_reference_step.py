"""The compiled reference evaluation gives the Python reference's bits.

``harness/smooth/_reference_step.c`` evaluates :meth:`ScalarReference.at` (the started
components' :meth:`Component.at`, summed in order) and :meth:`FlightReference.at`
(:func:`flight_sample`). Random references — steps and slope changes of every size and
settling time, with and without pitch or altitude schedules, evaluated before, during and
long after their components — must give the same bits either way.
"""

import math

import numpy as np
import pytest

import harness.compiled as compiled
from harness.smooth.basis import Component, Shape
from harness.smooth.flight import FlightReference, FlightSample
from harness.smooth.limits import HeadingLimits
from harness.smooth.reference import REFERENCE_STEP, ScalarReference

_STATUS = compiled.statuses()[REFERENCE_STEP]
pytestmark = pytest.mark.skipif(
    not _STATUS.startswith(("compiled", "stale")), reason=f"the compiled step is {_STATUS}"
)


def _reference(rng: np.random.Generator, initial: float, scale: float) -> ScalarReference:
    t0s = np.sort(rng.uniform(0.0, 400.0, int(rng.integers(0, 7))))
    comps = tuple(
        Component(
            Shape.STEP if rng.random() < 0.6 else Shape.SLOPE,
            float(t0),
            float(rng.normal(0.0, scale)),
            float(rng.uniform(0.5, 120.0)),
        )
        for t0 in t0s
    )
    return ScalarReference(initial, comps, "x")


def _hex(values: object) -> list[str]:
    return [float(x).hex() for x in values]  # type: ignore[attr-defined]


@pytest.mark.parametrize("seed", range(4))
def test_the_compiled_evaluation_gives_the_reference_bits(seed: int) -> None:
    assert not _STATUS.startswith("stale"), f"the compiled step is {_STATUS}"
    rng = np.random.default_rng(seed)
    for _ in range(40):
        flight = FlightReference(
            airspeed=_reference(rng, 150.0, 5.0),
            heading=_reference(rng, float(rng.uniform(0, 6.3)), 0.8),
            pitch=_reference(rng, 0.05, 0.05) if rng.random() < 0.3 else None,
            altitude=_reference(rng, 3000.0, 200.0) if rng.random() < 0.6 else None,
        )
        for t in [0.0, *rng.uniform(0.0, 900.0, 60).tolist()]:
            for ref in (flight.airspeed, flight.heading, flight.pitch, flight.altitude):
                if ref is not None:
                    assert _hex(ref.at(t)) == _hex(ref.at_reference(t))
            got, want = flight.at(t), flight.at_reference(t)
            assert isinstance(got, FlightSample)
            assert _hex(vars(got).values()) == _hex(vars(want).values()), t


def test_the_compiled_sample_is_the_dataclass_the_reference_builds() -> None:
    """The FlightSample the extension makes itself is the one ``FlightSample(...)`` makes:
    frozen and hashable, the same repr and fields (in order), and it pickles (its NaN
    fields make no two samples equal, as for the reference's)."""
    import dataclasses
    import pickle

    flight = FlightReference(
        airspeed=ScalarReference(150.0, (Component(Shape.STEP, 1.0, 5.0, 20.0),), "v"),
        heading=ScalarReference(1.0, (Component(Shape.STEP, 2.0, 0.5, 30.0),), "psi"),
        altitude=ScalarReference(3000.0, (), "h"),
    )
    got, want = flight.at(10.0), flight.at_reference(10.0)
    assert type(got) is FlightSample and repr(got) == repr(want)
    assert isinstance(hash(got), int)
    assert list(vars(got)) == [f.name for f in dataclasses.fields(FlightSample)]
    with pytest.raises(dataclasses.FrozenInstanceError):
        got.t_s = 0.0  # type: ignore[misc]
    assert repr(pickle.loads(pickle.dumps(got))) == repr(want)


def test_no_component_started_gives_the_initial_value() -> None:
    ref = ScalarReference(3000.0, (Component(Shape.STEP, 10.0, 100.0, 30.0),), "altitude_m")
    assert ref.at(5.0) == ref.at_reference(5.0) == (3000.0, 0.0, 0.0, 0.0)
    assert math.isclose(ref.at(500.0)[0], 3100.0)


def _numpy_exp_is_libm() -> bool:
    """numpy's float64 exp gives the C library's bits (it does unless numpy dispatches its
    own AVX-512 exp), on a probe of a million arguments over the references' range."""
    x = np.random.default_rng(0).uniform(-60.0, 0.0, 1_000_000)
    return bool(np.array_equal(np.exp(x), np.array([math.exp(v) for v in x.tolist()])))


@pytest.mark.parametrize("seed", range(4))
def test_the_compiled_array_evaluation_gives_the_numpy_bits(seed: int) -> None:
    """ScalarReference.eval (compiled, the C library's exp) against eval_reference (numpy)
    over time grids before, across and long after the components, with the grid's own edge
    cases: the same bits wherever numpy's exp is the C library's."""
    assert not _STATUS.startswith("stale"), f"the compiled step is {_STATUS}"
    if not _numpy_exp_is_libm():
        pytest.fail(
            "numpy's exp differs from the C library's here: the compiled evaluation "
            "cannot give numpy's bits; set HARNESS_PURE_PYTHON=1 for byte-identical logs"
        )
    rng = np.random.default_rng(100 + seed)
    for _ in range(60):
        ref = _reference(rng, float(rng.normal(0.0, 100.0)), float(rng.choice([0.01, 1.0, 500.0])))
        start = float(rng.uniform(-50.0, 500.0))
        grids = [
            start + np.arange(0.0, float(rng.uniform(0.0, 900.0)), float(rng.uniform(0.01, 2.0))),
            np.array([c.t0_s for c in ref.components] + [math.nan, -1e300, 1e300]),
            rng.uniform(-100.0, 2000.0, 37)[::3],  # not contiguous
            np.array([]),
        ]
        for t in grids:
            got, want = ref.eval(t), ref.eval_reference(t)
            for name in ("t_s", "value", "rate", "accel", "jerk"):
                assert _hex(getattr(got, name)) == _hex(getattr(want, name)), name
    scalar = ScalarReference(1.0, (Component(Shape.STEP, 2.0, 3.0, 4.0),), "x")
    assert _hex(scalar.eval(5.0).value) == _hex(scalar.eval_reference(5.0).value)


def _limits(rng: np.random.Generator) -> HeadingLimits:
    return HeadingLimits(
        airspeed_mps=float(rng.uniform(20.0, 250.0)),
        heading_rate_max_rps=float(rng.uniform(0.01, 0.2)) if rng.random() < 0.7 else None,
        roll_max_rad=float(rng.uniform(0.2, 0.6)) if rng.random() < 0.5 else None,
        roll_rate_max_rps=float(rng.uniform(0.02, 0.3)) if rng.random() < 0.8 else None,
    )


def _heading_case(
    rng: np.random.Generator,
) -> tuple[ScalarReference, HeadingLimits, list[np.ndarray]]:
    """A random heading reference, its limits, and time grids to check it on: one across
    and after its components, one sample, and one with NaN in it."""
    ref = _reference(rng, float(rng.uniform(0.0, 6.3)), float(rng.choice([0.05, 0.8, 3.0])))
    limits = _limits(rng)
    start = float(rng.uniform(-20.0, 400.0))
    grids = [
        start + np.arange(0.0, float(rng.uniform(0.1, 600.0)), float(rng.uniform(0.01, 1.0))),
        np.array([start]),
        np.array([start, math.nan, start + 1.0]),
    ]
    return ref, limits, grids


@pytest.mark.parametrize("seed", range(3))
def test_the_compiled_worst_use_of_the_limits_is_numpys(seed: int) -> None:
    """HeadingLimits.max_ratio (compiled: the evaluation and the ratios in one pass) against
    ``float(np.max(limits.ratios(ref.eval(t))))``: the same bits, over random references,
    limits with and without each bound, and grids with NaN in them."""
    assert not _STATUS.startswith("stale"), f"the compiled step is {_STATUS}"
    if not _numpy_exp_is_libm():
        pytest.fail("numpy's exp differs from the C library's here (see above)")
    rng = np.random.default_rng(200 + seed)
    for _ in range(80):
        ref, limits, grids = _heading_case(rng)
        for t in grids:
            want = float(np.max(limits.ratios(ref.eval_reference(t))))
            assert limits.max_ratio(ref, t).hex() == want.hex()
    with pytest.raises(ValueError, match="zero-size"):
        _limits(rng).max_ratio(ref, np.array([]))


def test_the_compiled_keep_check_answers_as_the_worst_use_does() -> None:
    """HeadingLimits.keeps (compiled: samples in order, stopping at the first over the use)
    against ``max_ratio(ref, t) <= use`` over random references and limits, uses on either
    side of the worst and at it exactly, grids with NaN in them; an empty grid refused."""
    assert not _STATUS.startswith("stale"), f"the compiled step is {_STATUS}"
    rng = np.random.default_rng(300)
    answers = set()
    for _ in range(150):
        ref, limits, grids = _heading_case(rng)
        for t in grids:
            worst = limits.max_ratio(ref, t)
            for use in (0.999, worst, math.nextafter(worst, 0.0), 0.5 * worst, 2.0 * worst):
                got = limits.keeps(ref, t, use)
                assert got is (worst <= use)
                answers.add(got)
    assert answers == {True, False}
    with pytest.raises(ValueError, match="zero-size"):
        _limits(rng).keeps(ref, np.array([]), 0.999)


def test_the_keep_check_looks_past_a_cancellation_of_two_turns() -> None:
    """Two turns the opposite way round whose rates cancel at the grid's start: the sum's
    rate then grows as the quicker one settles, so no tail bound may end the check there
    (the bound adds the components' magnitudes; a bound on the sum would pass it), and the
    check answers as the worst use does on either side of it."""
    quick, slow = Component(Shape.STEP, 0.0, 1.0, 10.0), Component(Shape.STEP, 0.0, -0.12, 20.0)
    ref = ScalarReference(0.0, (quick, slow), "heading_rad")
    lo, hi = 9.0, 15.0  # past both rates' peaks (ω τ ≥ 2.5), the rates cancelling between
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if ref.eval(np.array([mid])).rate[0] > 0.0 else (lo, mid)
    t = lo + np.arange(0.0, 30.0, 1e-4)
    limits = HeadingLimits(150.0, math.radians(2.0), None, None)
    ratios = limits.ratios(ref.eval_reference(t))
    assert ratios[:32].max() < 0.01 * ratios.max()  # a cancellation, then a growing rate
    worst = float(ratios.max())
    for use in (0.5 * worst, math.nextafter(worst, 0.0), worst):
        assert limits.keeps(ref, t, use) is (worst <= use)


def _numpy_sin_is_libm() -> bool:
    """numpy's float64 sine gives the C library's bits (probe over the courses' range)."""
    x = np.random.default_rng(1).uniform(-8.0, 8.0, 1_000_000)
    return bool(np.array_equal(np.sin(x), np.array([math.sin(v) for v in x.tolist()])))


@pytest.mark.parametrize("seed", range(3))
def test_the_compiled_turn_drift_gives_numpys_bits(seed: int) -> None:
    """PredictedCourse.turn_drift_m (compiled: the course and numpy's pairwise sum in one
    pass) against turn_drift_reference_m (numpy) over random references, airspeeds, angles
    of attack, horizons and steps (sums of 1 to 4 000 samples): the same bits."""
    from harness.pilots.follower import PredictedCourse
    from harness.plan.dgg.track import turn_drift_reference_m

    assert not _STATUS.startswith("stale"), f"the compiled step is {_STATUS}"
    if not (_numpy_exp_is_libm() and _numpy_sin_is_libm()):
        pytest.fail("numpy's exp or sine differs from the C library's here")
    rng = np.random.default_rng(400 + seed)
    for _ in range(60):
        ref = _reference(rng, float(rng.uniform(0.0, 6.3)), float(rng.choice([0.05, 0.8, 3.0])))
        course = PredictedCourse(ref, float(rng.uniform(1.0, 250.0)), float(rng.uniform(-0.2, 0.3)))
        step = float(rng.choice([0.25, 0.1, 1.0, 0.37]))
        horizon = float(rng.choice([600.0, step, 7.0 * step, 129.0 * step, 3.3, 1000.0]))
        t_s = float(rng.uniform(-30.0, 500.0))
        speed, psi_i = float(rng.uniform(0.0, 260.0)), float(rng.uniform(-4.0, 4.0))
        got = course.turn_drift_m(t_s, horizon, step, speed, psi_i)
        want = turn_drift_reference_m(t_s, speed, psi_i, course, horizon, step)
        assert got.hex() == want.hex()


def test_superposing_with_the_compiled_keep_check_gives_the_same_reference() -> None:
    """A step superposed on a turn under way, with the compiled keep check and without it:
    the same stretched components (the search takes the same steps)."""
    from harness.smooth.superpose import superpose

    limits = HeadingLimits(150.0, math.radians(2.0), math.radians(25.0), math.radians(3.0))
    base = ScalarReference(1.0, (Component(Shape.STEP, 0.0, 0.9, 40.0),), "heading_rad")
    for t_s, change in ((5.0, -1.2), (20.0, 0.3), (60.0, 1e-3), (0.001, 2.5)):
        step = [Component(Shape.STEP, t_s, change, max(limits.step_settling(change), 1e-3))]
        got = superpose(base, step, limits.ratios, t_s, limits.keeps)
        want = superpose(base, step, limits.ratios, t_s)
        assert got == want
