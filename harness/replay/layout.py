"""A Foxglove layout for a harness log: the aircraft on a map, the encounter in 3-D, and the
sense-and-avoid station's range and P(conflict) per intruder against time.

Built with the Foxglove SDK's layout types (``foxglove.layouts``) from the log's own aircraft
ids, so the topics it names are the log's. ``harness layout LOG.mcap`` writes it; Foxglove's
"Import layout" opens it beside the log. ``harness layout --live SCENARIO`` writes the same
layout from a scenario's aircraft, for a live connection to ``harness run SCENARIO --live``
(the live server carries the log's topics).
"""

import json
from pathlib import Path

from foxglove import layouts as fl

from harness.record import channels as ch
from harness.replay.reader import read_log
from harness.scenario.model import Role, Scenario

DETECTIONS_TOPIC = "/sa/detections"


def foxglove_layout(aircraft_ids: list[str], ownship: str | None, sensing: bool) -> str:
    """The layout as Foxglove's JSON.

    Parameters
    ----------
    aircraft_ids : list[str]
        Every aircraft in the log.
    ownship : str | None
        The aircraft the map and the 3-D view follow (the first one when None).
    sensing : bool
        Whether the log has the sense-and-avoid station's ``/sa/detections``.
    """
    follow = ownship or aircraft_ids[0]
    map_panel = fl.MapPanel(
        title="aircraft (LocationFix)",
        config=fl.MapConfig(follow_topic=ch.location_topic(follow), layer="map"),
    )
    scene = fl.ThreeDeePanel(
        title="encounter in 3-D (ENU frame; spheres of D_safe/2)",
        config=fl.ThreeDeeConfig(
            follow_tf=follow,
            fixed_frame=ch.ENU_FRAME_ID,
            follow_mode="follow-position",
            topics={ch.SCENE_TOPIC: fl.BaseRendererSceneUpdateTopicSettings(visible=True)},
        ),
    )
    plots: list[fl.SplitItem] = []
    if sensing:
        for field, title, label in (
            ("range_m", "range to each intruder, as the station tracks it", "range [m]"),
            ("probability", "P(conflict), eq. 17 (τ > 0 only counts)", "P(conflict)"),
        ):
            plots.append(
                fl.SplitItem(
                    content=fl.PlotPanel(
                        title=title,
                        config=fl.PlotConfig(
                            paths=[
                                fl.PlotSeries(
                                    value=f"{DETECTIONS_TOPIC}.assessments[:].{field}",
                                    label=label,
                                    timestamp_method="receiveTime",
                                )
                            ],
                            show_legend=True,
                            y_axis_label=label,
                        ),
                    )
                )
            )
    altitude = fl.PlotPanel(
        title="altitude MSL [m]",
        config=fl.PlotConfig(
            paths=[
                fl.PlotSeries(
                    value=f"{ch.state_topic(a)}.alt_msl_m", label=a, timestamp_method="receiveTime"
                )
                for a in aircraft_ids
            ],
            show_legend=True,
            y_axis_label="altitude MSL [m]",
        ),
    )
    plots.append(fl.SplitItem(content=altitude))
    layout = fl.Layout(
        content=fl.SplitContainer(
            direction="row",
            items=[
                fl.SplitItem(proportion=1, content=map_panel),
                fl.SplitItem(proportion=1, content=scene),
                fl.SplitItem(
                    proportion=1, content=fl.SplitContainer(direction="column", items=plots)
                ),
            ],
        )
    )
    return json.dumps(json.loads(layout.to_json()), indent=2, sort_keys=True) + "\n"


def write_layout(log_path: Path, out: Path) -> Path:
    """Write the layout for the log at ``log_path`` to ``out``; returns ``out``."""
    log = read_log(log_path)
    ids = list(log.tracks)
    ownship = None
    if log.summary is not None:
        own = [d.aircraft for d in log.summary.avoidance]
        ownship = own[0] if own else None
    text = foxglove_layout(ids, ownship, bool(log.topics.get(DETECTIONS_TOPIC)))
    out.write_text(text, encoding="utf-8")
    return out


def write_scenario_layout(scenario: Scenario, out: Path) -> Path:
    """Write the layout of a run of ``scenario`` (what its log will hold) to ``out``."""
    ids = [a.id for a in scenario.aircraft]
    ownship = next((a.id for a in scenario.aircraft if a.role == Role.OWNSHIP), None)
    out.write_text(foxglove_layout(ids, ownship, scenario.link is not None), encoding="utf-8")
    return out
