"""How closely the flown ground track follows the desired (flatness-smoothed) path: thesis
Figs. 6.4–6.7.

The desired path is the ground track the plan follower's smoothed references fly when the
aircraft tracks them exactly (``harness.smooth.path.smoothed_path_m``: the straight legs
between a plan's waypoints and the roll-limited turns of eqs. 75–78 at its corners). A 2-D
path has no times (the follower flies it at the present ground speed), so the desired
position at a sample is the point of the desired path nearest the aircraft, searched forward
from the last one (a path that comes back near itself is not short-cut); the error is the
aircraft's position minus it, east (x) and north (y) — the deviation from the path, split on
the axes as the thesis plots it. Samples are taken at every sense-and-avoid tick while a
planned path is flown.

From the samples: the fraction of the time within the thesis's bands (±0.35 m in x, ±0.8 m
in y), the peaks |e|, and the accumulated error in two forms — the sum of |e| over the
samples [m], the thesis's "sum of errors" (its sample time is unstated), and the time
integral ∫|e| dt [m·s], which does not depend on the sample rate.
"""

from collections.abc import Iterable
from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np

X_BAND_M = 0.35  # [m] the thesis's x band (Fig. 6.5)
Y_BAND_M = 0.8  # [m] the thesis's y band (Fig. 6.6)
_SEARCH_SEGMENTS = 400  # how far ahead along the path the nearest point is looked for


@dataclass(frozen=True)
class PathTrackingSummary:
    """The path-following error of one aircraft over a run.

    Attributes
    ----------
    aircraft : str
        Aircraft id.
    samples : int
        Error samples taken.
    duration_s : float
        Time spanned by the samples [s].
    x_within_fraction, y_within_fraction : float
        Fraction of the samples with |e_x| ≤ ``x_band_m`` and |e_y| ≤ ``y_band_m`` [-].
    x_peak_m, y_peak_m : float
        Largest |e_x| and |e_y| [m].
    x_sum_m, y_sum_m : float
        Σ|e_x| and Σ|e_y| over the samples [m].
    x_integral_m_s, y_integral_m_s : float
        ∫|e_x| dt and ∫|e_y| dt (trapezoidal) [m·s].
    x_rms_m, y_rms_m : float
        Root mean square of e_x and e_y [m].
    x_band_m, y_band_m : float
        The bands [m].
    """

    aircraft: str
    samples: int
    duration_s: float
    x_within_fraction: float
    y_within_fraction: float
    x_peak_m: float
    y_peak_m: float
    x_sum_m: float
    y_sum_m: float
    x_integral_m_s: float
    y_integral_m_s: float
    x_rms_m: float
    y_rms_m: float
    x_band_m: float = X_BAND_M
    y_band_m: float = Y_BAND_M


def summarise_errors(
    aircraft: str,
    t_s: np.ndarray,
    error_m: np.ndarray,
    x_band_m: float = X_BAND_M,
    y_band_m: float = Y_BAND_M,
) -> PathTrackingSummary:
    """The summary of error samples.

    Parameters
    ----------
    aircraft : str
        Aircraft id.
    t_s : numpy.ndarray
        Sample times, increasing, shape (N,) [s].
    error_m : numpy.ndarray
        Errors (east, north), shape (N, 2) [m].
    x_band_m, y_band_m : float
        The bands [m].
    """
    t = np.asarray(t_s, dtype=float).reshape(-1)
    e = np.abs(np.asarray(error_m, dtype=float).reshape(-1, 2))
    n = len(t)
    if n == 0:
        nan = float("nan")
        return PathTrackingSummary(aircraft, 0, 0.0, nan, nan, nan, nan, 0.0, 0.0, 0.0, 0.0,
                                   nan, nan, x_band_m, y_band_m)  # fmt: skip
    dt = np.diff(t)
    integral = (0.5 * (e[1:] + e[:-1]) * dt[:, None]).sum(axis=0) if n > 1 else np.zeros(2)
    return PathTrackingSummary(
        aircraft=aircraft,
        samples=n,
        duration_s=float(t[-1] - t[0]),
        x_within_fraction=float(np.mean(e[:, 0] <= x_band_m)),
        y_within_fraction=float(np.mean(e[:, 1] <= y_band_m)),
        x_peak_m=float(e[:, 0].max()),
        y_peak_m=float(e[:, 1].max()),
        x_sum_m=float(e[:, 0].sum()),
        y_sum_m=float(e[:, 1].sum()),
        x_integral_m_s=float(integral[0]),
        y_integral_m_s=float(integral[1]),
        x_rms_m=float(np.sqrt(np.mean(e[:, 0] ** 2))),
        y_rms_m=float(np.sqrt(np.mean(e[:, 1] ** 2))),
        x_band_m=x_band_m,
        y_band_m=y_band_m,
    )


class DesiredPath:
    """A desired ground track and the point on it nearest the aircraft.

    Parameters
    ----------
    track_en_m : numpy.ndarray
        The desired path as a polyline (east, north), shape (M, 2) [m], M ≥ 1.
    """

    def __init__(self, track_en_m: np.ndarray) -> None:
        self.track_en_m = np.asarray(track_en_m, dtype=float).reshape(-1, 2)
        self._segment = 0

    def nearest_m(self, pos_en_m: np.ndarray) -> np.ndarray:
        """The point of the path nearest ``pos_en_m`` (east, north [m]), shape (2,) [m],
        among the segments from the last one found onwards."""
        p = np.asarray(pos_en_m, dtype=float)[:2]
        pts = self.track_en_m
        if len(pts) == 1:
            return pts[0].copy()
        lo = self._segment
        hi = min(len(pts) - 1, lo + _SEARCH_SEGMENTS)
        a, b = pts[lo:hi], pts[lo + 1 : hi + 1]
        ab = b - a
        length2 = np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-12)
        s = np.clip(np.einsum("ij,ij->i", p - a, ab) / length2, 0.0, 1.0)
        foot = a + s[:, None] * ab
        k = int(np.argmin(np.einsum("ij,ij->i", foot - p, foot - p)))
        self._segment = lo + k
        return np.asarray(foot[k])


class PathErrorLog:
    """Error samples against the desired path in force, kept by a plan follower."""

    def __init__(self) -> None:
        self.path: DesiredPath | None = None
        self.t_s: list[float] = []
        self.desired_en_m: list[np.ndarray] = []
        self.flown_en_m: list[np.ndarray] = []

    def start(self, track_en_m: np.ndarray) -> None:
        """A new desired path from now on."""
        self.path = DesiredPath(track_en_m)

    def stop(self) -> None:
        """No path flown from now on."""
        self.path = None

    def sample(self, t_s: float, pos_en_m: np.ndarray) -> np.ndarray | None:
        """Record one sample while a path is in force; returns the desired point [m]."""
        if self.path is None:
            return None
        desired = self.path.nearest_m(pos_en_m)
        self.t_s.append(float(t_s))
        self.desired_en_m.append(desired)
        self.flown_en_m.append(np.asarray(pos_en_m, dtype=float)[:2].copy())
        return desired

    def summary(self, aircraft: str) -> PathTrackingSummary | None:
        """The summary of the samples, None without any."""
        if not self.t_s:
            return None
        err = np.array(self.flown_en_m) - np.array(self.desired_en_m)
        return summarise_errors(aircraft, np.array(self.t_s), err)


@runtime_checkable
class PathFollowingPilot(Protocol):
    """A pilot that measures how it follows its planned paths."""

    def path_tracking_summary(self) -> PathTrackingSummary | None:
        """Its path-following error so far, None if it flew no path."""
        ...


def path_tracking_summaries(pilots: Iterable[object]) -> list[PathTrackingSummary]:
    """The path-following summary of every pilot that flew a planned path."""
    out = []
    for p in pilots:
        if isinstance(p, PathFollowingPilot):
            s = p.path_tracking_summary()
            if s is not None:
                out.append(s)
    return out
