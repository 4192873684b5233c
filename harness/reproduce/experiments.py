"""The thesis's experiments as runs: which scenarios, seeds and settings each flies, and the
figures it reads from them.

Every experiment is a list of :class:`~harness.run.batch.Job` and a function from their
results to a JSON-ready dict. Jobs that two experiments share (chapter 5's BBO landing is also
one of the landings) are flown once.

- **ch4**: Table 4.1 — the four chapter 4 scenarios at their own seed with and without sense
  and avoid (closest approach, ρ, the turn ψ*); and the same four with ADS-B noise, latency
  and loss (``scenarios/thesis/sensor_noise.set``) over ``NOISE_SEEDS`` seeds.
- **ch5**: the pitch and altitude tracking cases with and without measurement noise
  (tracking errors, actuator ranges, saturation: the thesis's claims are qualitative), and
  the BBO landing at its own seed with and without the planner (closest approach per Cessna,
  the touchdown).
- **ch6_1**: the 2-D MDP crossing at its own seed, with and without the planner: the path
  following in the lenient and the strict reading (:mod:`harness.metrics.timed_tracking`),
  the closest approaches, the goal; and the same over ``SWEEP_SEEDS`` seeds.
- **ch6_2**: the 3-D MDP landing at its own seed with its log at the pilot's 60 Hz: e_tra
  every way (:mod:`harness.replay.eq84`), the closest approaches with and without the
  planner, the touchdown.
- **landings**: each landing scenario over ``LANDING_SEEDS`` seeds with its noise: aim-point
  distance, sink rate and centreline offset per seed, against the autoland box.
"""

from pathlib import Path

from harness.reproduce.chapter4 import ch4
from harness.reproduce.chapter5 import ch5
from harness.reproduce.chapter6 import ch6_1, ch6_2
from harness.reproduce.runs import Experiment
from harness.reproduce.touchdowns import LANDING_SEEDS, LANDINGS, landings


def experiments(quick: bool, log_dir: Path) -> list[Experiment]:
    """Every experiment, in the thesis's order."""
    return [ch4(quick), ch5(quick), ch6_1(quick), ch6_2(quick, log_dir), landings(quick)]


NAMES = ("ch4", "ch5", "ch6_1", "ch6_2", "landings")
"""The experiments' names, as ``--only`` takes them."""

__all__ = ["LANDINGS", "LANDING_SEEDS", "NAMES", "Experiment", "experiments"]
