"""Where the environment's episodes come from: shipped scenarios by name, scenario files, a
campaign file's encounters (its generator, its ``.daa`` files, its scenarios), or a list of
any of them. Each episode is an :class:`harness.campaign.encounters.Encounter`, flown as a
campaign flies a run (:func:`harness.campaign.task.flown_scenario`) with the environment's
planner as its method."""

from collections.abc import Sequence
from pathlib import Path

from harness.campaign.encounters import Encounter, build_encounters
from harness.campaign.spec import load_campaign
from harness.catalog import find_scenario
from harness.scenario.loader import read_scenario_text

EpisodeSource = str | Path | Encounter


def _from_file(given: str | Path) -> Encounter:
    path = find_scenario(given)
    return Encounter(id=path.stem, source="scenario", text=read_scenario_text(path),
                     filename=str(path))  # fmt: skip


def episodes(
    scenario: EpisodeSource | Sequence[EpisodeSource] | None = None,
    campaign: str | Path | None = None,
) -> list[Encounter]:
    """The episodes of a scenario (a shipped name or a path), a list of them, and/or the
    encounters of a campaign file, in that order.

    Raises
    ------
    HarnessError
        A scenario or campaign that cannot be found or read (a located message), or no
        episode at all.
    ValueError
        Nothing given.
    """
    out: list[Encounter] = []
    if scenario is not None:
        given = [scenario] if isinstance(scenario, str | Path | Encounter) else list(scenario)
        out += [g if isinstance(g, Encounter) else _from_file(g) for g in given]
    if campaign is not None:
        path = Path(campaign)
        out += build_encounters(load_campaign(path), path.resolve().parent)
    if not out:
        raise ValueError("no episodes: give scenario=NAME|PATH|[...] or campaign=PATH")
    return out
