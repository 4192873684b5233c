"""``harness regress``, ``sweep``, ``table41``, ``weather-table`` and ``bench``: many runs,
and the benchmarks."""

import argparse

from rich.console import Console

from harness.errors import HarnessError


def cmd_regress(args: argparse.Namespace, console: Console) -> int:
    """``harness regress``."""
    from harness.catalog import find_scenario, shipped_scenarios_dir
    from harness.run.regress import regress

    paths = [p if p.is_dir() else find_scenario(p) for p in args.paths]
    if not paths:
        root = shipped_scenarios_dir()
        if root is None:
            raise HarnessError("no shipped scenarios found; give the files or folders to run")
        paths = [root]
    return regress(paths, args.junit, args.jobs, args.out, console)


def cmd_sweep(args: argparse.Namespace, console: Console) -> int:
    """``harness sweep``."""
    from harness.catalog import find_scenario
    from harness.run.sweep import sweep

    if args.seeds < 1:
        raise HarnessError(f"--seeds: got {args.seeds}, expected at least 1")
    args.paths = [find_scenario(p) for p in args.paths]
    overrides = list(args.overrides)
    if args.set_file is not None:
        from harness.scenario.loader import read_set_file

        overrides = read_set_file(args.set_file) + list(args.overrides)
    return sweep(
        args.paths,
        args.seeds,
        args.first_seed,
        overrides,
        not args.no_avoid,
        args.plot,
        args.jobs,
        console,
    )


def cmd_table41(args: argparse.Namespace, console: Console) -> int:
    """``harness table41``."""
    from harness.catalog import shipped_scenarios_dir
    from harness.run.table41 import table41

    folder = args.folder
    if folder is None:
        root = shipped_scenarios_dir()
        if root is None:
            raise HarnessError("no shipped scenarios found; give --folder with ch4_s1..s4.yaml")
        folder = root / "thesis"
    return table41(folder, args.jobs, console)


def cmd_weather_table(args: argparse.Namespace, console: Console) -> int:
    """``harness weather-table``."""
    from harness.catalog import shipped_scenarios_dir
    from harness.run.weather_table import CONDITION_KEYS, SCENARIOS, weather_table

    folder = args.folder
    if folder is None:
        root = shipped_scenarios_dir()
        if root is None:
            raise HarnessError("no shipped scenarios found; give --folder")
        folder = root / "thesis"
    if args.seeds < 1:
        raise HarnessError(f"--seeds {args.seeds}: expected at least 1")
    names = SCENARIOS
    if args.scenarios is not None:
        names = tuple(n.strip() for n in args.scenarios.split(",") if n.strip())
        unknown = [n for n in names if n not in SCENARIOS]
        if unknown or not names:
            raise HarnessError(
                f"--scenarios {args.scenarios!r}: expected some of {', '.join(SCENARIOS)}"
            )
    conditions = CONDITION_KEYS
    if args.conditions is not None:
        conditions = tuple(n.strip() for n in args.conditions.split(",") if n.strip())
        unknown = [n for n in conditions if n not in CONDITION_KEYS]
        if unknown or not conditions:
            raise HarnessError(
                f"--conditions {args.conditions!r}: expected some of {', '.join(CONDITION_KEYS)}"
            )
    return weather_table(folder, args.seeds, args.jobs, args.out, console, names, conditions)


def cmd_bench(args: argparse.Namespace, console: Console) -> int:
    """``harness bench``."""
    table_options = {
        "--json": args.json or None,
        "--ch4": args.ch4,
        "--head-on": args.head_on,
        "--cpa-n": args.cpa_n,
        "--cpa-large-n": args.cpa_large_n,
    }
    if args.record_problem is not None and str(args.scenario) != "mdp3d":
        raise HarnessError(
            f"--record-problem: an option of harness bench mdp3d, not of harness bench "
            f"{args.scenario or '(the table)'}"
        )
    if args.out is not None and str(args.scenario) not in ("gym", "plans", "bbo"):
        raise HarnessError(
            f"--out: an option of harness bench gym, plans and bbo, not of harness bench "
            f"{args.scenario or '(the table)'}"
        )
    if args.scenario is None:
        from harness.bench.scenario import bench_targets
        from harness.bench.table import CH4_SCENARIO, CPA_LARGE_N, CPA_N, HEAD_ON_SCENARIO
        from harness.catalog import find_scenario

        cpa_n = CPA_N if args.cpa_n is None else args.cpa_n
        cpa_large_n = CPA_LARGE_N if args.cpa_large_n is None else args.cpa_large_n
        for name, n in (("--cpa-n", cpa_n), ("--cpa-large-n", cpa_large_n)):
            if n < 2:
                raise HarnessError(f"{name}: expected at least 2 aircraft, got {n}")
        return bench_targets(
            console,
            find_scenario(args.ch4 or CH4_SCENARIO),
            find_scenario(args.head_on or HEAD_ON_SCENARIO),
            cpa_n,
            cpa_large_n,
            args.json,
            not args.no_campaign,
        )
    given = [name for name, value in table_options.items() if value is not None]
    if given:
        raise HarnessError(
            f"{', '.join(given)}: options of the table (harness bench with no scenario), "
            f"not of harness bench {args.scenario}"
        )
    if str(args.scenario) == "bbo" and not args.scenario.exists():
        from harness.bench.bbo import bench_bbo

        return bench_bbo(console, seeds=args.seeds, json_out=args.out)
    if str(args.scenario) in ("mdp2d", "mdp3d") and not args.scenario.exists():
        from harness.bench.mdp import bench_mdp2d, bench_mdp3d
        from harness.campaign.mdp_encounters import ch4_scenarios

        if str(args.scenario) == "mdp2d":
            return bench_mdp2d(console, args.repeats or 20, ch4_scenarios("mdp"))
        if args.record_problem is not None:
            from harness.plan.mdp.problems import FIRST_REPLAN_3D
            from harness.run.first_replan import write_first_replan

            out = FIRST_REPLAN_3D if args.record_problem is True else args.record_problem
            data = write_first_replan(out)
            rec = data["record"]
            console.print(
                f"{data['scenario']} (seed {data['seed']}): first replan at t = {rec['t_s']:g} s, "
                f"{len(rec['problem']['intruders_m'])} predicted positions → {out}"
            )
            return 0
        return bench_mdp3d(console, args.repeats or 10, ch4_scenarios("mdp3d"))
    if str(args.scenario) == "plans" and not args.scenario.exists():
        from harness.bench.plans import bench_plans

        return bench_plans(console, encounters=args.encounters, json_out=args.out)
    if str(args.scenario) == "gym" and not args.scenario.exists():
        from harness.bench.gym import bench_gym

        return bench_gym(console, episodes=args.encounters, json_out=args.out)
    if str(args.scenario) == "campaign" and not args.scenario.exists():
        from harness.bench.campaign import bench_campaign

        return bench_campaign(console)
    from harness.bench.scenario import bench
    from harness.catalog import find_scenario

    return bench(find_scenario(args.scenario), console)
