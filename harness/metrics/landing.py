"""Touchdown outcomes: the first ground contact judged against the runways and their limits."""

import math
from dataclasses import dataclass
from enum import StrEnum

from harness.scenario.runway import RunwaySpec
from harness.world.aircraft import GroundContact
from harness.world.runway import Runway
from harness.world.state import AircraftState


class Outcome(StrEnum):
    """How a touchdown ended the run."""

    LANDED = "landed"
    CRASHED = "crashed"


@dataclass(frozen=True)
class LandingRecord:
    """The first touchdown of a run (``landing`` in ``/summary``).

    Distances are NaN (null in JSON) when the aircraft touched down off every runway.

    Attributes
    ----------
    aircraft : str
        Who touched down.
    runway : str | None
        The runway touched, or None off every runway.
    t_s : float
        Simulation time of the first contact [s].
    sink_rate_mps : float
        Rate of descent at contact [m/s], positive down.
    aim_point_distance_m : float
        Along the runway from its aim point to the contact, positive beyond it [m].
    centreline_offset_m : float
        From the centreline, positive right looking along the runway [m].
    bank_deg, pitch_deg : float
        Attitude at contact [deg].
    ground_speed_mps : float
        Horizontal speed at contact [m/s].
    outcome : Outcome
        Landed or crashed.
    detail : str
        Why (what touched, which limit was broken).
    threshold_distance_m : float
        Along the runway from its threshold to the contact [m] (NaN off every runway).
    """

    aircraft: str
    runway: str | None
    t_s: float
    sink_rate_mps: float
    aim_point_distance_m: float
    centreline_offset_m: float
    bank_deg: float
    pitch_deg: float
    ground_speed_mps: float
    outcome: Outcome
    detail: str
    threshold_distance_m: float = math.nan


class TouchdownMonitor:
    """Judges an aircraft's first ground contact.

    A touchdown on the gear over a runway, with the sink rate, bank and pitch inside that
    runway's limits, is a landing; a touchdown off every runway, on the structure (nose, tail,
    wing tip) or outside a limit is a crash.

    Parameters
    ----------
    runways : list[Runway]
        The scenario's runways (geometry).
    specs : list[RunwaySpec]
        Their scenario entries (the crash limits), in the same order.
    """

    def __init__(self, runways: list[Runway], specs: list[RunwaySpec]) -> None:
        self.runways = runways
        self.limits = {s.id: s for s in specs}

    def judge(self, aircraft: str, s: AircraftState, contact: GroundContact) -> LandingRecord:
        """The record of a touchdown happening now."""
        sink = -s.vertical_speed_mps
        ground_speed = math.hypot(float(s.vel_enu_mps[0]), float(s.vel_enu_mps[1]))
        bank, pitch = math.degrees(s.roll_rad), math.degrees(s.pitch_rad)
        on = None
        for rwy in self.runways:
            p = rwy.locate(s.pos_enu_m, s.alt_msl_m)
            if rwy.contains(p):
                on = (rwy, p)
                break
        if on is None:
            runway, aim, cross, along = None, math.nan, math.nan, math.nan
            problems = ["touched down off every runway"]
        else:
            rwy, p = on
            runway, aim, cross, along = rwy.id, p.along_m - rwy.aim_point_m, p.cross_m, p.along_m
            lim = self.limits[rwy.id]
            problems = []
            if sink > lim.crash_sink_rate_mps:
                problems.append(f"sink rate {sink:.2f} m/s above {lim.crash_sink_rate_mps:g} m/s")
            if abs(bank) > lim.crash_bank_deg:
                problems.append(f"bank {bank:+.1f}° beyond ±{lim.crash_bank_deg:g}°")
            if not lim.crash_pitch_min_deg <= pitch <= lim.crash_pitch_max_deg:
                problems.append(
                    f"pitch {pitch:+.1f}° outside {lim.crash_pitch_min_deg:g}…"
                    f"{lim.crash_pitch_max_deg:g}°"
                )
        if contact.structure:
            problems.insert(0, "the structure touched the ground")
        outcome = Outcome.CRASHED if problems else Outcome.LANDED
        where = f"runway {runway}" if runway else "the ground"
        detail = "; ".join(problems) if problems else f"on {where}"
        return LandingRecord(
            aircraft=aircraft,
            runway=runway,
            t_s=s.t_s,
            sink_rate_mps=sink,
            aim_point_distance_m=aim,
            centreline_offset_m=cross,
            bank_deg=bank,
            pitch_deg=pitch,
            ground_speed_mps=ground_speed,
            outcome=outcome,
            detail=detail,
            threshold_distance_m=along,
        )
