"""The campaign's results: a Parquet dataset (pyarrow), one row per (encounter, method, seed).

Rows are written in parts (``runs/part-NNNNNN.parquet``), each to a temporary name first
and renamed when complete, so a campaign stopped at any moment (Ctrl-C, a crash) leaves a
dataset that reads, and a resumed one skips the keys already there. Every part has the one
schema :data:`SCHEMA`; an encounter's own parameters are a JSON column (sources differ in
them) beside its straight-line geometry, which every source has.
"""

import os
from collections.abc import Iterable
from pathlib import Path
from typing import Any

import pyarrow as pa
import pyarrow.parquet as pq

RUNS = "runs"
_F, _S, _B, _I = pa.float64(), pa.string(), pa.bool_(), pa.int64()
SCHEMA = pa.schema(
    [
        ("campaign", _S), ("encounter_id", _S), ("method", _S), ("seed", _I), ("source", _S),
        ("params_json", _S),
        ("g_relative_heading_deg", _F), ("g_relative_bearing_deg", _F), ("g_t_cpa_s", _F),
        ("g_hmd_m", _F), ("g_vmd_m", _F), ("g_initial_range_m", _F),
        ("status", _S), ("error", _S), ("stop_reason", _S),
        ("min_3d_m", _F), ("min_horizontal_m", _F), ("min_vertical_m", _F), ("t_cpa_s", _F),
        ("nmac", _B), ("lowc", _B), ("lowc_s", _F), ("t_lowc_s", _F),
        ("lowc_small_uas", _B), ("lowc_small_uas_s", _F),
        ("first_alert_s", _F), ("warning_time_s", _F),
        ("route_deviation_m", _F), ("final_cross_track_m", _F), ("extra_path_m", _F),
        ("max_heading_change_deg", _F), ("max_altitude_change_m", _F), ("time_off_route_s", _F),
        ("planner", _S), ("planner_entry", _S),
        ("plans", _I), ("plan_revisions", _I), ("first_turn_deg", _F), ("planner_calls", _I),
        ("planner_total_s", _F),
        ("plan_compute_mean_s", _F), ("plan_compute_max_s", _F),
        ("sim_s", _F), ("wall_s", _F), ("log", _S),
    ]
)  # fmt: skip


def _part_paths(out_dir: Path) -> list[Path]:
    folder = out_dir / RUNS
    return sorted(folder.glob("part-*.parquet")) if folder.is_dir() else []


def read_rows(out_dir: Path) -> pa.Table:
    """Every row written so far (an empty table with :data:`SCHEMA` when none)."""
    parts = [pq.read_table(p, schema=SCHEMA) for p in _part_paths(out_dir)]
    return pa.concat_tables(parts) if parts else SCHEMA.empty_table()


def done_keys(out_dir: Path) -> set[tuple[str, str, int]]:
    """The (encounter id, method, seed) of every row written so far."""
    t = read_rows(out_dir).select(["encounter_id", "method", "seed"]).to_pydict()
    return set(zip(t["encounter_id"], t["method"], t["seed"], strict=True))


class ResultWriter:
    """Buffers rows and writes them as parts of the dataset.

    Parameters
    ----------
    out_dir : pathlib.Path
        The campaign's output folder.
    every : int
        Rows per part (a part is also written by :meth:`flush`).
    """

    def __init__(self, out_dir: Path, every: int = 50) -> None:
        self._folder = out_dir / RUNS
        self._folder.mkdir(parents=True, exist_ok=True)
        self._rows: list[dict[str, Any]] = []
        self._every = every
        existing = _part_paths(out_dir)
        self._next = int(existing[-1].stem.split("-")[1]) + 1 if existing else 0
        self.written = 0

    def add(self, row: dict[str, Any]) -> None:
        """Buffer one row; write a part when ``every`` are buffered."""
        self._rows.append(row)
        if len(self._rows) >= self._every:
            self.flush()

    def extend(self, rows: Iterable[dict[str, Any]]) -> None:
        """Buffer several rows."""
        for r in rows:
            self.add(r)

    def flush(self) -> None:
        """Write the buffered rows as one part (atomically: temporary name, then rename)."""
        if not self._rows:
            return
        columns = {f.name: [r.get(f.name) for r in self._rows] for f in SCHEMA}
        table = pa.Table.from_pydict(columns, schema=SCHEMA)
        final = self._folder / f"part-{self._next:06d}.parquet"
        tmp = final.with_suffix(".parquet.tmp")
        pq.write_table(table, tmp)
        os.replace(tmp, final)
        self._next += 1
        self.written += len(self._rows)
        self._rows = []
