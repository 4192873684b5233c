"""Conflict detection: closest point of approach, conflict probability and the conflict set.

Everything here reads *perceived* intruder states (tracks), never the truth.

>>> from harness.detect import closest_approach, conflict_probability
"""

from harness.detect.conflicts import (
    Assessment,
    Conflict,
    ConflictSet,
    Detector,
    DetectorConfig,
    ThreatLevel,
)
from harness.detect.cpa import (
    AllPairsApproach,
    ClosestApproach,
    PairConflicts,
    closest_approach,
    closest_approach_all_pairs,
    conflicting_pairs,
)
from harness.detect.probability import conflict_probability, miss_sigma_m

__all__ = [
    "AllPairsApproach",
    "Assessment",
    "ClosestApproach",
    "Conflict",
    "ConflictSet",
    "Detector",
    "DetectorConfig",
    "PairConflicts",
    "ThreatLevel",
    "closest_approach",
    "closest_approach_all_pairs",
    "conflict_probability",
    "conflicting_pairs",
    "miss_sigma_m",
]
