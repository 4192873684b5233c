"""How far an aircraft ends from its original route: the straight line it started on, or the
track its pilot's waypoints are flown on (:class:`RouteTrack`)."""

import math
from dataclasses import dataclass

import numpy as np

from harness.geometry import wrap_pi
from harness.world.state import AircraftState

OFF_ROUTE_CROSS_TRACK_M = 100.0  # [m] off the route beyond this cross-track distance
OFF_ROUTE_ALTITUDE_M = 30.0  # [m] or beyond this altitude difference (100 ft)


class RouteTrack:
    """A route of waypoints as it is flown: the pilot's smoothed track through them, fly-by
    corners and all, so that a route flown without avoidance costs nothing.

    Parameters
    ----------
    track_en_m : numpy.ndarray
        The track, ENU (east, north) [m], shape (M, 2), M ≥ 2, from the start; its last
        segment goes on along the last leg.
    along_m : numpy.ndarray
        Progress along the track at which the route's altitudes are set [m], shape (J,),
        increasing.
    altitudes_m : numpy.ndarray
        The route's altitude MSL there [m], shape (J,): linear between them.
    """

    def __init__(self, track_en_m: np.ndarray, along_m: np.ndarray, altitudes_m: np.ndarray):
        track = np.asarray(track_en_m, dtype=float)
        seg = np.diff(track, axis=0)
        length = np.hypot(seg[:, 0], seg[:, 1])
        keep = length > 1e-6
        if not keep.any():
            raise ValueError("a route track needs two distinct points")
        self.track_en_m = track
        self.along_m = np.asarray(along_m, dtype=float)
        self.altitudes_m = np.asarray(altitudes_m, dtype=float)
        self._a = track[:-1][keep]
        self._len = length[keep]
        self._u = seg[keep] / length[keep, None]
        self._s0 = np.concatenate([[0.0], np.cumsum(self._len)[:-1]])

    def locate(self, e: float, n: float, k: int) -> tuple[int, float, float, float]:
        """The segment the point (e, n) [m] is on, searched from segment ``k`` on (progress
        never goes back): its index, the signed distance right of it [m], the progress along
        the track [m], and the segment's course [rad]."""
        a, u, length = self._a, self._u, self._len
        hi = min(len(length), k + _SEARCH_SEGMENTS)
        d = np.array([e, n]) - a[k:hi]
        along = np.einsum("ij,ij->i", d, u[k:hi])
        t = np.clip(along, 0.0, length[k:hi])
        miss = np.hypot(d[:, 0] - t * u[k:hi, 0], d[:, 1] - t * u[k:hi, 1])
        j = k + int(np.argmin(miss))
        dx, dy = e - float(a[j, 0]), n - float(a[j, 1])
        ux, uy = float(u[j, 0]), float(u[j, 1])
        return j, dx * uy - dy * ux, float(self._s0[j]) + dx * ux + dy * uy, math.atan2(ux, uy)

    def altitude_m(self, along_m: float) -> float:
        """The route's altitude MSL at a progress [m]."""
        return float(np.interp(along_m, self.along_m, self.altitudes_m))


_SEARCH_SEGMENTS = 400  # a route's nearest segment is searched this far ahead


@dataclass(frozen=True)
class RouteSummary:
    """An aircraft's distance from its initial track.

    Attributes
    ----------
    aircraft : str
        Aircraft id.
    max_cross_track_m : float
        Largest distance from the initial track line [m] (positive right of it).
    final_cross_track_m : float
        Signed distance from the initial track line at the end [m].
    final_heading_error_rad : float
        Final heading minus initial heading, wrapped to [−π, π) [rad].
    extra_path_m : float
        The operational cost of a manoeuvre in distance: the horizontal path flown less the
        distance made good along the initial track (its along-track progress) [m]; zero
        for a straight flight along the track.
    max_heading_change_rad : float
        Largest |heading − initial heading|, wrapped [rad].
    max_altitude_change_m : float
        Largest |altitude − initial altitude| [m].
    time_off_route_s : float
        Time spent more than ``OFF_ROUTE_CROSS_TRACK_M`` from the track line or more than
        ``OFF_ROUTE_ALTITUDE_M`` from the initial altitude [s].
    """

    aircraft: str
    max_cross_track_m: float
    final_cross_track_m: float
    final_heading_error_rad: float
    extra_path_m: float = 0.0
    max_heading_change_rad: float = 0.0
    max_altitude_change_m: float = 0.0
    time_off_route_s: float = 0.0


class RouteMonitor:
    """Follows an aircraft's cross-track distance from the line it started on.

    Parameters
    ----------
    aircraft : str
        Aircraft id.
    start : AircraftState
        The state at the start (position and course define the line).
    track : RouteTrack | None
        The pilot's waypoints as flown, measured against instead of the line: the
        cross-track distance and heading from the segment the aircraft is on, the distance
        made good along the track, the altitude from the route's.
    """

    def __init__(
        self, aircraft: str, start: AircraftState, track: RouteTrack | None = None
    ) -> None:
        self.aircraft = aircraft
        self._track = track
        self._segment = 0
        self._origin = np.array(start.pos_enu_m[:2], dtype=float)
        course = start.course_rad
        self._right = np.array([math.cos(course), -math.sin(course)])
        # The same as floats, for the per-tick update.
        self._origin_xy = (float(self._origin[0]), float(self._origin[1]))
        self._right_xy = (float(self._right[0]), float(self._right[1]))
        self._heading0 = start.heading_rad
        self._max = 0.0
        self._last = 0.0
        self._last_heading_err = 0.0
        self._along_xy = (-self._right_xy[1], self._right_xy[0])  # the course's unit vector
        self._alt0 = start.alt_msl_m
        self._prev: tuple[float, float, float] = (start.t_s, self._origin_xy[0], self._origin_xy[1])
        self._path_m = 0.0
        self._along_m = 0.0
        self._max_heading = 0.0
        self._max_alt = 0.0
        self._off_s = 0.0

    def update(self, s: AircraftState) -> None:
        """Add one sample."""
        e, n = float(s.pos_enu_m[0]), float(s.pos_enu_m[1])
        track = self._track
        if track is None:
            ct = (e - self._origin_xy[0]) * self._right_xy[0] + (
                n - self._origin_xy[1]
            ) * self._right_xy[1]
            along = (e - self._origin_xy[0]) * self._along_xy[0] + (
                n - self._origin_xy[1]
            ) * self._along_xy[1]
            err = wrap_pi(s.heading_rad - self._heading0)
            dalt = abs(s.alt_msl_m - self._alt0)
        else:
            self._segment, ct, along, course = track.locate(e, n, self._segment)
            err = wrap_pi(s.course_rad - course)
            dalt = abs(s.alt_msl_m - track.altitude_m(along))
        self._last = ct
        if abs(ct) > abs(self._max):
            self._max = ct
        self._last_heading_err = err
        self._max_heading = max(self._max_heading, abs(err))
        self._max_alt = max(self._max_alt, dalt)
        t0, e0, n0 = self._prev
        self._prev = (s.t_s, e, n)
        self._path_m += math.hypot(e - e0, n - n0)
        self._along_m = along
        if abs(ct) > OFF_ROUTE_CROSS_TRACK_M or dalt > OFF_ROUTE_ALTITUDE_M:
            self._off_s += s.t_s - t0

    def summary(self) -> RouteSummary:
        """The route metrics so far."""
        return RouteSummary(
            self.aircraft,
            self._max,
            self._last,
            self._last_heading_err,
            extra_path_m=self._path_m - self._along_m,
            max_heading_change_rad=self._max_heading,
            max_altitude_change_m=self._max_alt,
            time_off_route_s=self._off_s,
        )
