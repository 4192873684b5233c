"""The command line's argument parser: every command, its options and their help."""

import argparse
from pathlib import Path

from harness.campaign.command import add_parsers as add_campaign_parsers


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of every ``harness`` command."""
    p = argparse.ArgumentParser(
        prog="harness",
        description="JSBSim flight simulation harness for UAV sense and avoid: fly scenario"
        " files headless, replay their MCAP logs, run regressions and sweeps.",
        epilog="A shipped scenario can be named instead of given as a path (harness"
        " scenarios lists them). Errors in the input exit 2, failed checks exit 1.",
    )
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")

    run = sub.add_parser("run", help="run a scenario headless and write its MCAP log")
    run.add_argument("scenario", type=Path)
    run.add_argument(
        "--out",
        default=None,
        help="folder (or .mcap file name) for the log; default logs/",
    )
    run.add_argument("--force", action="store_true", help="overwrite an existing --out FILE.mcap")
    run.add_argument(
        "--gcs",
        default=None,
        metavar="HOST:PORT",
        help="where the ground-station telemetry goes (default: the scenario's, usually"
        " 127.0.0.1:14550); 'off' sends none",
    )
    run.add_argument(
        "--system-id", type=int, default=None, help="the ownship's MAVLink system id (1-254)"
    )
    run.add_argument(
        "--realtime",
        nargs="?",
        const=1.0,
        default=None,
        type=float,
        metavar="FACTOR",
        help="pace the run against the wall clock (FACTOR times real time, default 1), so a"
        " ground station or Foxglove watches it live",
    )
    run.add_argument(
        "--live",
        nargs="?",
        const="127.0.0.1:8765",
        default=None,
        metavar="HOST:PORT",
        help="serve the log's channels live over the Foxglove WebSocket protocol while the run"
        " flies (default 127.0.0.1:8765); with --realtime it is watchable",
    )
    run.add_argument("--seed", type=int, default=None, help="override the scenario's seed")
    run.add_argument(
        "--check",
        action="store_true",
        help="apply the scenario's expect: block; exit 1 when it fails",
    )
    run.add_argument("--no-log", action="store_true", help="write no log")
    run.add_argument(
        "--no-avoid",
        action="store_true",
        help="baseline: sense and detect, but fly the original plan",
    )
    run.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="PATH=VALUE",
        help="override a scenario field (repeatable)",
    )

    val = sub.add_parser("validate", help="check scenario files; exit 2 on any error")
    val.add_argument("files", type=Path, nargs="+")

    rep = sub.add_parser("replay", help="summarise and plot a log without re-simulating")
    rep.add_argument("log", type=Path)
    rep.add_argument("--plots", type=Path, default=None, help="folder for PNG plots")
    rep.add_argument("--json", action="store_true", help="print the summary as JSON")

    lay = sub.add_parser(
        "layout", help="write a Foxglove layout for a log (map, 3-D scene, range, P(conflict))"
    )
    lay.add_argument("log", type=Path, help="a log (or, with --live, a scenario name or file)")
    lay.add_argument(
        "--live",
        action="store_true",
        help="the layout for `harness run SCENARIO --live`, from the scenario's aircraft",
    )
    lay.add_argument(
        "--out", type=Path, default=None,
        help="default: LOG.layout.json (with --live: logs/NAME.live.layout.json)",
    )  # fmt: skip

    cmp = sub.add_parser(
        "compare", help="two logs' closest approaches side by side (e.g. with and without S&A)"
    )
    cmp.add_argument("first", type=Path)
    cmp.add_argument("second", type=Path)

    rec = sub.add_parser(
        "recover", help="write a finished log from an unfinished (.part) or damaged one"
    )
    rec.add_argument("log", type=Path)
    rec.add_argument(
        "--out", type=Path, default=None, help="the finished log (default: LOG without .part)"
    )
    rec.add_argument("--force", action="store_true", help="overwrite an existing --out")
    rec.add_argument(
        "--delete-input",
        action="store_true",
        help="delete LOG once the finished copy is written and checked (kept by default)",
    )

    reg = sub.add_parser("regress", help="run every scenario with an expect: block, in parallel")
    reg.add_argument(
        "paths", type=Path, nargs="*", help="files or folders (default: the shipped scenarios)"
    )
    reg.add_argument("--junit", type=Path, default=None, help="write JUnit XML here")
    reg.add_argument("--jobs", type=int, default=None, help="parallel runs (default: cores)")
    reg.add_argument("--out", type=Path, default=None, help="folder for the runs' logs")

    swp = sub.add_parser("sweep", help="run scenarios over many seeds; distribution of results")
    swp.add_argument("paths", type=Path, nargs="+")
    swp.add_argument("--seeds", type=int, default=20, help="runs per scenario (default 20)")
    swp.add_argument("--first-seed", type=int, default=1)
    swp.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="PATH=VALUE",
        help="override a scenario field, e.g. link.sensor.pos_sigma_m=10 (repeatable)",
    )
    swp.add_argument(
        "--set-file",
        type=Path,
        default=None,
        metavar="FILE",
        help="a file of PATH=VALUE overrides, one a line (# starts a comment)",
    )
    swp.add_argument("--no-avoid", action="store_true", help="baseline without avoidance")
    swp.add_argument("--plot", type=Path, default=None, help="PNG of the distributions")
    swp.add_argument("--jobs", type=int, default=None, help="parallel runs (default: cores)")

    t41 = sub.add_parser("table41", help="the thesis's Table 4.1 beside the measured values")
    t41.add_argument(
        "--folder", type=Path, default=None, help="with ch4_s1..s4.yaml (default: shipped)"
    )
    t41.add_argument("--jobs", type=int, default=None)

    rep = sub.add_parser(
        "reproduce",
        help="fly every thesis experiment; results.json and its tables beside the thesis's",
    )
    rep.add_argument("--quick", action="store_true", help="one seed of each (CI)")
    rep.add_argument(
        "--out",
        type=Path,
        default=None,
        help="folder for results.json, README.md and the figures (default: the project's"
        " docs/results, which also rewrites the README's generated chapter tables)",
    )
    rep.add_argument(
        "--only",
        default=None,
        help="comma-separated subset of ch4, ch5, ch6_1, ch6_2, landings (replaces just their"
        " entries of an existing results.json)",
    )
    rep.add_argument("--jobs", type=int, default=None, help="parallel runs (default: cores)")
    rep.add_argument(
        "--render",
        action="store_true",
        help="fly nothing: redraw the figures and rewrite the pages from the results.json there",
    )

    wt = sub.add_parser(
        "weather-table",
        help="chapters 4 and 5 in wind, turbulence and plant mismatch (docs/weather.md)",
    )
    wt.add_argument("--folder", type=Path, default=None, help="the thesis scenarios' folder")
    wt.add_argument("--seeds", type=int, default=10, help="seeds of each turbulence case")
    wt.add_argument("--out", type=Path, default=None, help="markdown file to write it into")
    wt.add_argument("--jobs", type=int, default=None, help="parallel runs (default: cores)")
    wt.add_argument(
        "--scenarios",
        default=None,
        help="comma-separated subset of ch4_s1..s4, ch5_pitch_tracking, ch5_altitude_tracking",
    )
    wt.add_argument(
        "--conditions",
        default=None,
        help="comma-separated subset of calm, crosswind, light, moderate, mismatch+10, mismatch-10",
    )

    chk = sub.add_parser(
        "check-planner",
        help="fly a planner on three standard encounters against none; exit 1 on an exception",
        description="check-planner: fly a planner (a built-in's name, an installed"
        " harness.planners entry point, or package.module:build) on a head-on, a crossing and"
        " an overtaking encounter, with and without it; print what it returned, its"
        " separations against none and any exception with its traceback. Exit 1 on an"
        " exception or a plan the follower cannot fly.",
    )
    chk.add_argument("entry", metavar="ENTRY", help="dgg, bands, or package.module:build")
    chk.add_argument(
        "--encounter",
        dest="encounters",
        action="append",
        default=None,
        metavar="NAME",
        help="fly only this one (head-on, crossing or overtaking; repeatable)",
    )
    chk.add_argument(
        "--params",
        default=None,
        metavar="JSON",
        help="the planner's parameters as a JSON object, e.g. '{\"turn_deg\": 30}'",
    )

    bench = sub.add_parser(
        "bench",
        help="the speed targets in one table "
        "(or: bench SCENARIO|bbo|mdp2d|mdp3d|plans|campaign|gym)",
        description="bench: every speed target in one table (--json for JSON); "
        "bench SCENARIO.yaml: bare JSBSim against the full harness; "
        "bench bbo: chapter 5's BBO plan against DE and the DP optimum; "
        "bench mdp2d / mdp3d: chapter 6's grid MDPs against quantecon, pymdptoolbox, numpy VI; "
        "bench plans: each method's compute per plan on chapter 4's campaign encounters; "
        "bench campaign: Dask's overhead per task and the dataset's cost per row; "
        "bench gym: the Gymnasium environment's steps per second against the bare loop",
    )
    bench.add_argument(
        "scenario",
        type=Path,
        nargs="?",
        default=None,
        help="a scenario file, or bbo, mdp2d, mdp3d, plans, campaign, gym "
        "(none: the table of targets)",
    )
    bench.add_argument(
        "--encounters",
        type=int,
        default=6,
        help="bench plans: encounters of ch4_geometry flown by each method (default 6); "
        "bench gym: episodes (default 6)",
    )
    bench.add_argument(
        "--out",
        type=Path,
        default=None,
        metavar="JSON",
        help="bench gym, plans or bbo: write the figures",
    )
    bench.add_argument("--json", action="store_true", help="bench (no scenario): as JSON")
    bench.add_argument(
        "--no-campaign",
        action="store_true",
        help="bench (no scenario): leave out the campaign row (it flies ch4_geometry_ci)",
    )
    bench.add_argument(
        "--ch4", default=None, help="bench: the table's chapter 4 scenario (thesis/ch4_s1)"
    )
    bench.add_argument(
        "--head-on", default=None, help="bench: the table's head-on pair (encounters/head_on)"
    )
    bench.add_argument("--cpa-n", type=int, default=None, help="bench: all-pairs size (1000)")
    bench.add_argument(
        "--cpa-large-n", type=int, default=None, help="bench: the large all-pairs size (10000)"
    )
    bench.add_argument("--seeds", type=int, default=20, help="bench bbo: seeds (default 20)")
    bench.add_argument(
        "--repeats", type=int, default=None, help="bench mdp2d/mdp3d: solves (default 20/10)"
    )
    bench.add_argument(
        "--record-problem",
        type=Path,
        nargs="?",
        const=True,
        default=None,
        metavar="JSON",
        help="bench mdp3d: instead of timing, fly the shipped §6.2 scenario to its first replan "
        "and write that MDP's record (default: the package's, which thesis_3d_problem() reads)",
    )

    sub.add_parser("scenarios", help="list the shipped scenarios (run them by name)")
    sub.add_parser("docs", help="where the documentation is, and what each page covers")
    sub.add_parser("models", help="list the aircraft models and the airspeeds flown with them")

    sch = sub.add_parser("schema", help="print the scenario JSON Schema (for editors)")
    sch.add_argument("--out", type=Path, default=None)
    add_campaign_parsers(sub)
    return p
