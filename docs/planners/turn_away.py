"""A sense-and-avoid planner written outside the harness: turn away from the nearest threat.

While a predicted conflict is held, and for ``hold_s`` after the last one clears, fly a
heading ``turn_deg`` off the original one, away from the side the threat passes on; then fly
the original heading again.
"""

import math

from pydantic import BaseModel, Field

from harness.plan import AircraftState, HeadingTarget, Perception, Plan, PlannerContext


class Params(BaseModel):
    turn_deg: float = Field(30.0, gt=0.0, le=90.0)  # [deg] the turn away
    rate_dps: float = Field(2.0, gt=0.0, le=10.0)  # [deg/s] its heading rate
    hold_s: float = Field(20.0, ge=0.0)  # [s] kept this long after the conflicts clear


class TurnAway:
    name = "turn_away"
    phases = ("cruise", "avoid")

    def __init__(self, params: Params, context: PlannerContext) -> None:
        self.params, self.phase, self.clear_at = params, "cruise", -math.inf
        self.route_rad = context.start.heading_rad  # the heading to come back to

    def update(self, own: AircraftState, perception: Perception) -> Plan | None:
        threat = perception.conflicts.most_serious()
        if threat is not None:
            self.clear_at = own.t_s + self.params.hold_s
        phase = "avoid" if own.t_s < self.clear_at else "cruise"
        if phase == self.phase or (phase == "avoid" and threat is None):
            return None  # keep the plan being flown
        self.phase, heading = phase, self.route_rad
        if threat is not None:  # turn away from the side of the threat's closest approach
            rel = threat.intruder_cpa_enu_m - own.pos_enu_m
            side = math.sin(math.atan2(rel[0], rel[1]) - own.heading_rad)
            heading += math.copysign(math.radians(self.params.turn_deg), -side)
        rate = math.radians(self.params.rate_dps)
        return Plan(own.t_s, phase, HeadingTarget(heading % (2 * math.pi), rate))

    def summary(self) -> dict[str, float | None]:
        return {"turn_deg": self.params.turn_deg}


def build(params: Params, context: PlannerContext) -> TurnAway:
    return TurnAway(params, context)


build.Params = Params  # type: ignore[attr-defined]  # harness validate checks params with it
