"""``harness scenarios``, ``docs`` and ``models``: what the installation ships."""

import argparse

from rich.console import Console

from harness.commands import EXIT_OK
from harness.errors import HarnessError


def cmd_scenarios(args: argparse.Namespace, console: Console) -> int:
    """``harness scenarios``."""
    from rich.table import Table

    from harness.catalog import shipped_files, shipped_scenarios, shipped_scenarios_dir

    table = Table(title=f"shipped scenarios ({shipped_scenarios_dir()})", title_justify="left")
    for column in ("name", "folder", "what it flies"):
        table.add_column(column, overflow="fold")
    for s in shipped_scenarios():
        table.add_row(s.name, s.folder, s.description)
    console.print(table)
    console.print("run one by name: harness run NAME (or FOLDER/NAME, or a path)")
    files = shipped_files()
    for kind, title, usage in (
        ("campaign", "shipped campaigns", "harness campaign run NAME --out DIR"),
        ("settings", "settings files", "harness sweep SCENARIO --set-file FILE"),
        ("daa", "DAIDALUS encounters", "harness import daa FILE"),
    ):
        table = Table(title=f"{title} ({usage})", title_justify="left")
        for column in ("name", "folder", "what it is"):
            table.add_column(column, overflow="fold")
        for f in files:
            if f.kind == kind:
                table.add_row(f.path.name if kind != "campaign" else f.name, f.folder,
                              f.description)  # fmt: skip
        console.print(table)
    return EXIT_OK


def cmd_docs(args: argparse.Namespace, console: Console) -> int:
    """``harness docs``."""
    from harness.catalog import docs_dir

    folder = docs_dir()
    if folder is None:
        raise HarnessError("no documentation found beside this installation")
    console.print(f"documentation: {folder}")
    for page in sorted(folder.glob("*.md")):
        lines = page.read_text(encoding="utf-8").splitlines()
        title = next((x.lstrip("# ").strip() for x in lines if x.startswith("#")), page.stem)
        console.print(f"  {page.name:28} {title}")
    return EXIT_OK


def cmd_models(args: argparse.Namespace, console: Console) -> int:
    """``harness models``."""
    from harness.run.models import print_models

    return print_models(console)
