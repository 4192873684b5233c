"""``harness bench mdp3d --record-problem``: the §6.2 scenario's MDP at its first replan.

Flies the shipped scenario (``thesis/ch6_mdp3d_landing``, at its own seed) for its first
``probe_s`` seconds only (its duration cut short with ``--set duration_s=…``; nothing in the
flight before the cut depends on the duration), with a log, reads the log's first ``/planner``
record (the 3-D planner's first solve, with the MDP it solved in ``problem``) and writes it to
:data:`harness.plan.mdp.problems.FIRST_REPLAN_3D`, which
:func:`harness.plan.mdp.thesis_3d_problem` rebuilds. The file holds no wall times: the same
scenario and seed write the same bytes.
"""

import json
import tempfile
from pathlib import Path
from typing import Any

from mcap.reader import make_reader

from harness.catalog import find_scenario
from harness.errors import HarnessError
from harness.record.channels import PLANNER_TOPIC
from harness.run.runner import run_scenario
from harness.scenario import load_scenario

__all__ = ["SCENARIO_3D", "first_replan_record", "write_first_replan"]

SCENARIO_3D = "thesis/ch6_mdp3d_landing"
PROBE_S = 10.0  # [s] flown: the first intruder is tracked within the first second


def first_replan_record(scenario: str = SCENARIO_3D, probe_s: float = PROBE_S) -> dict[str, Any]:
    """Fly ``scenario`` for ``probe_s`` [s] and return its first ``/planner`` record.

    Returns
    -------
    dict
        ``scenario`` (the shipped name), ``seed`` and ``record`` (the ``/planner`` message).

    Raises
    ------
    HarnessError
        When no solve happens within ``probe_s``.
    """
    path = find_scenario(scenario)
    sc = load_scenario(path, [f"duration_s={probe_s:g}"])
    with tempfile.TemporaryDirectory() as tmp:
        log_path = Path(tmp) / "first_replan.mcap"
        run_scenario(sc, path.read_text(encoding="utf-8"), log_path)
        with log_path.open("rb") as f:
            messages = make_reader(f).iter_messages(topics=[PLANNER_TOPIC])
            records = [json.loads(m.data) for _, _, m in messages]
    if not records or "problem" not in records[0]:
        raise HarnessError(
            f"{scenario}: no 3-D planner solve with its problem in the first {probe_s:g} s "
            "(expected a /planner record with 'problem')"
        )
    return {"scenario": scenario, "seed": sc.seed, "record": records[0]}


def write_first_replan(out: Path, scenario: str = SCENARIO_3D) -> dict[str, Any]:
    """Write :func:`first_replan_record`'s result as JSON to ``out`` and return it."""
    data = first_replan_record(scenario)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(data, indent=1) + "\n", encoding="utf-8")
    return data
