"""The figures a thesis scenario is judged by, read from its run: the closest approach to each
intruder, the touchdown, the path-following error (chapter 6.1) and the flight-control
tracking error e_tra as a time RMS per axis (eq. 84, chapters 5 and 6.2).

``tests/golden/thesis.json`` holds them for chapters 5 and 6 (``scripts/update_thesis_goldens.py``
writes it; ``tests/run/test_thesis_goldens.py`` compares a fresh flight with it).
"""

from pathlib import Path
from typing import Any

from harness.metrics.summary import RunSummary
from harness.replay.control_metrics import control_metrics, read_control_channels


def thesis_figures(summary: RunSummary, ownship: str, log_path: Path | None) -> dict[str, float]:
    """Flat ``{name: value}`` figures of one run (SI; e_tra in degrees): ``min_3d_m.<id>`` per
    intruder, ``landing.*`` when it touched down, ``path.*`` when it flew planned paths, and
    ``e_tra_deg.<axis>`` from the log's control channels when ``log_path`` is given."""
    out: dict[str, float] = {}
    for p in summary.pairs:
        if ownship in (p.a, p.b):
            out[f"min_3d_m.{p.b if p.a == ownship else p.a}"] = p.min_3d_m
    landing = summary.landing
    if landing is not None:
        out["landing.aim_point_distance_m"] = landing.aim_point_distance_m
        out["landing.sink_rate_mps"] = landing.sink_rate_mps
        out["landing.centreline_offset_m"] = landing.centreline_offset_m
    for t in summary.path_tracking:
        if t.aircraft == ownship:
            out["path.x_within_fraction"] = t.x_within_fraction
            out["path.y_within_fraction"] = t.y_within_fraction
            out["path.x_peak_m"] = t.x_peak_m
            out["path.y_peak_m"] = t.y_peak_m
    if log_path is not None:
        channels = read_control_channels(log_path)
        if ownship in channels:
            for axis in control_metrics(channels[ownship]).axes:
                if axis.axis in ("pitch", "roll", "heading"):
                    out[f"e_tra_deg.{axis.axis}"] = axis.e_tra
    return out


KINDS: dict[str, float] = {
    "min_3d_m": 1.0,
    "landing.aim_point_distance_m": 1.0,
    "landing.sink_rate_mps": 0.01,
    "landing.centreline_offset_m": 0.1,
    "path.x_within_fraction": 0.005,
    "path.y_within_fraction": 0.005,
    "path.x_peak_m": 0.1,
    "path.y_peak_m": 0.1,
    "e_tra_deg": 0.005,
}
"""The floor of each figure's tolerance, in its unit: what numerics alone may move it."""


def floor_of(name: str) -> float:
    """The tolerance floor of a figure (:data:`KINDS`, by its name or its prefix)."""
    if name in KINDS:
        return KINDS[name]
    return KINDS[name.split(".", 1)[0]]


def tolerances(
    nominal: dict[str, float], perturbed: dict[str, Any], factor: float
) -> dict[str, float]:
    """Each figure's tolerance: ``factor`` × how far a 1 mm move of the ownship's start moved
    it, and at least its floor."""
    return {
        k: max(factor * abs(float(perturbed[k]) - v), floor_of(k))
        for k, v in nominal.items()
        if k in perturbed
    }


__all__ = ["KINDS", "floor_of", "thesis_figures", "tolerances"]
