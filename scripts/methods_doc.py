"""Write the generated parts of docs/methods.md from the two methods campaigns.

    harness campaign run scenarios/campaigns/methods.yaml --out logs/methods --workers 2
    harness campaign run scenarios/campaigns/small_uav.yaml --out logs/small_uav --workers 2
    .venv/bin/python scripts/methods_doc.py [--logs logs]

Writes each campaign's report (``harness campaign report``), copies its ``report.json`` to
``docs/methods/NAME.json`` and its figures to ``docs/methods/NAME/``, and rewrites the
blocks between ``<!-- BEGIN NAME.… -->`` markers in docs/methods.md
and the cost per run that sizes a cluster in docs/campaigns.md
(tests/campaign/test_methods_doc.py checks that the documents and the JSON agree).
"""

import argparse
import json
import shutil
from pathlib import Path

from harness.campaign.dataset import read_rows
from harness.campaign.report import write_report
from harness.campaign.results_doc import campaign_blocks, fill

ROOT = Path(__file__).resolve().parents[1]
CAMPAIGNS = ("methods", "small_uav")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--logs", type=Path, default=ROOT / "logs")
    args = parser.parse_args()
    out = ROOT / "docs" / "methods"
    doc = ROOT / "docs" / "methods.md"
    text = doc.read_text(encoding="utf-8")
    for name in CAMPAIGNS:
        run_dir = args.logs / name
        if not (run_dir / "runs").is_dir():
            print(f"{name}: no campaign in {run_dir}; its blocks are left as they are")
            continue
        planned = json.loads((run_dir / "campaign.json").read_text(encoding="utf-8"))["runs"]
        flown = read_rows(run_dir).num_rows
        if flown < planned:
            print(f"{name}: {flown} of {planned} runs in {run_dir}; its blocks are left as is")
            continue
        write_report(run_dir, run_dir)
        report = json.loads((run_dir / "report.json").read_text(encoding="utf-8"))
        (out / name).mkdir(parents=True, exist_ok=True)
        shutil.copyfile(run_dir / "report.json", out / f"{name}.json")
        files = run_dir / "report_files"
        keep = ["separation_cdf.png", "compute.png"]
        keep += [f"geometry_{m}.png" for m in report["methods"]]
        for f in keep:
            shutil.copyfile(files / f, out / name / f)
        blocks = campaign_blocks(name, report, f"methods/{name}")
        text = fill(text, {k: v for k, v in blocks.items() if not k.endswith(".sizing")})
        # docs/campaigns.md: each campaign's summary, and the cost per run that sizes a cluster
        campaigns = ROOT / "docs" / "campaigns.md"
        ends = (".sizing", ".summary") if name == "methods" else (".summary",)
        quoted = {k: v for k, v in blocks.items() if k.endswith(ends)}
        campaigns.write_text(fill(campaigns.read_text(encoding="utf-8"), quoted), encoding="utf-8")
    doc.write_text(text, encoding="utf-8")
    print(f"wrote {doc.relative_to(ROOT)} and docs/methods/")


if __name__ == "__main__":
    main()
