"""Write the generated parts of docs/methods.md from the two methods campaigns.

    harness campaign run scenarios/campaigns/methods.yaml --out logs/methods --workers 2
    harness campaign run scenarios/campaigns/small_uav.yaml --out logs/small_uav --workers 2
    .venv/bin/python scripts/methods_doc.py [--logs logs]

Writes each campaign's report (``harness campaign report``), copies its ``report.json`` to
``docs/methods/NAME.json`` and its figures to ``docs/methods/NAME/``, and rewrites the
blocks between ``<!-- BEGIN NAME.… -->`` markers in docs/methods.md
and the cost per run that sizes a cluster in docs/campaigns.md, and the compute per plan
that ``harness bench plans --out docs/methods/bench/plans.json`` measured
(tests/campaign/test_methods_doc.py checks that the documents and the JSON agree). With
``--route`` it first flies ``scenarios/encounters/route_dogleg.yaml`` with every method
(``harness.bench.route``, two minutes on two cores) into
``docs/methods/route/route_dogleg.json``; the page's ``route.table`` block is filled from it.
"""

import argparse
import json
from pathlib import Path

from harness.bench.plans import plans_block
from harness.bench.route import fly_route_methods, route_block
from harness.campaign.results_doc import campaign_blocks, fill, publish

ROOT = Path(__file__).resolve().parents[1]
CAMPAIGNS = ("methods", "small_uav")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--logs", type=Path, default=ROOT / "logs")
    parser.add_argument("--route", action="store_true", help="fly the route scenario first")
    args = parser.parse_args()
    out = ROOT / "docs" / "methods"
    doc = ROOT / "docs" / "methods.md"
    text = doc.read_text(encoding="utf-8")
    for name in CAMPAIGNS:
        report = publish(args.logs / name, out, name)
        if report is None:
            continue
        blocks = campaign_blocks(name, report, f"methods/{name}")
        text = fill(text, {k: v for k, v in blocks.items() if not k.endswith(".sizing")})
        # docs/campaigns.md: each campaign's summary, and the cost per run that sizes a cluster
        campaigns = ROOT / "docs" / "campaigns.md"
        ends = (".sizing", ".summary") if name == "methods" else (".summary",)
        quoted = {k: v for k, v in blocks.items() if k.endswith(ends)}
        campaigns.write_text(fill(campaigns.read_text(encoding="utf-8"), quoted), encoding="utf-8")
    bench = out / "bench" / "plans.json"  # harness bench plans --out docs/methods/bench/plans.json
    if bench.is_file():
        text = fill(text, {"plans.bench": plans_block(json.loads(bench.read_text("utf-8")))})
    route = out / "route" / "route_dogleg.json"
    if args.route:
        data = fly_route_methods(ROOT / "scenarios" / "encounters" / "route_dogleg.yaml")
        route.parent.mkdir(parents=True, exist_ok=True)
        route.write_text(json.dumps(data, indent=2) + "\n", encoding="utf-8")
    if route.is_file():
        text = fill(text, {"route.table": route_block(json.loads(route.read_text("utf-8")))})
    doc.write_text(text, encoding="utf-8")
    print(f"wrote {doc.relative_to(ROOT)} and docs/methods/")


if __name__ == "__main__":
    main()
