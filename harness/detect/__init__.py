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
from harness.detect.cpa import ClosestApproach, closest_approach, closest_approach_all_pairs
from harness.detect.probability import conflict_probability, miss_sigma_m

__all__ = [
    "Assessment",
    "ClosestApproach",
    "Conflict",
    "ConflictSet",
    "Detector",
    "DetectorConfig",
    "ThreatLevel",
    "closest_approach",
    "closest_approach_all_pairs",
    "conflict_probability",
    "miss_sigma_m",
]
