"""docs/bands.md's DAIDALUS table is the comparison's: regenerated, it reads the same."""

from pathlib import Path

from daidalus_golden import compare

DOC = Path(__file__).resolve().parents[3] / "docs" / "bands.md"
BEGIN = "<!-- daidalus-check: begin (tests/plan/bands/test_bands_docs.py) -->"
END = "<!-- daidalus-check: end -->"


def test_the_docs_table_is_the_daidalus_comparison() -> None:
    text = DOC.read_text(encoding="utf-8")
    assert BEGIN in text and END in text
    shown = text.split(BEGIN, 1)[1].split(END, 1)[0].strip()
    table = compare().table()
    assert shown == table, f"docs/bands.md's table should read:\n{table}"
