"""What every experiment of ``harness reproduce`` is made of: its jobs, and the readers of a
run's ``/summary`` (JSON form) they share."""

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from harness.catalog import find_scenario
from harness.run.batch import Job, JobResult


@dataclass(frozen=True)
class Experiment:
    """One experiment: its jobs and how its figures are read from their results.

    Attributes
    ----------
    name : str
        Key in ``results.json``.
    title : str
        What it reproduces.
    jobs : list[Job]
        The runs it needs.
    collect : callable
        ``collect(results)`` → its figures, ``results`` mapping each job to its result.
    """

    name: str
    title: str
    jobs: list[Job]
    collect: Callable[[dict[Job, JobResult]], dict[str, Any]]


def scenario_path(name: str) -> str:
    """The shipped scenario file of ``name``."""
    return str(find_scenario(name))


def seeds_for(quick: bool, n: int) -> list[int]:
    """Seeds 1…n, or seed 1 alone for a quick run."""
    return [1] if quick else list(range(1, n + 1))


def summary_of(results: dict[Job, JobResult], job: Job) -> dict[str, Any]:
    """A job's ``/summary``; raises when it did not fly."""
    r = results[job]
    if r.summary is None or r.error is not None:
        raise RuntimeError(f"{r.name} (seed {job.seed}): {r.error}")
    return r.summary


def closest_m(summary: dict[str, Any], ownship: str) -> dict[str, float]:
    """Closest approach [m] to each intruder."""
    out = {}
    for p in summary["pairs"]:
        if ownship in (p["a"], p["b"]):
            out[p["b"] if p["a"] == ownship else p["a"]] = p["min_3d_m"]
    return out


def ownship_of(summary: dict[str, Any]) -> str:
    """The ownship's id: the avoiding aircraft, or the first controlled one."""
    avoid = summary.get("avoidance") or []
    if avoid:
        return str(avoid[0]["aircraft"])
    return str(summary["control"][0]["aircraft"])


def touchdown_of(summary: dict[str, Any]) -> dict[str, Any] | None:
    """The touchdown figures of a run, None without one."""
    d = summary.get("landing")
    if not d:
        return None
    keys = ("t_s", "aim_point_distance_m", "sink_rate_mps", "centreline_offset_m", "outcome")
    return {k: d[k] for k in keys}
