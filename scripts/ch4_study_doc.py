"""Write chapter 4's printed-method comparison and sensitivity table into
docs/sense-and-avoid.md.

    .venv/bin/python scripts/ch4_study_doc.py

Flies the four chapter 4 scenarios under 22 settings (``harness.bench.ch4_study``: 88 runs,
a few minutes on two cores), writes ``docs/results/ch4_study.json`` and rewrites the
``ch4.printed`` and ``ch4.sensitivity`` blocks (tests/sense/test_ch4_study_doc.py holds the
page to the JSON).
"""

import json
from pathlib import Path

from harness.bench.ch4_study import ch4_study, printed_block, sensitivity_block
from harness.campaign.results_doc import fill

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    data = ch4_study(ROOT / "scenarios" / "thesis")
    out = ROOT / "docs" / "results" / "ch4_study.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(data, indent=1) + "\n", encoding="utf-8")
    doc = ROOT / "docs" / "sense-and-avoid.md"
    blocks = {"ch4.printed": printed_block(data), "ch4.sensitivity": sensitivity_block(data)}
    doc.write_text(fill(doc.read_text("utf-8"), blocks), "utf-8")
    print(f"wrote {out.relative_to(ROOT)} and {doc.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
