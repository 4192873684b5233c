"""Replay figures of a grid-MDP run in the style of the thesis's Figs. 6.3–6.7: the grid with
the intruders' tracks, the policy's paths and the flown path; the desired (smoothed) path
against the flown one; the x and y errors against time with the ±0.35 m and ±0.8 m bands;
the accumulated errors."""

import re
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from harness.metrics.path_tracking import X_BAND_M, Y_BAND_M
from harness.replay.reader import RunLog

_POINT = re.compile(r"\((-?\d+(?:\.\d+)?), (-?\d+(?:\.\d+)?)\)")


def has_mdp(log: RunLog) -> bool:
    """True when the log's ownship flew the grid-MDP planner."""
    return bool(log.summary and any(a.planner == "mdp" for a in log.summary.avoidance))


def path_errors(log: RunLog, aircraft: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The logged desired points and the flown positions at the same ticks.

    Returns
    -------
    tuple of numpy.ndarray
        Times, shape (N,) [s]; desired (east, north), shape (N, 2) [m]; flown, shape
        (N, 2) [m] — at the log ticks where a path was flown.
    """
    rows = [r for r in log.topics.get(f"/aircraft/{aircraft}/reference", []) if "path_east_m" in r]
    t = np.array([r["t_s"] for r in rows], dtype=float)
    desired = np.array([[r["path_east_m"], r["path_north_m"]] for r in rows]).reshape(-1, 2)
    tr = log.tracks[aircraft]
    k = np.clip(np.searchsorted(tr.t_s, t - 1e-6), 0, len(tr.t_s) - 1)
    return t, desired, tr.pos_enu_m[k, :2]


def _plans(log: RunLog, aircraft: str) -> list[tuple[float, np.ndarray]]:
    """(time [s], waypoints (W, 2) [m]) of every plan sent: from ``/planner`` when the log
    has it, else from the plans' notes on ``/events``."""
    records = [r for r in log.topics.get("/planner", []) if r.get("aircraft") == aircraft]
    out = [
        (float(r["t_s"]), np.array(r["waypoints_enu_m"], dtype=float))
        for r in records
        if r.get("sent") and r.get("waypoints_enu_m")
    ]
    if out:
        return out
    for e in log.events:
        if e.get("aircraft") == aircraft and "waypoints" in e.get("detail", ""):
            pts = _POINT.findall(e["detail"].split("waypoints", 1)[1])
            out.append((float(e["t_s"]), np.array(pts, dtype=float).reshape(-1, 2)))
    return out


def plot_mdp(log: RunLog, folder: Path, grid: dict[str, Any]) -> list[Path]:
    """Write Figs. 6.3–6.7 of the run; returns their paths.

    Parameters
    ----------
    log : RunLog
        The log read back.
    folder : pathlib.Path
        Output folder (exists).
    grid : dict
        The planner's grid: ``cells`` (nx, ny), ``cell_m`` [m], ``area_origin_enu_m``
        (east, north) [m], ``goal_enu_m`` [m], ``d_safe_m`` [m].
    """
    assert log.summary is not None
    own = next(a.aircraft for a in log.summary.avoidance if a.planner == "mdp")
    name = log.scenario.get("name", log.path.stem)
    t, desired, flown = path_errors(log, own)
    err = flown - desired
    return [
        _grid_figure(log, own, grid, folder / f"{name}-fig6-3-grid.png"),
        _desired_figure(log, own, desired, folder / f"{name}-fig6-4-path.png"),
        _error_figure(t, err[:, 0], X_BAND_M, "x (east)", folder / f"{name}-fig6-5-x-error.png"),
        _error_figure(t, err[:, 1], Y_BAND_M, "y (north)", folder / f"{name}-fig6-6-y-error.png"),
        _accumulated_figure(t, err, folder / f"{name}-fig6-7-accumulated.png"),
    ]


def _grid_figure(log: RunLog, own: str, grid: dict[str, Any], path: Path) -> Path:
    nx, ny = grid["cells"]
    cell = float(grid["cell_m"])
    x0, y0 = grid["area_origin_enu_m"]
    fig, ax = plt.subplots(figsize=(8, 8))
    for i in range(nx + 1):
        ax.plot([x0 + i * cell] * 2, [y0, y0 + ny * cell], color="0.9", lw=0.5)
    for j in range(ny + 1):
        ax.plot([x0, x0 + nx * cell], [y0 + j * cell] * 2, color="0.9", lw=0.5)
    tracks: dict[int, list[list[float]]] = {}
    for msg in log.topics.get("/sa/tracks", []):
        for tr in msg.get("tracks", []):
            tracks.setdefault(int(tr["icao"]), []).append(tr["pos_enu_m"][:2])
    for n, (icao, pts) in enumerate(sorted(tracks.items())):
        p = np.array(pts)
        ax.plot(p[:, 0], p[:, 1], color="tab:red", lw=1.5, label="intruders (tracks)" if n == 0
                else None)  # fmt: skip
        ax.annotate(f"{icao:06X}", p[0], fontsize=7, color="tab:red")
        ax.annotate("", xy=p[-1], xytext=p[max(0, len(p) - 10)],
                    arrowprops={"arrowstyle": "->", "color": "tab:red"})  # fmt: skip
    plans = _plans(log, own)
    for n, (_, wp) in enumerate(plans):
        last = n == len(plans) - 1
        ax.plot(wp[:, 0], wp[:, 1], "o-" if last else "-", color="tab:blue", ms=3,
                lw=1.8 if last else 0.6, alpha=1.0 if last else 0.35,
                label="MDP policy path (last; earlier faint)" if last else None)  # fmt: skip
    tr = log.tracks[own]
    ax.plot(tr.pos_enu_m[:, 0], tr.pos_enu_m[:, 1], color="k", lw=1.2, label=f"{own} flown")
    gx, gy = grid["goal_enu_m"]
    ax.add_patch(plt.Rectangle((gx - cell / 2, gy - cell / 2), cell, cell, color="tab:green"))
    ax.plot([], [], "s", color="tab:green", label="goal cell")
    if log.summary is not None:
        for pair in log.summary.pairs:
            if pair.a == own:
                b = np.array(pair.cpa_b_enu_m)
                ax.add_patch(plt.Circle((b[0], b[1]), grid["d_safe_m"], fill=False, ls="--",
                                        color="tab:red", lw=0.8))  # fmt: skip
    ax.set_xlim(x0 - cell, x0 + (nx + 1) * cell)
    ax.set_ylim(y0 - cell, y0 + (ny + 1) * cell)
    ax.set_aspect("equal")
    ax.set_xlabel("east [m]")
    ax.set_ylabel("north [m]")
    ax.set_title(f"{log.scenario.get('name', '')}: grid, intruders, MDP path (Fig. 6.3); "
                 "dashed: d_safe at each closest approach", fontsize=9)  # fmt: skip
    ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _desired_figure(log: RunLog, own: str, desired: np.ndarray, path: Path) -> Path:
    tr = log.tracks[own]
    fig, ax = plt.subplots(figsize=(8, 8))
    ax.plot(desired[:, 0], desired[:, 1], color="tab:green", lw=2.5, label="desired (smoothed)")
    ax.plot(tr.pos_enu_m[:, 0], tr.pos_enu_m[:, 1], color="tab:red", lw=1.0, label="flown")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("east [m]")
    ax.set_ylabel("north [m]")
    ax.set_title("trajectory of the UAV: desired against flown (Fig. 6.4)")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _error_figure(t: np.ndarray, e: np.ndarray, band: float, axis: str, path: Path) -> Path:
    fig, ax = plt.subplots(figsize=(9, 4))
    ax.plot(t, e, lw=1.0)
    for s in (-band, band):
        ax.axhline(s, color="red", ls="--", lw=1)
    within = float(np.mean(np.abs(e) <= band)) if len(e) else float("nan")
    peak = float(np.max(np.abs(e))) if len(e) else float("nan")
    ax.set_title(f"{axis} position error: {100 * within:.1f} % within ±{band:g} m, "
                 f"peak {peak:.2f} m")  # fmt: skip
    ax.set_xlabel("time [s]")
    ax.set_ylabel(f"{axis[0]} error [m]")
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _accumulated_figure(t: np.ndarray, err: np.ndarray, path: Path) -> Path:
    fig, ax = plt.subplots(figsize=(9, 4))
    acc = np.cumsum(np.abs(err), axis=0)
    for k, label in enumerate(("x (east)", "y (north)")):
        total = acc[-1, k] if len(acc) else float("nan")
        ax.plot(t, acc[:, k], label=f"{label}: Σ|e| = {total:.2f} m")
    ax.set_title("accumulated errors over the log's samples (Fig. 6.7)")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("Σ|e| [m]")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
