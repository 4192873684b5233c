"""Separation between aircraft pairs: minima over a run, closest point of approach, NMAC,
and DO-365 loss of well clear (:mod:`harness.metrics.wellclear`), for the pairs that matter.

Each pair's samples go to its tracker (:mod:`harness.metrics.pair_tracker`: minima between
samples too); what a run reports is a :class:`PairSummary` per pair
(:mod:`harness.metrics.pair_summary`, whose names this module also exports).
"""

from harness.compiled import extension
from harness.metrics.pair_summary import (
    MANNED_NMAC,
    NMAC_HORIZONTAL_M,
    NMAC_VERTICAL_M,
    SMALL_UAS_HORIZONTAL_M,
    SMALL_UAS_MAX_WEIGHT_LB,
    SMALL_UAS_VERTICAL_M,
    NmacVolume,
    PairSummary,
)
from harness.metrics.pair_tracker import SEPARATION_STEP, _CompiledPairTracker, _PairTracker
from harness.world.state import AircraftState

__all__ = [
    "MANNED_NMAC",
    "NMAC_HORIZONTAL_M",
    "NMAC_VERTICAL_M",
    "SMALL_UAS_HORIZONTAL_M",
    "SMALL_UAS_MAX_WEIGHT_LB",
    "SMALL_UAS_VERTICAL_M",
    "NmacVolume",
    "PairSummary",
    "SeparationMonitor",
]


class SeparationMonitor:
    """Tracks separation minima of the pairs that matter.

    With an ownship: the ownship against each intruder. Without: every pair.

    Parameters
    ----------
    ids : list[str]
        Aircraft ids in scenario order.
    ownship : str | None
        The ownship's id, if any.
    loss_threshold_m : float
        3-D separation below which a pair counts as having lost separation [m].
    nmac : NmacVolume
        The NMAC the pairs are judged by.
    """

    def __init__(
        self,
        ids: list[str],
        ownship: str | None,
        loss_threshold_m: float = 1852.0,
        nmac: NmacVolume = MANNED_NMAC,
    ) -> None:
        if ownship is not None:
            pairs = [(ownship, i) for i in ids if i != ownship]
        else:
            pairs = [(a, b) for k, a in enumerate(ids) for b in ids[k + 1 :]]
        self.nmac = nmac
        module = extension(SEPARATION_STEP)
        self._pairs: list[_PairTracker | _CompiledPairTracker] = [
            _PairTracker(a, b, loss_threshold_m, nmac)
            if module is None
            else _CompiledPairTracker(a, b, loss_threshold_m, nmac, module)
            for a, b in pairs
        ]

    def update(self, states: dict[str, AircraftState]) -> None:
        """Add one sample of every aircraft's state."""
        for p in self._pairs:
            p.update(states[p.a], states[p.b])

    def summaries(self) -> list[PairSummary]:
        """The minima so far, one per pair."""
        return [p.summary() for p in self._pairs]
