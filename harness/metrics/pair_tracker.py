"""One aircraft pair's separation minima, sample by sample: the reference tracker in numpy,
its float twin and the compiled sample (``harness/metrics/_separation_step.c``), each held
to the next by the tests.

Horizontal separation is the east-north distance in the scenario's ENU frame, vertical
separation the difference of altitudes above mean sea level, 3-D separation the ENU distance.
Between two samples relative motion is taken as linear, so minima are found between samples
too (exact for straight flight, and within centimetres for turns sampled at 30 Hz).
"""

import math
from array import array
from dataclasses import dataclass
from types import ModuleType

import numpy as np

from harness.geometry import (
    REL_SPEED_EPS_M2PS2,
    tau_from_products_one_s,
    time_of_closest_approach_s,
)
from harness.metrics.pair_summary import (
    MANNED_NMAC,
    SMALL_UAS_HORIZONTAL_M,
    SMALL_UAS_VERTICAL_M,
    NmacVolume,
    PairSummary,
)
from harness.metrics.wellclear import DMOD_M, H_M, HMD_M, TAU_MOD_S, loss_of_well_clear
from harness.world.state import AircraftState

SEPARATION_STEP = "harness.metrics._separation_step"  # the compiled sample (harness.compiled)


@dataclass
class _Sample:
    t: float
    pa: np.ndarray
    pb: np.ndarray
    dz: float


class ReferencePairTracker:
    """One pair's minima with numpy 3-vectors: the plain reference :class:`_PairTracker` is
    checked against (tests/metrics/test_separation.py); not used in runs."""

    def __init__(
        self, a: str, b: str, loss_threshold_m: float, nmac: NmacVolume = MANNED_NMAC
    ) -> None:
        self.a, self.b = a, b
        self.loss_threshold_m = loss_threshold_m
        self.nmac = nmac
        self.time_lost_s = 0.0
        self.prev: _Sample | None = None
        self.h = (np.inf, 0.0)
        self.v = (np.inf, 0.0)
        self.d3 = (np.inf, 0.0, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))
        self.t_nmac: float | None = None
        self.t_lowc: float | None = None
        self.time_lowc_s = 0.0
        self.t_lowc_suas: float | None = None
        self.time_lowc_suas_s = 0.0

    def update(self, sa: AircraftState, sb: AircraftState) -> None:
        cur = _Sample(sa.t_s, sa.pos_enu_m, sb.pos_enu_m, sb.alt_msl_m - sa.alt_msl_m)
        prev = self.prev if self.prev is not None else cur
        self.prev = cur
        dt = cur.t - prev.t
        r0 = prev.pb - prev.pa
        r1 = cur.pb - cur.pa
        dr = r1 - r0
        # Every point of the step is within |dr|/2 of an end: a lower bound of the distance
        # on it. A step farther than the minima so far and the loss threshold changes
        # nothing but the vertical minimum (most of a run, once the closest approach is past).
        x0, y0, z0_ = (float(c) for c in r0)
        x1, y1, z1_ = (float(c) for c in r1)
        half = 0.5 * math.sqrt((x1 - x0) ** 2 + (y1 - y0) ** 2 + (z1_ - z0_) ** 2)
        near3 = min(math.hypot(x0, y0, z0_), math.hypot(x1, y1, z1_)) - half
        nearh = min(math.hypot(x0, y0), math.hypot(x1, y1)) - half
        if near3 <= max(self.d3[0], self.loss_threshold_m):
            # Fraction s in [0, 1] of the interval minimising |r0 + s·dr|.
            s3 = _argmin_fraction(r0, dr)
            d3 = float(np.linalg.norm(r0 + s3 * dr))
            self.time_lost_s += dt * _fraction_within(r0, dr, self.loss_threshold_m)
            if d3 < self.d3[0]:
                pa = prev.pa + s3 * (cur.pa - prev.pa)
                pb = prev.pb + s3 * (cur.pb - prev.pb)
                self.d3 = (d3, prev.t + s3 * dt, _tuple3(pa), _tuple3(pb))
        dh = math.inf
        if nearh <= max(self.h[0], self.nmac.horizontal_m):
            sh = _argmin_fraction(r0[:2], dr[:2])
            dh = float(np.linalg.norm(r0[:2] + sh * dr[:2]))
            if dh < self.h[0]:
                self.h = (dh, prev.t + sh * dt)
        # Vertical: minimum |dz| on the segment, zero if it changes sign.
        z0, z1 = prev.dz, cur.dz
        if z0 * z1 <= 0.0 and z0 != z1:
            sv = z0 / (z0 - z1)
            dv = 0.0
        else:
            sv, dv = (0.0, abs(z0)) if abs(z0) <= abs(z1) else (1.0, abs(z1))
        if dv < self.v[0]:
            self.v = (dv, prev.t + sv * dt)
        if (
            self.t_nmac is None
            and dh < self.nmac.horizontal_m
            and min(abs(z0), abs(z1)) < self.nmac.vertical_m
        ):
            self.t_nmac = cur.t
        rv = sb.vel_enu_mps - sa.vel_enu_mps
        rel = (float(r1[0]), float(r1[1]), cur.dz)
        if loss_of_well_clear(rel, (float(rv[0]), float(rv[1]), float(rv[2]))):
            if self.t_lowc is None:
                self.t_lowc = cur.t
            self.time_lowc_s += dt
        if (
            abs(cur.dz) < SMALL_UAS_VERTICAL_M
            and math.hypot(rel[0], rel[1]) < SMALL_UAS_HORIZONTAL_M
        ):
            if self.t_lowc_suas is None:
                self.t_lowc_suas = cur.t
            self.time_lowc_suas_s += dt

    def summary(self) -> PairSummary:
        return _summary(self)


class _PairTracker:
    """One pair's minima in plain floats (same arithmetic as :class:`ReferencePairTracker`
    without numpy temporaries; its distances are square roots of sums of squares, as the
    compiled step's, where the reference uses ``hypot``): the reference of
    :class:`_CompiledPairTracker`, and the per-tick path where that is not built."""

    def __init__(
        self, a: str, b: str, loss_threshold_m: float, nmac: NmacVolume = MANNED_NMAC
    ) -> None:
        self.a, self.b = a, b
        self.loss_threshold_m = loss_threshold_m
        self.nmac = nmac
        self.time_lost_s = 0.0
        # (t, pa, pb, dz) of the previous sample, positions as float triples.
        self.prev: tuple[float, tuple[float, ...], tuple[float, ...], float] | None = None
        self.h = (math.inf, 0.0)
        self.v = (math.inf, 0.0)
        self.d3: tuple[float, float, tuple[float, float, float], tuple[float, float, float]] = (
            math.inf,
            0.0,
            (0.0, 0.0, 0.0),
            (0.0, 0.0, 0.0),
        )
        self.t_nmac: float | None = None
        self.t_lowc: float | None = None
        self.time_lowc_s = 0.0
        self.t_lowc_suas: float | None = None
        self.time_lowc_suas_s = 0.0

    def update(self, sa: AircraftState, sb: AircraftState) -> None:
        pa1, pb1 = tuple(sa.pos_enu_m.tolist()), tuple(sb.pos_enu_m.tolist())
        t1, dz1 = sa.t_s, sb.alt_msl_m - sa.alt_msl_m
        prev = self.prev if self.prev is not None else (t1, pa1, pb1, dz1)
        self.prev = (t1, pa1, pb1, dz1)
        t0, pa0, pb0, z0 = prev
        dt = t1 - t0
        x0, y0, w0 = pb0[0] - pa0[0], pb0[1] - pa0[1], pb0[2] - pa0[2]
        x1, y1, w1 = pb1[0] - pa1[0], pb1[1] - pa1[1], pb1[2] - pa1[2]
        dx, dy, dw = x1 - x0, y1 - y0, w1 - w0
        # Every point of the step is within |dr|/2 of an end: a lower bound of the distance
        # on it (see ReferencePairTracker.update).
        half = 0.5 * math.sqrt(dx * dx + dy * dy + dw * dw)
        near3 = (
            min(math.sqrt(x0 * x0 + y0 * y0 + w0 * w0), math.sqrt(x1 * x1 + y1 * y1 + w1 * w1))
            - half
        )
        nearh = min(math.sqrt(x0 * x0 + y0 * y0), math.sqrt(x1 * x1 + y1 * y1)) - half
        if near3 <= max(self.d3[0], self.loss_threshold_m):
            s3 = _clip01(_tau3(x0, y0, w0, dx, dy, dw))
            ex, ey, ew = x0 + s3 * dx, y0 + s3 * dy, w0 + s3 * dw
            d3 = math.sqrt(ex * ex + ey * ey + ew * ew)
            self.time_lost_s += dt * _fraction_within_xyz(
                (x0, y0, w0), (dx, dy, dw), self.loss_threshold_m
            )
            if d3 < self.d3[0]:
                pa = (
                    pa0[0] + s3 * (pa1[0] - pa0[0]),
                    pa0[1] + s3 * (pa1[1] - pa0[1]),
                    pa0[2] + s3 * (pa1[2] - pa0[2]),
                )
                pb = (
                    pb0[0] + s3 * (pb1[0] - pb0[0]),
                    pb0[1] + s3 * (pb1[1] - pb0[1]),
                    pb0[2] + s3 * (pb1[2] - pb0[2]),
                )
                self.d3 = (d3, t0 + s3 * dt, pa, pb)
        dh = math.inf
        if nearh <= max(self.h[0], self.nmac.horizontal_m):
            sh = _clip01(tau_from_products_one_s(x0 * dx + y0 * dy, dx * dx + dy * dy))
            ex, ey = x0 + sh * dx, y0 + sh * dy
            dh = math.sqrt(ex * ex + ey * ey)
            if dh < self.h[0]:
                self.h = (dh, t0 + sh * dt)
        # Vertical: minimum |dz| on the segment, zero if it changes sign.
        z1 = dz1
        if z0 * z1 <= 0.0 and z0 != z1:
            sv = z0 / (z0 - z1)
            dv = 0.0
        else:
            sv, dv = (0.0, abs(z0)) if abs(z0) <= abs(z1) else (1.0, abs(z1))
        if dv < self.v[0]:
            self.v = (dv, t0 + sv * dt)
        if (
            self.t_nmac is None
            and dh < self.nmac.horizontal_m
            and min(abs(z0), abs(z1)) < self.nmac.vertical_m
        ):
            self.t_nmac = t1
        va, vb = sa.vel_enu_mps.tolist(), sb.vel_enu_mps.tolist()
        rel_v = (vb[0] - va[0], vb[1] - va[1], vb[2] - va[2])
        if loss_of_well_clear((x1, y1, dz1), rel_v):
            if self.t_lowc is None:
                self.t_lowc = t1
            self.time_lowc_s += dt
        horizontal = math.sqrt(x1 * x1 + y1 * y1)
        if abs(dz1) < SMALL_UAS_VERTICAL_M and horizontal < SMALL_UAS_HORIZONTAL_M:
            if self.t_lowc_suas is None:
                self.t_lowc_suas = t1
            self.time_lowc_suas_s += dt

    def summary(self) -> PairSummary:
        return _summary(self)


class _CompiledPairTracker:
    """:class:`_PairTracker` in one compiled call per sample (``harness.metrics
    ._separation_step``), its state in a flat array of doubles (``FLAT_NAMES``; a NaN time
    is None); held to it bit for bit by tests/metrics/test_separation_step.py."""

    def __init__(
        self,
        a: str,
        b: str,
        loss_threshold_m: float,
        nmac: NmacVolume,
        module: ModuleType,
    ) -> None:
        self.a, self.b = a, b
        self.loss_threshold_m = loss_threshold_m
        start = {
            "H_M": math.inf,
            "V_M": math.inf,
            "D3_M": math.inf,
            "T_NMAC": math.nan,
            "T_LOWC": math.nan,
            "T_LOWC_SUAS": math.nan,
            "LOSS_THRESHOLD": loss_threshold_m,
            "NMAC_H": nmac.horizontal_m,
            "NMAC_V": nmac.vertical_m,
            "SUAS_H": SMALL_UAS_HORIZONTAL_M,
            "SUAS_V": SMALL_UAS_VERTICAL_M,
            "DMOD": DMOD_M,
            "HMD": HMD_M,
            "WC_H": H_M,
            "TAU_MOD": TAU_MOD_S,
            "REL_SPEED_EPS": REL_SPEED_EPS_M2PS2,
        }
        self._index = {name: k for k, name in enumerate(module.FLAT_NAMES)}
        if not set(start) <= set(self._index):
            raise RuntimeError("the compiled separation step's layout differs")
        self.flat = array("d", [start.get(name, 0.0) for name in module.FLAT_NAMES])
        self._tick = module.tick

    def update(self, sa: AircraftState, sb: AircraftState) -> None:
        self._tick(self.flat, sa, sb)

    def summary(self) -> PairSummary:
        f, i = self.flat, self._index

        def time(name: str) -> float | None:
            t = f[i[name]]
            return None if math.isnan(t) else t

        def point(name: str) -> tuple[float, float, float]:
            k = i[name]
            return (f[k], f[k + 1], f[k + 2])

        return PairSummary(
            a=self.a,
            b=self.b,
            min_horizontal_m=f[i["H_M"]],
            t_min_horizontal_s=f[i["H_T"]],
            min_vertical_m=f[i["V_M"]],
            t_min_vertical_s=f[i["V_T"]],
            min_3d_m=f[i["D3_M"]],
            t_min_3d_s=f[i["D3_T"]],
            cpa_a_enu_m=point("CPA_A_E"),
            cpa_b_enu_m=point("CPA_B_E"),
            nmac=time("T_NMAC") is not None,
            t_nmac_s=time("T_NMAC"),
            loss_threshold_m=self.loss_threshold_m,
            time_lost_s=f[i["TIME_LOST"]],
            lowc=time("T_LOWC") is not None,
            t_lowc_s=time("T_LOWC"),
            time_lowc_s=f[i["TIME_LOWC"]],
            lowc_small_uas=time("T_LOWC_SUAS") is not None,
            t_lowc_small_uas_s=time("T_LOWC_SUAS"),
            time_lowc_small_uas_s=f[i["TIME_LOWC_SUAS"]],
        )


def _tau3(x: float, y: float, z: float, vx: float, vy: float, vz: float) -> float:
    """Eq. (16) for one 3-D pair in floats, summed in the order of
    :func:`harness.geometry.time_of_closest_approach_s`."""
    return tau_from_products_one_s(x * vx + y * vy + z * vz, vx * vx + vy * vy + vz * vz)


def _clip01(s: float) -> float:
    return min(1.0, max(0.0, s))


def _fraction_within_xyz(
    r0: tuple[float, float, float], dr: tuple[float, float, float], radius_m: float
) -> float:
    """:func:`_fraction_within` for float triples."""
    (x, y, z), (u, v, w) = r0, dr
    a = u * u + v * v + w * w
    b = 2.0 * (x * u + y * v + z * w)
    c = (x * x + y * y + z * z) - radius_m * radius_m
    if a <= 0.0:
        return 1.0 if c < 0.0 else 0.0
    disc = b * b - 4.0 * a * c
    if disc <= 0.0:
        return 0.0
    root = math.sqrt(disc)
    lo, hi = (-b - root) / (2.0 * a), (-b + root) / (2.0 * a)
    return max(0.0, min(1.0, hi) - max(0.0, lo))


def _summary(p: "ReferencePairTracker | _PairTracker") -> PairSummary:
    return PairSummary(
        a=p.a,
        b=p.b,
        min_horizontal_m=float(p.h[0]),
        t_min_horizontal_s=float(p.h[1]),
        min_vertical_m=float(p.v[0]),
        t_min_vertical_s=float(p.v[1]),
        min_3d_m=float(p.d3[0]),
        t_min_3d_s=float(p.d3[1]),
        cpa_a_enu_m=p.d3[2],
        cpa_b_enu_m=p.d3[3],
        nmac=p.t_nmac is not None,
        t_nmac_s=p.t_nmac,
        loss_threshold_m=p.loss_threshold_m,
        time_lost_s=p.time_lost_s,
        lowc=p.t_lowc is not None,
        t_lowc_s=p.t_lowc,
        time_lowc_s=p.time_lowc_s,
        lowc_small_uas=p.t_lowc_suas is not None,
        t_lowc_small_uas_s=p.t_lowc_suas,
        time_lowc_small_uas_s=p.time_lowc_suas_s,
    )


def _fraction_within(r0: np.ndarray, dr: np.ndarray, radius_m: float) -> float:
    """Fraction of s in [0, 1] with |r0 + s·dr| < radius (roots of a quadratic in s)."""
    a = float(dr @ dr)
    b = 2.0 * float(r0 @ dr)
    c = float(r0 @ r0) - radius_m * radius_m
    if a <= 0.0:
        return 1.0 if c < 0.0 else 0.0
    disc = b * b - 4.0 * a * c
    if disc <= 0.0:
        return 0.0
    root = math.sqrt(disc)
    lo, hi = (-b - root) / (2.0 * a), (-b + root) / (2.0 * a)
    return max(0.0, min(1.0, hi) - max(0.0, lo))


def _argmin_fraction(r0: np.ndarray, dr: np.ndarray) -> float:
    """Fraction s in [0, 1] of a step minimising |r0 + s·dr|: eq. (16) over the step, clipped."""
    return min(1.0, max(0.0, float(time_of_closest_approach_s(r0, dr))))


def _tuple3(v: np.ndarray) -> tuple[float, float, float]:
    return (float(v[0]), float(v[1]), float(v[2]))
