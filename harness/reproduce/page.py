"""``docs/results/README.md``: the page ``harness reproduce`` writes whole from its results."""

from typing import Any

from harness.reproduce.document import blocks

SECTIONS = (
    (
        "ch4",
        "Chapter 4: Table 4.1",
        "The four scenarios of §4.3.2 (`scenarios/thesis/ch4_s*.yaml`), UAV-B (the RCAM) against"
        " Aircraft-A (a Boeing 737) head-on at 150 m/s, with and without sense and avoid. How"
        " and why ours differ, with the printed method beside the tuned planner:"
        " [sense and avoid](../sense-and-avoid.md).",
        ("ch4_noise.png",),
    ),
    (
        "ch5",
        "Chapter 5: energy-based tracking and the BBO landing",
        "The thesis publishes no numbers for chapter 5; its claims are that pitch and altitude"
        " are tracked without overshoot and the actuators do not saturate (L1204–L1209). Each"
        " plan's detour against the DP optimum's: [planning-bbo](../planning-bbo.md).",
        (),
    ),
    (
        "ch6_1",
        "Chapter 6.1: the 2-D MDP crossing",
        "The lenient reading compares the aircraft with the nearest point of the plan's smoothed"
        " path (no along-track error; each new plan starts at the aircraft); the strict one with"
        " the same path timed at the plan's ground speed, the lag carried from plan to plan"
        " (`harness.metrics.timed_tracking`).",
        ("ch6_1_tracking.png",),
    ),
    (
        "ch6_2",
        "Chapter 6.2: the 3-D MDP landing and eq. (84)",
        "Eq. (84) as printed divides a sum over samples by the duration: it grows with the"
        " square root of the sampling rate, its axis ratios are the RMS ratios"
        " ([planning-mdp3d](../planning-mdp3d.md)).",
        (),
    ),
    (
        "landings",
        "Landings against the autoland box",
        "Each landing scenario over its seeds with its noise.",
        ("landings.png",),
    ),
)

_FILES = (
    ("results.json", "harness reproduce",
     "this page; the [README](../../README.md)'s chapter tables,"
     " [planning-mdp2d](../planning-mdp2d.md)'s and [planning-mdp3d](../planning-mdp3d.md)'s"
     " results",
     "tests/reproduce/test_results_doc.py"),
    ("bbo_bench.json", "harness bench bbo --out docs/results/bbo_bench.json",
     "[planning-bbo](../planning-bbo.md), *Measured*", "tests/plan/test_bbo_bench_doc.py"),
    ("ch5_bbo_plans.json", ".venv/bin/python scripts/ch5_plans_doc.py",
     "[planning-bbo](../planning-bbo.md), the plans of `ch5_bbo_landing`",
     "tests/plan/test_bbo_bench_doc.py"),
    ("ch4_study.json", ".venv/bin/python scripts/ch4_study_doc.py",
     "[sense and avoid](../sense-and-avoid.md), the chapter 4 scenarios",
     "tests/sense/test_ch4_study_doc.py"),
    ("bench.json", "harness bench --json > docs/results/bench.json, then"
     " python -m harness.bench.readme",
     "the [README](../../README.md)'s speed table", "tests/bench/test_readme_speed.py"),
)  # fmt: skip
"""Each results file of the folder: what writes it, where it is shown, what test holds it."""

INDEX = "\n".join(
    [
        "## Other results files",
        "",
        "Each file here is written by a command of the harness from runs it makes, and the"
        " page that shows its figures is generated from it and held to it by a test. Rewrite a"
        " file after an intended change of behaviour, then commit it with the page.",
        "",
        "| file | written by | shown in | held by |",
        "|---|---|---|---|",
        *(f"| `{f}` | `{w}` | {s} | `{t}` |" for f, w, s, t in _FILES),
        "",
        "The golden figures the regression compares fresh flights with are in `tests/golden/`"
        " (`table41.json`: `scripts/update_table41_golden.py`; `thesis.json`, chapters 5 and 6:"
        " `scripts/update_thesis_goldens.py`).",
        "",
    ]
)


def _duration(seconds: float) -> str:
    return f"{seconds:.0f} s" if seconds < 120 else f"{seconds / 60:.1f} min"


def page(results: dict[str, Any]) -> str:
    """The whole page: how the results were made, each experiment's tables and figures, and
    the index of the other results files."""
    meta = results["run"]
    mode = "`--quick`: one seed each" if meta["quick"] else "full"
    commit = meta["commit"] or "not a git checkout"
    lines = [
        "# The thesis's results, regenerated",
        "",
        "Written by `harness reproduce` from `results.json` (every number below, with the"
        " seeds and settings that produced it); the tables of the project README's chapter"
        " sections are generated from the same file. The thesis's figures stand beside ours"
        " for comparison only.",
        "",
        f"The last run: {mode} ({', '.join(meta['experiments'])}); {meta['runs']} runs in"
        f" {_duration(meta['wall_s'])} of wall time"
        f" on {meta['workers']} worker{'s' if meta['workers'] > 1 else ''}; commit `{commit}`,"
        f" code `{meta['code']}`; Python"
        f" {meta['versions']['python']}, JSBSim {meta['versions']['jsbsim']}, numpy"
        f" {meta['versions']['numpy']}.",
        "",
    ]
    made = results.get("made_by") or {}
    if made:
        lines += [
            "| experiment | flown | commit | code |",
            "|---|---|---|---|",
            *(
                f"| {n} | {m['finished_utc']}{' (quick)' if m['quick'] else ''} |"
                f" `{(m['commit'] or 'not a git checkout')[:12]}` | `{m['code']}` |"
                for n, m in made.items()
            ),
            "",
        ]
    rendered = blocks(results)
    for key, title, intro, figures in SECTIONS:
        if key not in results:
            continue
        lines += [f"## {title}", "", intro, "", rendered[f"results.{key}"]]
        if f"results.{key}_flight" in rendered:
            lines += ["### How the ownship flew it", "", rendered[f"results.{key}_flight"]]
        if f"results.{key}_more" in rendered:
            lines += ["### Two intruders", "", rendered[f"results.{key}_more"]]
        if f"results.{key}_e_tra" in rendered:
            lines += ["### e_tra, eq. (84)", "", rendered[f"results.{key}_e_tra"]]
        if f"results.{key}_followers" in rendered:
            lines += [
                "### The path followers",
                "",
                rendered[f"results.{key}_followers"],
                "",
            ]
        if f"results.{key}_sensitivity" in rendered:
            lines += [
                "### Which limit holds it back",
                "",
                rendered[f"results.{key}_sensitivity"],
                "",
            ]
        lines += [f"![{f}]({f})" for f in figures if f in meta.get("figures", [])]
        if any(f in meta.get("figures", []) for f in figures):
            lines.append("")
    lines.append(INDEX)
    return "\n".join(lines)
