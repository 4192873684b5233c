"""The intruders a DGG manoeuvre avoids, and when each of them is clear.

Every intruder in conflict within the detection distance R becomes a threat of the
manoeuvre. A threat whose track has dropped out counts as clear only once its last
predicted closest approach is ``lost_track_margin_s`` behind and its track, extrapolated, is
beyond D_safe and opening — losing a track never ends an avoidance by itself.
"""

from dataclasses import dataclass, field

import numpy as np

from harness.plan.base import Perception
from harness.plan.clearance import clear_of, tau_s
from harness.tracks.track import Track
from harness.world.state import AircraftState


@dataclass
class _Threat:
    """An intruder the manoeuvre avoids: its last track and predicted closest approach."""

    track: Track
    t_cpa_s: float


@dataclass
class Threats:
    """The threats of the manoeuvre under way, by ICAO address.

    Parameters
    ----------
    lost_track_margin_s : float
        How long after its last predicted closest approach a lost track may count as
        clear [s].
    """

    lost_track_margin_s: float
    _by_icao: dict[int, _Threat] = field(default_factory=dict)

    def refresh(self, own: AircraftState, tracks: dict[int, Track]) -> None:
        """Take each threat's newest track and its time of closest approach."""
        for icao, threat in self._by_icao.items():
            if icao in tracks:
                threat.track = tracks[icao]
                tau = tau_s(own, tracks[icao])
                if tau > 0.0:
                    threat.t_cpa_s = own.t_s + tau

    def new_in_conflict(
        self,
        own: AircraftState,
        perception: Perception,
        tracks: dict[int, Track],
        detection_range_m: float,
    ) -> list[tuple[Track, float]]:
        """Intruders newly in conflict within ``detection_range_m`` [m], with their time to
        the CPA [s]."""
        out = []
        for c in perception.conflicts:
            track = tracks.get(c.icao)
            if track is None or c.icao in self._by_icao:
                continue
            rng = float(np.linalg.norm(track.pos_enu_m[:2] - own.pos_enu_m[:2]))
            if rng <= detection_range_m:
                out.append((track, c.tau_s))
        return out

    def add(self, own: AircraftState, new: list[tuple[Track, float]]) -> None:
        """Make each (track, time to the CPA [s]) of ``new`` a threat."""
        for track, tau in new:
            self._by_icao[track.icao] = _Threat(track, own.t_s + tau)

    def clear(self) -> None:
        """Forget every threat (the manoeuvre is over)."""
        self._by_icao.clear()

    def tracks(self) -> list[Track]:
        """The last track of each threat."""
        return [t.track for t in self._by_icao.values()]

    def visible_tracks(self, perception: Perception) -> list[Track]:
        """The last track of each threat still among the perception's tracks."""
        visible = {t.icao for t in perception.tracks}
        return [t.track for i, t in self._by_icao.items() if i in visible]

    def all_clear(self, own: AircraftState, tracks: dict[int, Track], d_safe_m: float) -> bool:
        """Every threat is out of its safety bound (a lost one: see the module docstring)."""
        return all(self._clear(own, icao, tracks, d_safe_m) for icao in self._by_icao)

    def _clear(
        self, own: AircraftState, icao: int, tracks: dict[int, Track], d_safe_m: float
    ) -> bool:
        threat = self._by_icao[icao]
        if icao in tracks:
            return clear_of(own, tracks[icao], d_safe_m)
        # A lost track: keep avoiding until its predicted CPA is well behind.
        if own.t_s < threat.t_cpa_s + self.lost_track_margin_s:
            return False
        t = threat.track
        extrapolated = t.pos_enu_m + t.vel_enu_mps * (own.t_s - t.t_s)
        ghost = Track(t.icao, t.callsign, own.t_s, extrapolated, t.vel_enu_mps, t.cov,
                      t.last_update_s, t.n_updates)  # fmt: skip
        return clear_of(own, ghost, d_safe_m)
