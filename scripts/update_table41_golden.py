"""Rewrite ``tests/golden/table41.json``: Table 4.1's closest approaches with S&A, flown now.

Run from the repository root after an intended change of behaviour, and commit the file:
``.venv/bin/python scripts/update_table41_golden.py [--jobs N]``.
"""

import argparse
import json
import platform
import sys
from pathlib import Path

import jsbsim
import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from harness.run.batch import Job, run_jobs  # noqa: E402
from harness.run.table41 import THESIS_TABLE_4_1_M  # noqa: E402

GOLDEN = ROOT / "tests" / "golden" / "table41.json"
TOLERANCE_M = 5.0  # [m] numerics across platforms and library versions (see the test)


def main() -> int:
    """Fly the four scenarios with sense and avoid and write the golden file; 1 on a failure."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--jobs", type=int, default=None, help="parallel runs (default: cores)")
    args = parser.parse_args()
    names = sorted(THESIS_TABLE_4_1_M)
    jobs = [Job(str(ROOT / "scenarios" / "thesis" / f"{n}.yaml")) for n in names]
    distances: dict[str, float] = {}
    for name, result in zip(names, run_jobs(jobs, args.jobs), strict=True):
        if result.summary is None or result.error is not None:
            print(f"{name}: {result.error}", file=sys.stderr)
            return 1
        distances[name] = result.summary["pairs"][0]["min_3d_m"]
    golden = {
        "description": "Table 4.1: closest approach [m] of each chapter 4 encounter with S&A",
        "tolerance_m": TOLERANCE_M,
        "tolerance_reason": (
            "the runs are deterministic; the tolerance covers floating-point differences "
            "across platforms and library versions"
        ),
        "measured_with": {
            "python": platform.python_version(),
            "numpy": np.__version__,
            "jsbsim": jsbsim.__version__,
            "machine": platform.machine(),
        },
        "min_3d_m": distances,
    }
    GOLDEN.write_text(json.dumps(golden, indent=2) + "\n", encoding="utf-8")
    for name, d in distances.items():
        print(f"{name}: {d:.3f} m")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
