"""The README's speed table, rendered from a recorded ``harness bench --json`` output.

``docs/results/bench.json`` is what ``harness bench --json`` printed on the reference machine
(its date, load and versions inside); the README shows it between two markers, rendered by
:func:`speed_table`. ``python -m harness.bench.readme [BENCH.json]`` rewrites that block (after
a new measurement), and a test holds the README to the file, so no figure in the table is
typed by hand.
"""

import json
import sys
from pathlib import Path
from typing import Any

from harness.bench.table import BenchRow, table_rows

BEGIN = "<!-- speed-table: generated from docs/results/bench.json by harness.bench.readme -->"
END = "<!-- /speed-table -->"

# The rows a user times with `time` come first: the process, start-up, then the loop and the
# rest, in the table's own order.
_FIRST = (
    "ch4_process_rtf",
    "ch4_process_nolog_rtf",
    "startup_process_s",
    "help_s",
    "scenarios_s",
)


def _rows(data: dict[str, Any]) -> list[BenchRow]:
    fields = BenchRow.__dataclass_fields__
    rows = [BenchRow(**{k: v for k, v in r.items() if k in fields}) for r in data["rows"]]
    first = [r for key in _FIRST for r in rows if r.key == key]
    return first + [r for r in rows if r.key not in _FIRST]


def _compiled(m: dict[str, Any]) -> str:
    """Which compiled per-tick steps the table was measured with (``harness.compiled``)."""
    steps = m.get("compiled_steps")
    if steps is None:
        return ""
    built = sum(1 for v in steps.values() if v == "compiled")
    return f", {built} of {len(steps)} compiled per-tick steps built"


def speed_table(data: dict[str, Any]) -> str:
    """The markdown block (markers included) for a ``harness bench --json`` output."""
    m = data["machine"]
    load = " ".join(f"{x:g}" for x in m["load_average_1_5_15"])
    lines = [
        BEGIN,
        f"Measured {m['date_utc']} UTC on {m['cpus']} cores (load average {load}), Python "
        f"{m['python']}, JSBSim {m['jsbsim']}{_compiled(m)}:",
        "",
        "| target | aim | baseline | measured | measured / aim | |",
        "|---|---:|---:|---:|---:|---|",
    ]
    for what, aim, baseline, measured, ratio, verdict in table_rows(_rows(data)):
        lines.append(f"| {what} | {aim} | {baseline} | {measured} | {ratio} | {verdict} |")
    lines.append(END)
    return "\n".join(lines)


def rendered_readme(readme: str, data: dict[str, Any]) -> str:
    """``readme`` with its speed-table block replaced by :func:`speed_table` of ``data``.

    Raises
    ------
    ValueError
        The README has no speed-table block (its two markers).
    """
    start, end = readme.find(BEGIN), readme.find(END)
    if start < 0 or end < start:
        raise ValueError("the README has no speed-table block")
    return readme[:start] + speed_table(data) + readme[end + len(END) :]


def main(argv: list[str]) -> int:
    """Rewrite the README's speed table from ``argv[0]`` (default docs/results/bench.json)."""
    root = Path(__file__).resolve().parents[2]
    bench = Path(argv[0]) if argv else root / "docs" / "results" / "bench.json"
    readme = root / "README.md"
    data = json.loads(bench.read_text(encoding="utf-8"))
    readme.write_text(rendered_readme(readme.read_text(encoding="utf-8"), data), "utf-8")
    print(f"{readme}: speed table from {bench} ({data['machine']['date_utc']} UTC)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
