"""DGG turns to the side that opens the miss: chapter 4 scenario 1 with the intruder's
heading turned by −10…+10°, flown with and without avoidance, never ends closer than without
it, and keeps D_safe wherever the unavoided miss is inside it."""

import math

import pytest

from harness.plan.dgg.geometry import LEFT, RIGHT, choose_turn
from harness.run.batch import Job, JobResult, run_job

D_SAFE_M = 1852.0
INTRUDER_HEADING_DEG = 352.0  # scenarios/thesis/ch4_s1.yaml, aircraft.1 (Aircraft-A)
OFFSETS_DEG = (-10.0, -6.0, -3.0, 3.0, 6.0, 10.0)


def fly(repo, offset_deg: float, avoid: bool) -> JobResult:
    heading = (INTRUDER_HEADING_DEG + offset_deg) % 360.0
    overrides = (f"aircraft.1.initial.heading_deg={heading}", "duration_s=150",
                 "link.transport=memory")  # fmt: skip
    job = Job(str(repo / "scenarios" / "thesis" / "ch4_s1.yaml"), overrides=overrides, avoid=avoid)
    result = run_job(job)
    assert result.error is None, result.error
    return result


def min_3d_m(result: JobResult) -> float:
    assert result.summary is not None
    (pair,) = result.summary["pairs"]
    return float(pair["min_3d_m"])


@pytest.mark.parametrize("offset_deg", OFFSETS_DEG)
def test_dgg_never_ends_closer_than_no_avoidance(repo, offset_deg: float) -> None:
    unavoided = min_3d_m(fly(repo, offset_deg, avoid=False))
    avoided = min_3d_m(fly(repo, offset_deg, avoid=True))
    assert avoided >= unavoided - 1.0, (offset_deg, unavoided, avoided)
    if unavoided < D_SAFE_M:
        assert avoided >= D_SAFE_M, (offset_deg, unavoided, avoided)


def test_the_right_turn_wins_a_tie_and_the_side_that_opens_the_miss_wins_otherwise() -> None:
    mags = [math.radians(d) for d in range(10, 81)]
    # Symmetric head-on: both sides need 20°; right of way.
    sym = lambda off: 100.0 * abs(math.degrees(off))  # noqa: E731
    assert choose_turn(sym, mags, (RIGHT, LEFT), 2000.0, 0.0, math.radians(5)) == mags[10]
    # The intruder passes on the right: turning right closes the miss, turning left opens it.
    skew = lambda off: 1800.0 - 40.0 * math.degrees(off)  # noqa: E731
    assert choose_turn(skew, mags, (RIGHT, LEFT), 1900.0, 0.0, math.radians(5)) == -mags[0]
    # Nothing beats holding the heading: hold it.
    worse = lambda off: 1800.0 - 10.0 * abs(math.degrees(off))  # noqa: E731
    assert choose_turn(worse, mags, (RIGHT, LEFT), 1900.0, 0.0, math.radians(5)) == 0.0
    # Widening keeps to its side even when the other would be smaller.
    assert choose_turn(skew, mags, (RIGHT,), 1900.0, 0.0, math.radians(5)) == 0.0
