"""Every method on one route of waypoints: ``scenarios/encounters/route_dogleg.yaml`` flown
without avoidance and with each built-in planner's section alone, its figures for
``docs/methods.md`` (``scripts/methods_doc.py --route``; tests/campaign/test_methods_doc.py
holds the page to them).

Per method: the closest approach to each intruder [m], NMACs, the waypoints reached, the
hand-backs to the waypoints (the pilot's ``route`` events after the first), and the route's
cost against the route as the pilot flies it unavoided (``harness.metrics.route``): extra
path [m], time off the route [s], the largest cross-track distance [m] and the cross-track
distance at the end [m].
"""

import tempfile
from pathlib import Path
from typing import Any

from harness.errors import HarnessError
from harness.run.batch import Job, run_jobs

METHODS = ("none", "dgg", "bbo", "mdp", "mdp3d", "bands")


def _jobs(path: Path, log_dir: str) -> list[Job]:
    jobs = []
    for method in METHODS:
        if method == "none":
            jobs.append(Job(str(path), None, (), False, log_dir))
        else:
            over = (f"aircraft.0.pilot.planner.type={method}",)
            jobs.append(Job(str(path), None, over, True, str(Path(log_dir) / method)))
    return jobs


def fly_route_methods(path: Path, workers: int | None = None) -> dict[str, Any]:
    """Fly the route scenario ``path`` with every method (no avoidance, then each planner's
    section alone); the figures of each, JSON-able (module docstring)."""
    from harness.replay.reader import read_log

    with tempfile.TemporaryDirectory(prefix="route-methods-") as tmp:
        jobs = _jobs(path, tmp)
        for job in jobs:
            assert job.log_dir is not None
            Path(job.log_dir).mkdir(parents=True, exist_ok=True)
        results = run_jobs(jobs, workers)
        out: dict[str, Any] = {"scenario": path.stem, "methods": {}}
        for method, result in zip(METHODS, results, strict=True):
            summary = result.summary
            if summary is None or result.error is not None:
                raise HarnessError(f"{path.name} with {method}: {result.error}")
            (log,) = Path(result.job.log_dir or tmp).glob("*.mcap")
            events = [e for e in read_log(log).events if e.get("aircraft") == "ownship"]
            (route,) = summary["route"]
            pairs = {p["b"] if p["a"] == "ownship" else p["a"]: p for p in summary["pairs"]}
            out["methods"][method] = {
                "min_3d_m": {k: p["min_3d_m"] for k, p in sorted(pairs.items())},
                "nmacs": sum(bool(p["nmac"]) for p in pairs.values()),
                "waypoints_reached": [e["index"] for e in events if e["kind"] == "waypoint"],
                "hand_backs": sum(e["kind"] == "route" for e in events) - 1,
                "extra_path_m": route["extra_path_m"],
                "time_off_route_s": route["time_off_route_s"],
                "max_cross_track_m": route["max_cross_track_m"],
                "final_cross_track_m": route["final_cross_track_m"],
            }
    return out


def route_block(data: dict[str, Any]) -> str:
    """The Markdown table of :func:`fly_route_methods`'s figures."""
    methods = data["methods"]
    intruders = list(next(iter(methods.values()))["min_3d_m"])
    head = [
        "method",
        *(f"closest to `{i}` [m]" for i in intruders),
        "NMACs",
        "waypoints reached",
        "hand-backs",
        "extra path [m]",
        "time off route [s]",
        "largest cross-track [m]",
        "cross-track at the end [m]",
    ]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for method, m in methods.items():
        cells = [
            f"`{method}`",
            *(f"{m['min_3d_m'][i]:.0f}" for i in intruders),
            str(m["nmacs"]),
            ", ".join(str(i) for i in m["waypoints_reached"]) or "—",
            str(m["hand_backs"]),
            f"{m['extra_path_m']:.0f}",
            f"{m['time_off_route_s']:.0f}",
            f"{abs(m['max_cross_track_m']):.0f}",
            f"{abs(m['final_cross_track_m']):.0f}",
        ]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


__all__ = ["METHODS", "fly_route_methods", "route_block"]
