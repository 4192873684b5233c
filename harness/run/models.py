"""``harness models``: every aircraft model there is, and the airspeeds the shipped scenarios
fly it at (the speeds it is known to trim and hold here)."""

from collections import defaultdict

from rich.console import Console
from rich.table import Table

from harness.catalog import available_models, project_aircraft_dir, shipped_scenarios
from harness.errors import HarnessError
from harness.scenario import load_scenario

EXIT_OK = 0


def flown_airspeeds() -> dict[str, list[float]]:
    """Initial airspeeds [m/s] per model over the shipped scenarios."""
    speeds: dict[str, list[float]] = defaultdict(list)
    for shipped in shipped_scenarios():
        try:
            scenario = load_scenario(shipped.path)
        except HarnessError:
            continue
        for a in scenario.aircraft:
            speeds[a.model].append(a.initial.airspeed_mps)
    return speeds


def print_models(console: Console) -> int:
    """Print the model table; returns the exit code."""
    project = project_aircraft_dir()
    ours = {p.name for p in project.iterdir()} if project is not None else set()
    speeds = flown_airspeeds()
    table = Table(title="aircraft models (scenario field aircraft[].model)", title_justify="left")
    for column in ("model", "from", "limits", "flown here at [m/s]"):
        table.add_column(column)
    names = available_models()
    # The project's models and the ones the shipped scenarios fly come first.
    for name in sorted(names, key=lambda n: (n not in ours, n not in speeds, n.lower())):
        flown = speeds.get(name)
        span = (
            ""
            if not flown
            else f"{min(flown):.0f}"
            if min(flown) == max(flown)
            else (f"{min(flown):.0f}–{max(flown):.0f}")
        )
        table.add_row(
            name,
            "harness aircraft/" if name in ours else "JSBSim",
            "limits.yaml"
            if project is not None and (project / name / "limits.yaml").is_file()
            else "generic",
            span,
        )
    console.print(table)
    console.print(
        f"{len(names)} models; those without a speed are JSBSim's own, untried by the shipped"
        " scenarios (a trim failure names the airspeed it could not hold)"
    )
    return EXIT_OK
