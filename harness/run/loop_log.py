"""What the run loop writes to its log besides the states: the channels, scene and metadata
before the first step, each pilot's targets, the pilots' events and the planners' records,
and the records that end it (the touchdown, the stop, the summary)."""

from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import jsbsim

import harness
from harness.metrics.landing import LandingRecord
from harness.metrics.summary import RunSummary
from harness.pilots.base import Pilot, PlanRecordingPilot
from harness.pilots.events import EventKind, PilotTargets
from harness.record import channels as ch
from harness.scenario.model import Scenario
from harness.sense.loop import SensingLoop

if TYPE_CHECKING:
    from harness.record.writer import LogWriter


def start_log(
    log: "LogWriter",
    scenario: Scenario,
    scenario_text: str,
    ids: list[str],
    sensing: SensingLoop | None,
) -> None:
    """The log's channels, scene and metadata, written before the first step."""
    if sensing is not None:
        sensing.register(log)
    # Safety bounds of D_safe/2 each touch when the pair is D_safe apart.
    log.scene(0.0, ids, 0.5 * scenario.detect.d_safe_m)
    log.metadata(
        "scenario",
        {
            "name": scenario.name,
            "seed": str(scenario.seed),
            "text": scenario_text,
            # The scenario as flown: the text with the run's settings (--set, the seed, a
            # campaign's method and transport) applied, as validated (JSON).
            "flown": scenario.model_dump_json(),
            "harness_version": harness.__version__,
            "jsbsim_version": jsbsim.__version__,
            "schema_version": str(scenario.schema_version),
        },
    )


def log_targets(pilot: Pilot, held: PilotTargets | None = None) -> dict[str, float | bool]:
    """The pilot's targets as the log's ``pilot`` field: ``held`` (its targets of this
    step's tick) or, None, what it says now."""
    t = held if held is not None else pilot.targets()
    return {
        "heading_target_rad": t.heading_target_rad,
        "heading_ref_rad": t.heading_ref_rad,
        "altitude_target_m": t.altitude_target_m,
        "altitude_ref_m": t.altitude_ref_m,
        "airspeed_target_mps": t.airspeed_target_mps,
        "airspeed_ref_mps": t.airspeed_ref_mps,
        "heading_steady": t.heading_steady,
        "altitude_steady": t.altitude_steady,
        "airspeed_steady": t.airspeed_steady,
    }


def log_events(log: "LogWriter", pilots: dict[str, Pilot], already: int) -> int:
    """Log pilot events not yet logged; returns the new count."""
    if sum(len(p.events) for p in pilots.values()) == already:
        return already  # nothing new (every log tick asks): no sort of them all
    events = sorted(
        (e for p in pilots.values() for e in p.events), key=lambda e: (e.t_s, e.aircraft)
    )
    for e in events[already:]:
        log.json(
            ch.EVENTS_TOPIC,
            e.t_s,
            {
                "t_s": round(e.t_s, 9),
                "aircraft": e.aircraft,
                "kind": e.kind,
                "index": e.index,
                "detail": e.detail,
            },
        )
    return len(events)


def log_plan_records(log: "LogWriter", recorders: Sequence[PlanRecordingPilot]) -> None:
    """Log the plan records the planners made since the last call, one message each."""
    for pilot in recorders:
        for record in pilot.drain_plan_records():
            log.json(ch.PLANNER_TOPIC, float(record["t_s"]), record)


def finish_log(
    log: "LogWriter",
    pilots: dict[str, Pilot],
    n_events: int,
    landing: LandingRecord | None,
    t_end: float,
    summary: RunSummary,
) -> Path:
    """Write the last events, the touchdown (if any), the stop event and the summary, and
    close the log; returns its path.

    Raises
    ------
    LogError
        The log could not be written (harness.record.writer.LogWriter.close).
    """
    log_events(log, pilots, n_events)
    if landing is not None:
        log.json(
            ch.EVENTS_TOPIC,
            landing.t_s,
            {
                "t_s": round(landing.t_s, 9),
                "aircraft": landing.aircraft,
                "kind": str(EventKind.TOUCHDOWN),
                "index": 0,
                "detail": f"{landing.outcome}: {landing.detail}",
            },
        )
    log.json(
        ch.EVENTS_TOPIC,
        t_end,
        {
            "t_s": t_end,
            "aircraft": "",
            "kind": "stop",
            "index": 0,
            "detail": f"{summary.stop_reason}: {summary.stop_detail}",
        },
    )
    log.json(ch.SUMMARY_TOPIC, t_end, summary.to_json())
    return log.close()
