"""Campaign statistics: per-method NMAC and LoWC rates with Wilson intervals, risk ratios
against ``none`` on the same (encounter, seed) pairs, and induced and resolved events.

Risk ratio (as ACAS X and DAA standards are judged): P(NMAC | method) / P(NMAC | none)
over the runs both flew; the LoWC ratio likewise. An *induced* event is a loss with the
method on an encounter and seed where ``none`` had none; a *resolved* one the reverse.
"""

import math
from dataclasses import dataclass
from typing import Any

Z_95 = 1.959963984540054  # the standard normal's 97.5 % quantile


def wilson(k: int, n: int, z: float = Z_95) -> tuple[float, float]:
    """Wilson score interval of a proportion ``k``/``n`` (95 % by default); (0, 1) for n = 0."""
    if n <= 0:
        return (0.0, 1.0)
    p = k / n
    denom = 1.0 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denom
    return (max(0.0, centre - half), min(1.0, centre + half))


def ratio_interval(
    k1: int, n1: int, k0: int, n0: int, z: float = Z_95
) -> tuple[float, float, float]:
    """Risk ratio (k1/n1)/(k0/n0) with Katz's log interval; with no event for the method,
    the ratio is 0 and the upper bound that of a 0.5 continuity correction (the lower is 0).
    NaN when the baseline has no event (no ratio to speak of)."""
    if n1 == 0 or n0 == 0 or k0 == 0:
        return (math.nan, math.nan, math.nan)
    if k1 == 0:
        a, b = 0.5, k0 + 0.5
        m1, m0 = n1 + 0.5, n0 + 0.5
        rr = 0.0
    else:
        a, b, m1, m0 = k1, k0, n1, n0
        rr = (k1 / n1) / (k0 / n0)
    se = math.sqrt(1 / a - 1 / m1 + 1 / b - 1 / m0)
    point = (a / m1) / (b / m0)
    lower = 0.0 if k1 == 0 else point * math.exp(-z * se)
    return (rr, lower, point * math.exp(z * se))


@dataclass(frozen=True)
class MethodStats:
    """One method's aggregate over a campaign (see the module docstring)."""

    method: str
    runs: int
    errors: int
    nmac: int
    lowc: int
    nmac_ci: tuple[float, float]
    lowc_ci: tuple[float, float]
    paired: int
    risk_ratio: tuple[float, float, float]
    lowc_ratio: tuple[float, float, float]
    induced_nmac: int
    induced_lowc: int
    resolved_nmac: int
    resolved_lowc: int
    mean_lowc_s: float
    median_min_3d_m: float
    plan_compute_mean_s: float
    plan_compute_max_s: float
    lost: int = 0
    min_min_3d_m: float = math.nan
    max_lowc_s: float = math.nan

    @property
    def nmac_rate(self) -> float:
        """NMAC per run flown."""
        return self.nmac / self.runs if self.runs else math.nan

    @property
    def lowc_rate(self) -> float:
        """LoWC per run flown."""
        return self.lowc / self.runs if self.runs else math.nan


def paired_runs(rows: list[dict[str, Any]], method: str) -> list[tuple[dict, dict]]:
    """(none's row, the method's row) of every encounter and seed both flew without error."""
    ok = [r for r in rows if r["status"] == "ok"]
    base = {(r["encounter_id"], r["seed"]): r for r in ok if r["method"] == "none"}
    return [
        (base[(r["encounter_id"], r["seed"])], r)
        for r in ok
        if r["method"] == method and (r["encounter_id"], r["seed"]) in base
    ]


def method_stats(rows: list[dict[str, Any]], method: str) -> MethodStats:
    """The aggregate of one method over the campaign's rows."""
    mine = [r for r in rows if r["method"] == method]
    ok = [r for r in mine if r["status"] == "ok"]
    n = len(ok)
    k_nmac = sum(bool(r["nmac"]) for r in ok)
    k_lowc = sum(bool(r["lowc"]) for r in ok)
    pairs = paired_runs(rows, method) if method != "none" else []
    b_nmac = sum(bool(b["nmac"]) for b, _ in pairs)
    b_lowc = sum(bool(b["lowc"]) for b, _ in pairs)
    m_nmac = sum(bool(m["nmac"]) for _, m in pairs)
    m_lowc = sum(bool(m["lowc"]) for _, m in pairs)
    np_ = len(pairs)
    nan3 = (math.nan, math.nan, math.nan)
    seps = sorted(r["min_3d_m"] for r in ok if r["min_3d_m"] is not None)
    compute = [r["plan_compute_mean_s"] for r in ok if r.get("plan_compute_mean_s") is not None]
    maxes = [r["plan_compute_max_s"] for r in ok if r.get("plan_compute_mean_s") is not None]
    return MethodStats(
        method=method,
        runs=n,
        errors=sum(r["status"] == "error" for r in mine),
        nmac=k_nmac,
        lowc=k_lowc,
        nmac_ci=wilson(k_nmac, n),
        lowc_ci=wilson(k_lowc, n),
        paired=np_,
        risk_ratio=ratio_interval(m_nmac, np_, b_nmac, np_) if pairs else nan3,
        lowc_ratio=ratio_interval(m_lowc, np_, b_lowc, np_) if pairs else nan3,
        induced_nmac=sum(bool(m["nmac"]) and not b["nmac"] for b, m in pairs),
        induced_lowc=sum(bool(m["lowc"]) and not b["lowc"] for b, m in pairs),
        resolved_nmac=sum(bool(b["nmac"]) and not m["nmac"] for b, m in pairs),
        resolved_lowc=sum(bool(b["lowc"]) and not m["lowc"] for b, m in pairs),
        mean_lowc_s=sum(r["lowc_s"] or 0.0 for r in ok) / n if n else math.nan,
        median_min_3d_m=seps[len(seps) // 2] if seps else math.nan,
        plan_compute_mean_s=sum(compute) / len(compute) if compute else math.nan,
        plan_compute_max_s=max(maxes) if maxes else math.nan,
        lost=sum(r["status"] == "lost" for r in mine),
        min_min_3d_m=seps[0] if seps else math.nan,
        max_lowc_s=max((r["lowc_s"] or 0.0 for r in ok), default=math.nan),
    )


@dataclass(frozen=True)
class CostStats:
    """One method's operational cost over the runs it flew without error: the mean and the
    largest of each per-run figure (NaN where no run reports it).

    Attributes
    ----------
    method : str
        The method.
    runs : int
        Runs counted.
    extra_path_m : tuple[float, float]
        Extra path length: the horizontal path flown less the distance made good along
        the original track [m].
    heading_change_deg : tuple[float, float]
        Largest heading change from the original heading, per run [deg].
    altitude_change_m : tuple[float, float]
        Largest altitude change from the original altitude, per run [m].
    time_off_route_s : tuple[float, float]
        Time off the route (beyond 100 m or 30 m of it) [s].
    plans : tuple[float, float]
        Plans made (plan changes) per run.
    plan_compute_ms : tuple[float, float]
        Compute per plan: the mean of the runs' means, and the largest [ms].
    lowc_small_uas : int
        Runs that lost the small-UAS well clear (2000 ft and 250 ft at once).
    lowc_small_uas_ci : tuple[float, float]
        Its rate's Wilson 95 % interval.
    lowc_small_uas_ratio : tuple[float, float, float]
        Its ratio against ``none`` on the same encounters and seeds, with its interval.
    """

    method: str
    runs: int
    extra_path_m: tuple[float, float]
    heading_change_deg: tuple[float, float]
    altitude_change_m: tuple[float, float]
    time_off_route_s: tuple[float, float]
    plans: tuple[float, float]
    plan_compute_ms: tuple[float, float]
    lowc_small_uas: int
    lowc_small_uas_ci: tuple[float, float]
    lowc_small_uas_ratio: tuple[float, float, float]


def _mean_max(values: list[Any], scale: float = 1.0) -> tuple[float, float]:
    got = [float(v) * scale for v in values if v is not None and not math.isnan(float(v))]
    return (sum(got) / len(got), max(got)) if got else (math.nan, math.nan)


def method_costs(rows: list[dict[str, Any]], method: str) -> CostStats:
    """The operational cost of one method over the campaign's rows."""
    ok = [r for r in rows if r["method"] == method and r["status"] == "ok"]
    col = lambda name: [r.get(name) for r in ok]  # noqa: E731
    compute = _mean_max(col("plan_compute_mean_s"), 1e3)
    largest = _mean_max(col("plan_compute_max_s"), 1e3)[1]
    k = sum(bool(r.get("lowc_small_uas")) for r in ok)
    pairs = paired_runs(rows, method) if method != "none" else []
    b = sum(bool(x.get("lowc_small_uas")) for x, _ in pairs)
    m = sum(bool(y.get("lowc_small_uas")) for _, y in pairs)
    nan3 = (math.nan, math.nan, math.nan)
    return CostStats(
        method=method,
        runs=len(ok),
        extra_path_m=_mean_max(col("extra_path_m")),
        heading_change_deg=_mean_max(col("max_heading_change_deg")),
        altitude_change_m=_mean_max(col("max_altitude_change_m")),
        time_off_route_s=_mean_max(col("time_off_route_s")),
        plans=_mean_max(col("plans")),
        plan_compute_ms=(compute[0], largest),
        lowc_small_uas=k,
        lowc_small_uas_ci=wilson(k, len(ok)),
        lowc_small_uas_ratio=ratio_interval(m, len(pairs), b, len(pairs)) if pairs else nan3,
    )
