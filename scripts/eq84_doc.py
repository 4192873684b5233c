"""Write chapter 6.2's e_tra readings into docs/planning-mdp3d.md.

    .venv/bin/python scripts/eq84_doc.py

Flies ``scenarios/thesis/ch6_mdp3d_landing.yaml`` (its seed) with the log at the pilot's
60 Hz (``rates.log_hz=60``; the scenario logs at 5 Hz), reads its control channels, writes
``docs/results/ch6_2_e_tra.json`` (``harness.replay.eq84``) and rewrites the ``ch6_2.e_tra``
block of docs/planning-mdp3d.md (tests/replay/test_eq84_doc.py holds the page to the JSON).
About a minute.
"""

import json
import tempfile
from pathlib import Path

from harness.campaign.results_doc import fill
from harness.replay.control_metrics import THESIS_E_TRA_DEG, control_metrics, read_control_channels
from harness.replay.eq84 import eq84_block, eq84_figures
from harness.run.runner import run_scenario
from harness.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]
SCENARIO = ROOT / "scenarios" / "thesis" / "ch6_mdp3d_landing.yaml"
LOG_HZ = 60


def main() -> None:
    scenario = load_scenario(SCENARIO, [f"rates.log_hz={LOG_HZ}"])
    with tempfile.TemporaryDirectory() as tmp:
        log = Path(tmp) / "ch6_mdp3d_landing.mcap"
        run_scenario(scenario, SCENARIO.read_text(encoding="utf-8"), log)
        channels = read_control_channels(log)
    (ownship,) = (a.id for a in scenario.aircraft if a.role.value == "ownship")
    data = eq84_figures(control_metrics(channels[ownship]), THESIS_E_TRA_DEG[scenario.name])
    data.update({"scenario": scenario.name, "seed": scenario.seed, "log_hz": LOG_HZ})
    out = ROOT / "docs" / "results" / "ch6_2_e_tra.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(data, indent=1) + "\n", encoding="utf-8")
    doc = ROOT / "docs" / "planning-mdp3d.md"
    doc.write_text(fill(doc.read_text("utf-8"), {"ch6_2.e_tra": eq84_block(data)}), "utf-8")
    print(f"wrote {out.relative_to(ROOT)} and {doc.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
