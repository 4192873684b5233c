"""Write chapter 5's in-loop BBO plans into docs/planning-bbo.md.

    .venv/bin/python scripts/ch5_plans_doc.py

Flies ``scenarios/thesis/ch5_bbo_landing.yaml`` at its seed (``harness.bench.bbo_loop``),
writes ``docs/results/ch5_bbo_plans.json`` and rewrites the ``ch5.plans`` block of
docs/planning-bbo.md (tests/plan/test_bbo_bench_doc.py holds the page to the JSON). About
two minutes.
"""

import json
from pathlib import Path

from harness.bench.bbo_loop import bbo_plans_block, fly_bbo_plans
from harness.campaign.results_doc import fill

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    data = fly_bbo_plans(ROOT / "scenarios" / "thesis" / "ch5_bbo_landing.yaml")
    out = ROOT / "docs" / "results" / "ch5_bbo_plans.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(data, indent=1) + "\n", encoding="utf-8")
    doc = ROOT / "docs" / "planning-bbo.md"
    doc.write_text(fill(doc.read_text("utf-8"), {"ch5.plans": bbo_plans_block(data)}), "utf-8")
    print(f"wrote {out.relative_to(ROOT)} and {doc.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
