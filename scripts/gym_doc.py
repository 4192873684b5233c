"""Measure the Gymnasium environment (``harness bench gym``) and write its block of
docs/gym.md: ``.venv/bin/python scripts/gym_doc.py [--episodes 6]`` on an idle machine.
Writes docs/gym/bench.json; tests/gym/test_gym_doc.py checks the document against it."""

import argparse
import json
from pathlib import Path

from rich.console import Console

from harness.bench.gym import bench_gym, doc_block
from harness.campaign.results_doc import fill

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=6)
    args = parser.parse_args()
    out = ROOT / "docs" / "gym" / "bench.json"
    bench_gym(Console(), episodes=args.episodes, json_out=out)
    doc = ROOT / "docs" / "gym.md"
    data = json.loads(out.read_text(encoding="utf-8"))
    doc.write_text(fill(doc.read_text(encoding="utf-8"), {"gym.bench": doc_block(data)}),
                   encoding="utf-8")  # fmt: skip
    print(f"wrote {doc.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
