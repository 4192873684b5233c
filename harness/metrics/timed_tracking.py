"""The strict reading of chapter 6.1's path-following error: the flown position against the
*timed* flatness trajectory, along and across track, never reset.

The lenient reading (:mod:`harness.metrics.path_tracking`) compares the aircraft with the
point of the desired path nearest it: it has no along-track error by construction, and each
new plan starts its path at the aircraft, so the error is reset to zero at every replan.

Here the desired position is a clock. Each plan's smoothed path (the same ground track as
the lenient reading's: ``harness.smooth.path.smoothed_path_m``) is flown by the reference at
the ground speed the plan was made at, ``s(t) = s₀ + v (t − t₀)`` of arc length from its
start. The first plan's reference starts at the aircraft; every later plan's starts where the
reference of the plan before had got to (the old reference point's arc length along the new
path, which is negative when the aircraft had run ahead of its reference, positive when it
lagged), so what the aircraft lost or gained is carried on, never forgiven. Between plans
(a path's end reached, or a plan that is not a path) the reference flies on along the last
leg's course at its speed. Before its first point and past its last a path is extended along
its end tangents.

The error ``e = p − p_d(t)`` is reported east/north (x, y, as the thesis's Figs. 6.5–6.6 plot
it, with the same bands) and along/across the reference's course (along: positive ahead of
the reference; across: positive left of it).
"""

from collections.abc import Iterable
from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np

from harness.metrics.path_tracking import X_BAND_M, Y_BAND_M, PathTrackingSummary, summarise_errors


@dataclass(frozen=True)
class TimedTrackingSummary:
    """The strict path-following error of one aircraft over a run.

    Attributes
    ----------
    xy : PathTrackingSummary
        The error east (x) and north (y) against the timed reference: the thesis's bands,
        peaks, sums and RMS.
    along_peak_m, cross_peak_m : float
        Largest |e| along and across the reference's course [m].
    along_rms_m, cross_rms_m : float
        Root mean square of the along- and cross-track error [m].
    along_final_m : float
        The along-track error at the last sample: positive ahead of the clock [m].
    plans : int
        Paths spliced into the reference.
    """

    xy: PathTrackingSummary
    along_peak_m: float
    cross_peak_m: float
    along_rms_m: float
    cross_rms_m: float
    along_final_m: float
    plans: int


class _TimedPath:
    """A polyline flown at a constant speed from a clock time, extended along its ends."""

    def __init__(self, track_en_m: np.ndarray, t0_s: float, s0_m: float, speed_mps: float):
        pts = np.asarray(track_en_m, dtype=float).reshape(-1, 2)
        seg = np.diff(pts, axis=0)
        length = np.hypot(seg[:, 0], seg[:, 1])
        keep = length > 1e-9
        if not keep.any():  # a single point: fly on north from it
            pts = np.vstack([pts[0], pts[0] + np.array([0.0, 1.0])])
            seg, length = np.diff(pts, axis=0), np.array([1.0])
        else:
            pts = np.vstack([pts[:1], pts[1:][keep]])
            seg, length = seg[keep], length[keep]
        self.pts = pts
        self.tangent = seg / length[:, None]
        self.cum = np.concatenate([[0.0], np.cumsum(length)])
        self.t0_s, self.s0_m, self.speed_mps = t0_s, s0_m, speed_mps

    def at(self, t_s: float) -> tuple[np.ndarray, np.ndarray]:
        """The reference's position [m] and unit course vector at clock time ``t_s``."""
        return self.point(self.s0_m + self.speed_mps * (t_s - self.t0_s))

    def point(self, s_m: float) -> tuple[np.ndarray, np.ndarray]:
        """The point at arc length ``s_m`` (extended along the end tangents) and its tangent."""
        k = int(np.clip(np.searchsorted(self.cum, s_m, side="right") - 1, 0, len(self.tangent) - 1))
        u = self.tangent[k]
        return self.pts[k] + (s_m - self.cum[k]) * u, u

    def arc_of(self, p_en_m: np.ndarray) -> float:
        """The arc length of the point of the (extended) path nearest ``p_en_m`` [m]."""
        a, u = self.pts[:-1], self.tangent
        s = np.einsum("ij,ij->i", p_en_m - a, u)
        seglen = np.diff(self.cum)
        lo = np.where(np.arange(len(u)) == 0, -np.inf, 0.0)
        hi = np.where(np.arange(len(u)) == len(u) - 1, np.inf, seglen)
        s = np.clip(s, lo, hi)
        foot = a + s[:, None] * u
        k = int(np.argmin(np.einsum("ij,ij->i", foot - p_en_m, foot - p_en_m)))
        return float(self.cum[k] + s[k])


class TimedReference:
    """The timed reference of the module docstring: each plan's path flown at its speed from
    where the reference of the plan before had got to, flown on along its course between
    plans (also what a path tracker flies: :mod:`harness.pilots.path_tracker`)."""

    def __init__(self) -> None:
        self._ref: _TimedPath | None = None
        self.flying = False  # a path is flown (not the course after one)
        self.plans = 0

    def start(
        self, t_s: float, track_en_m: np.ndarray, speed_mps: float, pos_en_m: np.ndarray
    ) -> None:
        """A new plan's smoothed path from ``t_s`` [s], flown at ``speed_mps`` [m/s], the
        aircraft at ``pos_en_m`` [m]: the reference keeps the along-track lead or lag it had
        on the aircraft."""
        path = _TimedPath(track_en_m, t_s, 0.0, speed_mps)
        if self._ref is not None:
            ref, u = self._ref.at(t_s)
            p = np.asarray(pos_en_m, dtype=float)[:2]
            path.s0_m = path.arc_of(p) - float((p - ref) @ u)
        self._ref = path
        self.flying = True
        self.plans += 1

    def stop(self, t_s: float) -> None:
        """No path flown from ``t_s`` [s]: the reference flies on along its course."""
        if self._ref is None or not self.flying:
            return
        p, u = self._ref.at(t_s)
        self._ref = _TimedPath(np.vstack([p, p + u]), t_s, 0.0, self._ref.speed_mps)
        self.flying = False

    def at(self, t_s: float) -> tuple[np.ndarray, np.ndarray] | None:
        """The reference's position [m] and unit course vector at ``t_s`` [s]; None before
        the first plan."""
        return None if self._ref is None else self._ref.at(t_s)

    @property
    def speed_mps(self) -> float | None:
        """The ground speed the reference flies at [m/s]; None before the first plan."""
        return None if self._ref is None else self._ref.speed_mps


class TimedPathErrorLog:
    """Error samples against the timed reference, kept by a plan follower."""

    def __init__(self) -> None:
        self.reference = TimedReference()
        self.t_s: list[float] = []
        self.error_en_m: list[np.ndarray] = []
        self.course_en: list[np.ndarray] = []

    @property
    def plans(self) -> int:
        """Paths spliced into the reference."""
        return self.reference.plans

    def start(
        self, t_s: float, track_en_m: np.ndarray, speed_mps: float, pos_en_m: np.ndarray
    ) -> None:
        """A new plan's path (:meth:`TimedReference.start`)."""
        self.reference.start(t_s, track_en_m, speed_mps, pos_en_m)

    def stop(self, t_s: float) -> None:
        """No path flown from ``t_s`` [s] (:meth:`TimedReference.stop`)."""
        self.reference.stop(t_s)

    def sample(self, t_s: float, pos_en_m: np.ndarray) -> None:
        """Record one sample while a path is flown."""
        at = self.reference.at(t_s)
        if at is None or not self.reference.flying:
            return
        p, u = at
        self.t_s.append(float(t_s))
        self.error_en_m.append(np.asarray(pos_en_m, dtype=float)[:2] - p)
        self.course_en.append(u)

    def summary(self, aircraft: str) -> TimedTrackingSummary | None:
        """The summary of the samples, None without any."""
        if not self.t_s:
            return None
        return summarise_timed(
            aircraft, np.array(self.t_s), np.array(self.error_en_m), np.array(self.course_en),
            self.plans,
        )  # fmt: skip


def summarise_timed(
    aircraft: str,
    t_s: np.ndarray,
    error_en_m: np.ndarray,
    course_en: np.ndarray,
    plans: int,
    x_band_m: float = X_BAND_M,
    y_band_m: float = Y_BAND_M,
) -> TimedTrackingSummary:
    """The summary of timed error samples: ``error_en_m`` (N, 2) east/north [m] and the
    reference's unit course ``course_en`` (N, 2) at each sample."""
    e = np.asarray(error_en_m, dtype=float).reshape(-1, 2)
    u = np.asarray(course_en, dtype=float).reshape(-1, 2)
    along = np.einsum("ij,ij->i", e, u)
    cross = u[:, 0] * e[:, 1] - u[:, 1] * e[:, 0]  # left of the course positive
    return TimedTrackingSummary(
        xy=summarise_errors(aircraft, t_s, e, x_band_m, y_band_m),
        along_peak_m=float(np.abs(along).max()),
        cross_peak_m=float(np.abs(cross).max()),
        along_rms_m=float(np.sqrt(np.mean(along**2))),
        cross_rms_m=float(np.sqrt(np.mean(cross**2))),
        along_final_m=float(along[-1]),
        plans=plans,
    )


@runtime_checkable
class TimedFollowingPilot(Protocol):
    """A pilot that measures how it follows its planned paths against their clock."""

    def timed_tracking_summary(self) -> TimedTrackingSummary | None:
        """Its strict path-following error so far, None if it flew no path."""
        ...


def timed_tracking_summaries(pilots: Iterable[object]) -> list[TimedTrackingSummary]:
    """The strict path-following summary of every pilot that flew a planned path."""
    out = []
    for p in pilots:
        if isinstance(p, TimedFollowingPilot):
            s = p.timed_tracking_summary()
            if s is not None:
                out.append(s)
    return out


__all__ = [
    "TimedFollowingPilot",
    "TimedPathErrorLog",
    "TimedTrackingSummary",
    "summarise_timed",
    "timed_tracking_summaries",
]
