"""docs/campaigns.md's figures of the ch4_geometry campaign are those of its report
(docs/campaigns/ch4_geometry/report.md, the Markdown report of its flight): each quoted
number is read from the report's table, so a figure typed differently fails here."""

import re
from pathlib import Path

DOCS = Path(__file__).resolve().parents[2] / "docs"


def _rows() -> dict[str, dict[str, str]]:
    lines = (DOCS / "campaigns" / "ch4_geometry" / "report.md").read_text("utf-8").splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("| method |"))
    head = [c.strip() for c in lines[start].strip("|").split("|")]
    rows = {}
    for line in lines[start + 2 :]:
        if not line.startswith("|"):
            break
        cells = [c.strip() for c in line.strip("|").split("|")]
        rows[cells[0]] = dict(zip(head, cells, strict=True))
    return rows


def _bullet() -> str:
    page = (DOCS / "campaigns.md").read_text(encoding="utf-8")
    return page[page.index("- **`ch4_geometry`** (1002") : page.index("- **`daa`**")]


def test_the_ch4_geometry_figures_are_the_reports() -> None:
    none, dgg = _rows()["none"], _rows()["dgg"]
    resolved_lowc = dgg["resolved NMAC / LoWC"].split("/")[1].strip()
    text = " ".join(_bullet().split())
    quoted = {
        f"**{none['NMAC']} NMAC** (P = {none['P(NMAC) [95% CI]']})",
        f"**{none['LoWC']} LoWC** ({none['P(LoWC) [95% CI]']})",
        f"**{dgg['NMAC']} NMAC** ({dgg['P(NMAC) [95% CI]']})",
        f"**{dgg['LoWC']} LoWC** ({dgg['P(LoWC) [95% CI]']})",
        f"resolves all {none['NMAC']} NMACs and {resolved_lowc} of the LoWCs",
        "**LoWC ratio {}** [{}".format(*dgg["LoWC ratio [95% CI]"].split(" [", 1)),
        f"Median minimum separation {none['median min sep. [m]']} m without avoidance and"
        f" {dgg['median min sep. [m]']} m with DGG",
    }
    for q in quoted:
        assert q in text, q
    risk = re.search(r"\*\*Risk ratio 0\*\* \[0, ([0-9.]+)\]", text)
    assert risk and dgg["risk ratio [95% CI]"] == f"0.000 [0.000, {risk.group(1)}]"
    mean_ms, max_ms = (float(x) for x in dgg["time per plan mean / max [ms]"].split("/"))
    assert f"{mean_ms:.1f} ms on average ({max_ms:.0f} ms at most" in text
    assert f"lasts {float(dgg['mean LoWC time [s]']):.2f} s on average" in text
    assert f"({float(none['mean LoWC time [s]']):.1f} s without" in text
