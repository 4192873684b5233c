"""The comparison of ``harness.plan.bands.compute`` with DAIDALUS's bands in
``tests/golden/bands/daidalus_bands.json`` (its README says how the file was made).

Each golden step gives the ownship's and the intruders' states in DAIDALUS's local Euclidean
frame (ENU, SI) and DAIDALUS's bands as a partition of their range into ``NONE`` (free) and
``MID`` (the corrective region: in conflict). The conflict bands are the ``MID`` intervals,
touching ones joined; ours are :func:`compute`'s on the same states. A band is matched with
the one of the other side it overlaps; an edge's difference is that of the matched bands' ends.

A band on one side only is **near-tangent**, and tolerated, when it is narrower than
``TANGENT_DEG`` / ``TANGENT_FPM`` (two DAIDALUS steps): a candidate that only grazes the
volume, which DAIDALUS's stepping (0.05°, 5 ft/min) may see or miss. Any other band on one
side only is a mismatch.
"""

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from harness.plan.bands import compute

GOLDEN = Path(__file__).resolve().parents[2] / "golden" / "bands" / "daidalus_bands.json"
FPM_TO_MPS = 0.3048 / 60.0  # [m/s per ft/min]
DAIDALUS_STEP_DEG = 0.05  # [deg] step_hdir of daidalus_instantaneous_60s.conf
DAIDALUS_STEP_FPM = 5.0  # [ft/min] step_vs of daidalus_instantaneous_60s.conf
TANGENT_DEG = 2.0 * DAIDALUS_STEP_DEG  # [deg] a narrower one-sided band is near-tangent
TANGENT_FPM = 2.0 * DAIDALUS_STEP_FPM  # [ft/min] likewise for vertical speeds

Band = tuple[float, float]


@dataclass
class Comparison:
    """The outcome of comparing every golden step.

    Attributes
    ----------
    steps : int
        Time steps compared.
    direction_steps, vertical_steps : int
        Steps where DAIDALUS has some direction / vertical-speed band.
    direction_edges, vertical_edges : int
        Band edges matched (two per band).
    direction_max_deg : float
        Largest difference of a matched direction edge [deg].
    vertical_max_fpm : float
        Largest difference of a matched vertical-speed edge [ft/min].
    losses : int
        Intruder loss intervals compared (both sides have one).
    loss_max_s : float
        Largest difference of a loss interval's ends [s].
    tangent : list[str]
        The tolerated near-tangent bands, one line each.
    mismatches : list[str]
        Everything else that differs, one line each.
    """

    steps: int = 0
    direction_steps: int = 0
    vertical_steps: int = 0
    direction_edges: int = 0
    vertical_edges: int = 0
    direction_max_deg: float = 0.0
    vertical_max_fpm: float = 0.0
    losses: int = 0
    loss_max_s: float = 0.0
    tangent: list[str] = field(default_factory=list)
    mismatches: list[str] = field(default_factory=list)

    def table(self) -> str:
        """The comparison as the markdown table ``docs/bands.md`` shows."""
        loss = "< 10⁻⁹" if self.loss_max_s < 1e-9 else f"{self.loss_max_s:.1e}"
        rows = [
            ("time steps compared (6 encounters)", f"{self.steps}"),
            ("… with direction bands", f"{self.direction_steps}"),
            ("… with vertical-speed bands", f"{self.vertical_steps}"),
            ("direction band edges matched", f"{self.direction_edges}"),
            ("largest direction edge difference [°]", f"{self.direction_max_deg:.3f}"),
            ("vertical-speed band edges matched", f"{self.vertical_edges}"),
            ("largest vertical-speed edge difference [ft/min]", f"{self.vertical_max_fpm:.1f}"),
            ("loss-of-well-clear intervals compared", f"{self.losses}"),
            ("largest loss-interval difference [s]", loss),
            ("bands missing or extra", f"{len(self.mismatches)}"),
            ("near-tangent bands tolerated", f"{len(self.tangent)}"),
        ]
        lines = ["| DAIDALUS v2.0.4 check | value |", "|---|---:|"]
        lines += [f"| {k} | {v} |" for k, v in rows]
        return "\n".join(lines)


def load() -> list[tuple[str, dict[str, Any]]]:
    """Every golden step with its file's name."""
    data = json.loads(GOLDEN.read_text(encoding="utf-8"))
    return [(e["file"], s) for e in data["encounters"] for s in e["steps"]]


def conflict_bands(partition: list[list[Any]]) -> list[Band]:
    """DAIDALUS's in-conflict intervals of a partition, touching ones joined."""
    out: list[Band] = []
    for lo, hi, region in partition:
        if region == "NONE":
            continue
        if out and abs(lo - out[-1][1]) < 1e-9:
            out[-1] = (out[-1][0], hi)
        else:
            out.append((lo, hi))
    return out


def states(step: dict[str, Any]) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """A step's ownship position and velocity, shape (3,), and the intruders', (N, 3) [m, m/s]."""
    traffic = step["traffic"]
    pos = np.array([t["s_m"] for t in traffic], dtype=float).reshape(-1, 3)
    vel = np.array([t["v_mps"] for t in traffic], dtype=float).reshape(-1, 3)
    return np.array(step["own"]["s_m"]), np.array(step["own"]["v_mps"]), pos, vel


def _match(
    ours: list[Band], theirs: list[Band], tangent: float, where: str, out: Comparison
) -> list[float]:
    """The edge differences of the bands matched by overlap; one-sided bands noted."""
    diffs: list[float] = []
    used: set[int] = set()
    for lo, hi in theirs:
        k = next(
            (i for i, (a, b) in enumerate(ours) if i not in used and a <= hi and lo <= b),
            None,
        )
        if k is None:
            kind = out.tangent if hi - lo < tangent else out.mismatches
            kind.append(f"{where}: DAIDALUS's band ({lo:.3f}, {hi:.3f}) is not ours")
            continue
        used.add(k)
        diffs += [abs(ours[k][0] - lo), abs(ours[k][1] - hi)]
    for i, (a, b) in enumerate(ours):
        if i not in used:
            kind = out.tangent if b - a < tangent else out.mismatches
            kind.append(f"{where}: our band ({a:.3f}, {b:.3f}) is not DAIDALUS's")
    return diffs


def compare() -> Comparison:
    """Compare every golden step (module docstring)."""
    out = Comparison()
    for name, step in load():
        out.steps += 1
        where = f"{name} t={step['t_s']:g} s"
        po, vo, pi, vi = states(step)
        bands = compute(po, vo, pi, vi, lookahead_s=60.0)
        ours_d = [(math.degrees(a), math.degrees(b)) for a, b in bands.direction_rad]
        ours_v = [(a / FPM_TO_MPS, b / FPM_TO_MPS) for a, b in bands.vertical_speed_mps]
        ref_d = conflict_bands(step["direction_deg"])
        ref_v = conflict_bands(step["vertical_speed_fpm"])
        out.direction_steps += bool(ref_d)
        out.vertical_steps += bool(ref_v)
        d = _match(ours_d, ref_d, TANGENT_DEG, f"{where} direction", out)
        v = _match(ours_v, ref_v, TANGENT_FPM, f"{where} vertical speed", out)
        out.direction_edges += len(d)
        out.vertical_edges += len(v)
        out.direction_max_deg = max([out.direction_max_deg, *d])
        out.vertical_max_fpm = max([out.vertical_max_fpm, *v])
        for intruder, loss in zip(step["traffic"], bands.loss_s, strict=True):
            ref = intruder["loss_s"]
            if (ref is None) != (loss is None):
                out.mismatches.append(f"{where} {intruder['id']}: loss {loss} vs DAIDALUS {ref}")
            elif ref is not None and loss is not None:
                out.losses += 1
                out.loss_max_s = max(out.loss_max_s, abs(loss[0] - ref[0]), abs(loss[1] - ref[1]))
    return out
