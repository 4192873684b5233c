"""docs/gym.md quotes the environment's speed as `harness bench gym` measured it
(docs/gym/bench.json), and shows the example agents as they are shipped."""

import json
from pathlib import Path

from harness.bench.gym import doc_block
from harness.campaign.results_doc import stale

DOCS = Path(__file__).resolve().parents[2] / "docs"


def test_the_speed_block_is_the_measured_one() -> None:
    data = json.loads((DOCS / "gym" / "bench.json").read_text(encoding="utf-8"))
    text = (DOCS / "gym.md").read_text(encoding="utf-8")
    assert stale(text, {"gym.bench": doc_block(data)}) == []
    assert 0 < data["steps"] <= 90 * data["episodes"]  # at most one decision per second of 90 s


def test_the_scripted_agent_is_shown_as_shipped() -> None:
    text = (DOCS / "gym.md").read_text(encoding="utf-8")
    code = (DOCS / "gym" / "scripted_agent.py").read_text(encoding="utf-8")
    shown = [
        line
        for line in code.splitlines()
        if line.startswith(("from harness", "def ", "    ", "NAMES", "CPA", "PRESENT"))
    ]
    assert len(shown) >= 8
    for line in shown:
        assert line in text, line
