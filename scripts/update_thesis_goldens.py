"""Rewrite ``tests/golden/thesis.json``: chapters 5 and 6's figures, flown now, and their
tolerances, measured.

Run from the repository root after an intended change of behaviour, and commit the file:
``.venv/bin/python scripts/update_thesis_goldens.py`` (about five minutes on two cores).

Each scenario is flown twice as the tests fly it (the file as it is, with a log): as it is,
and with the ownship's start moved 1 mm east. A figure's tolerance is ``FACTOR`` × how far
that millimetre moved it, and at least its floor (``harness.replay.thesis_figures.KINDS``):
what a platform's numerics (libm, numpy, a JSBSim build) can do to a deterministic run is of
the order of such a perturbation, while a change of behaviour moves the figures far more.
"""

import json
import platform
import sys
import tempfile
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import jsbsim
import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from harness.replay.thesis_figures import thesis_figures, tolerances  # noqa: E402
from harness.run.runner import run_scenario  # noqa: E402
from harness.scenario import load_scenario  # noqa: E402
from harness.scenario.model import Role  # noqa: E402

GOLDEN = ROOT / "tests" / "golden" / "thesis.json"
SCENARIOS = ("ch5_bbo_landing", "ch6_mdp2d", "ch6_mdp3d_landing")
FACTOR = 3.0  # a tolerance is this many times the 1 mm perturbation's effect


def fly(args: tuple[str, bool]) -> dict[str, float]:
    """The figures of one scenario, its ownship's start moved 1 mm east when asked."""
    name, perturb = args
    path = ROOT / "scenarios" / "thesis" / f"{name}.yaml"
    scenario = load_scenario(path)
    (i,) = (k for k, a in enumerate(scenario.aircraft) if a.role == Role.OWNSHIP)
    own = scenario.aircraft[i]
    if perturb:
        e, n, u = own.initial.position.enu_m  # type: ignore[union-attr]
        scenario = load_scenario(
            path, [f"aircraft.{i}.initial.position.enu_m=[{e + 0.001}, {n}, {u}]"]
        )
    with tempfile.TemporaryDirectory() as tmp:
        log = Path(tmp) / "run.mcap"
        result = run_scenario(scenario, path.read_text(encoding="utf-8"), log)
        if result.error is not None:
            raise SystemExit(f"{name}: {result.summary.stop_detail}")
        return thesis_figures(result.summary, own.id, log)


def main() -> int:
    todo = [(n, p) for n in SCENARIOS for p in (False, True)]
    with ProcessPoolExecutor(max_workers=2) as pool:
        flown = dict(zip(todo, pool.map(fly, todo), strict=True))
    golden = {
        "description": "chapters 5 and 6: each scenario's figures as the tests fly it",
        "tolerance_factor": FACTOR,
        "tolerance_reason": (
            f"{FACTOR:g} times the change a 1 mm move of the ownship's start makes, and at "
            "least the figure's floor: platforms' numerics are of that order, a change of "
            "behaviour far more"
        ),
        "measured_with": {
            "python": platform.python_version(),
            "numpy": np.__version__,
            "jsbsim": jsbsim.__version__,
            "machine": platform.machine(),
        },
        "scenarios": {
            n: {
                "figures": flown[n, False],
                "perturbed": flown[n, True],
                "tolerance": tolerances(flown[n, False], flown[n, True], FACTOR),
            }
            for n in SCENARIOS
        },
    }
    GOLDEN.write_text(json.dumps(golden, indent=2) + "\n", encoding="utf-8")
    for n in SCENARIOS:
        for k, v in flown[n, False].items():
            tol = golden["scenarios"][n]["tolerance"][k]
            print(f"{n}: {k} = {v:.4f} ± {tol:.4f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
