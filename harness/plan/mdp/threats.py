"""The set of threats a grid planner keeps: conflicts within range, held until clear."""

import math

import numpy as np

from harness.plan.base import Perception
from harness.plan.clearance import clear_of
from harness.tracks.track import Track
from harness.world.state import AircraftState


def update_threats(
    threats: dict[int, Track],
    t_cpa_s: dict[int, float],
    own: AircraftState,
    perception: Perception,
    range_m: float,
    *,
    horizontal: bool,
) -> None:
    """Bring ``threats`` (by ICAO) up to date in place.

    Tracks of held threats are refreshed; a predicted conflict whose track is within
    ``range_m`` [m] (horizontally, or in 3-D) joins, with its CPA time in ``t_cpa_s`` [s]; a
    threat no longer in conflict leaves once its track is clear of D_safe, or once its track is
    lost and its CPA is behind.
    """
    tracks = {t.icao: t for t in perception.tracks}
    for icao in list(threats):
        if icao in tracks:
            threats[icao] = tracks[icao]
    for c in perception.conflicts:
        track = tracks.get(c.icao)
        if track is None:
            continue
        offset = track.pos_enu_m - own.pos_enu_m
        distance = float(np.hypot(*offset[:2]) if horizontal else np.linalg.norm(offset))
        if distance <= range_m:
            threats[c.icao] = track
            t_cpa_s[c.icao] = c.t_cpa_s
    in_conflict = {c.icao for c in perception.conflicts}
    for icao in list(threats):
        if icao in in_conflict:
            continue
        gone = icao not in tracks and own.t_s > t_cpa_s.get(icao, -math.inf)
        if gone or (icao in tracks and clear_of(own, tracks[icao], perception.d_safe_m)):
            del threats[icao]
