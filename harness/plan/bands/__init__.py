"""DO-365B detect-and-avoid guidance bands (DAIDALUS's instantaneous bands) and the planner
that flies out of them: ``planner: {type: bands, ...}``.

- :func:`compute` → :class:`Bands`: the ground-track directions and vertical speeds that lose
  well clear (``WCV_TAUMOD``) with an intruder within the lookahead
  (:mod:`harness.plan.bands.guidance`, :mod:`harness.plan.bands.volume`);
- :func:`recovery` → :class:`Recovery`: inside a loss of well clear, the candidates that regain
  it soonest (:mod:`harness.plan.bands.recovery`);
- :class:`BandsPlanner` and its section :class:`BandsSpec`, built by :func:`build`
  (:mod:`harness.plan.bands.planner`); ``docs/bands.md`` describes the method and its check
  against NASA's DAIDALUS.
"""

import math
from typing import TYPE_CHECKING

from harness.plan.bands.guidance import Bands, compute
from harness.plan.bands.planner import BandsPlanner
from harness.plan.bands.recovery import Recovery, recovery
from harness.plan.bands.spec import BandsSpec
from harness.plan.bands.volume import DO_365B, SMALL_UAS, WellClearVolume

if TYPE_CHECKING:
    from harness.plan.base import PlannerContext

__all__ = [
    "DO_365B",
    "SMALL_UAS",
    "Bands",
    "BandsPlanner",
    "BandsSpec",
    "Recovery",
    "WellClearVolume",
    "build",
    "compute",
    "recovery",
]


def build(params: BandsSpec, context: "PlannerContext") -> BandsPlanner:
    """The bands planner of a scenario section: its turns at ``max_heading_rate_dps`` or, by
    default, the pilot's heading-rate bound; the hand-back a rejoin when the pilot flies an
    approach."""
    rate = context.max_heading_rate_radps
    if params.max_heading_rate_dps is not None:
        rate = math.radians(params.max_heading_rate_dps)
    return BandsPlanner(params, rate, context.approach, context.route)


build.Params = BandsSpec  # type: ignore[attr-defined]
