"""Detection against truth: when each intruder was first alerted, what was predicted, what
happened. This is a metric, so it may compare the station's perception with the truth."""

import math
from dataclasses import asdict, dataclass, field

from harness.detect.conflicts import ConflictSet
from harness.link.receiver import RejectCounts
from harness.metrics.separation import PairSummary
from harness.tracks.track import Track


@dataclass(frozen=True)
class DetectionSummary:
    """One intruder's detection record over a run.

    Attributes
    ----------
    aircraft : str
        The intruder's id.
    icao : int
        Its ICAO address.
    tracked : bool
        Whether the station ever had a track of it.
    first_alert_s : float | None
        First time it was in the conflict set [s]; None if never.
    alert_ticks : int
        Ticks it was in the conflict set.
    predicted_miss_at_first_alert_m : float | None
        Predicted miss distance |D_m| at the first alert [m].
    predicted_t_cpa_at_first_alert_s : float | None
        Predicted time of the CPA at the first alert [s].
    probability_at_first_alert : float | None
        Eq. (17) P at the first alert.
    actual_min_3d_m : float
        The true closest approach [m].
    actual_t_cpa_s : float
        When it happened [s].
    warning_time_s : float | None
        Actual CPA time minus first alert [s].
    """

    aircraft: str
    icao: int
    tracked: bool
    first_alert_s: float | None
    alert_ticks: int
    predicted_miss_at_first_alert_m: float | None
    predicted_t_cpa_at_first_alert_s: float | None
    probability_at_first_alert: float | None
    actual_min_3d_m: float
    actual_t_cpa_s: float
    warning_time_s: float | None


@dataclass(frozen=True)
class LinkSummary:
    """What crossed the link.

    Attributes
    ----------
    feed_sent : int
        ADS-B datagrams the traffic feed sent.
    station_received : int
        Datagrams the station read, hostile ones included.
    missing : int
        Feed datagrams that did not arrive in time.
    counts : dict[str, int]
        Receiver outcomes by name (``accepted`` and each reject reason).
    ground_station_sent : int
        Datagrams sent to the ground station.
    """

    feed_sent: int
    station_received: int
    missing: int
    counts: dict[str, int]
    ground_station_sent: int


@dataclass
class _Record:
    tracked: bool = False
    first_alert_s: float | None = None
    alert_ticks: int = 0
    miss_m: float | None = None
    t_cpa_s: float | None = None
    probability: float | None = None


@dataclass
class DetectionMonitor:
    """Accumulates detection records from the station's ticks.

    Parameters
    ----------
    icaos : dict[str, int]
        Intruder id → ICAO address.
    """

    icaos: dict[str, int]
    _records: dict[int, _Record] = field(default_factory=dict)
    feed_sent: int = 0
    station_received: int = 0
    missing: int = 0
    ground_station_sent: int = 0

    def __post_init__(self) -> None:
        self._records = {icao: _Record() for icao in self.icaos.values()}

    def update(
        self,
        tracks: list[Track],
        conflicts: ConflictSet,
        *,
        feed_sent: int,
        received: int,
        missing: int,
        ground_station_sent: int,
    ) -> None:
        """Add one station tick.

        Parameters
        ----------
        tracks : list[Track]
            The station's tracks after the tick.
        conflicts : ConflictSet
            The conflicts it predicted.
        feed_sent, received, missing, ground_station_sent : int
            Datagrams the feed sent for the tick, the station read (hostile ones included),
            announced but not arrived in time, and sent to the ground station.
        """
        self.feed_sent += feed_sent
        self.station_received += received
        self.missing += missing
        self.ground_station_sent += ground_station_sent
        for tr in tracks:
            if tr.icao in self._records:
                self._records[tr.icao].tracked = True
        for c in conflicts:
            rec = self._records.get(c.icao)
            if rec is None:
                continue
            rec.alert_ticks += 1
            if rec.first_alert_s is None:
                rec.first_alert_s = c.t_s
                rec.miss_m = c.miss_distance_m
                rec.t_cpa_s = c.t_cpa_s
                rec.probability = c.probability

    def summaries(self, pairs: list[PairSummary]) -> list[DetectionSummary]:
        """Per intruder, joined with the true closest approaches."""
        by_b = {p.b: p for p in pairs}
        out = []
        for aid, icao in self.icaos.items():
            rec = self._records[icao]
            pair = by_b.get(aid)
            t_cpa = pair.t_min_3d_s if pair else math.nan
            out.append(
                DetectionSummary(
                    aircraft=aid,
                    icao=icao,
                    tracked=rec.tracked,
                    first_alert_s=rec.first_alert_s,
                    alert_ticks=rec.alert_ticks,
                    predicted_miss_at_first_alert_m=rec.miss_m,
                    predicted_t_cpa_at_first_alert_s=rec.t_cpa_s,
                    probability_at_first_alert=rec.probability,
                    actual_min_3d_m=pair.min_3d_m if pair else math.nan,
                    actual_t_cpa_s=t_cpa,
                    warning_time_s=None if rec.first_alert_s is None else t_cpa - rec.first_alert_s,
                )
            )
        return out

    def link_summary(self, counts: RejectCounts) -> LinkSummary:
        """The link's totals."""
        return LinkSummary(
            feed_sent=self.feed_sent,
            station_received=self.station_received,
            missing=self.missing,
            counts={k: int(v) for k, v in asdict(counts).items()},
            ground_station_sent=self.ground_station_sent,
        )
