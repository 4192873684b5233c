"""A sense-and-avoid planner written outside the harness: turn away from the nearest threat.

While any predicted conflict is held, fly a heading ``turn_deg`` away from the side the
nearest threat is on; once none is held, fly the original heading again.
"""

import math

from pydantic import BaseModel, Field

from harness.plan import HeadingTarget, Perception, Plan, PlannerContext


class Params(BaseModel):
    turn_deg: float = Field(30.0, gt=0.0, le=90.0)  # [deg] the turn away
    rate_dps: float = Field(2.0, gt=0.0, le=10.0)  # [deg/s] its heading rate


class TurnAway:
    name = "turn_away"
    phases = ("cruise", "avoid")

    def __init__(self, params: Params, context: PlannerContext) -> None:
        self.params, self.phase = params, "cruise"
        self.route_rad = context.start.heading_rad  # the heading to come back to

    def update(self, own, perception: Perception) -> Plan | None:  # noqa: ANN001
        threat = perception.conflicts.most_serious()
        phase = "avoid" if threat is not None else "cruise"
        if phase == self.phase:
            return None  # keep the plan being flown
        self.phase, heading = phase, self.route_rad
        if threat is not None:  # the threat's bearing from the ownship decides the side
            rel = threat.intruder_cpa_enu_m - own.pos_enu_m
            bearing = math.atan2(rel[0], rel[1])
            side = -1.0 if math.sin(bearing - own.heading_rad) > 0 else 1.0
            heading = own.heading_rad + side * math.radians(self.params.turn_deg)
        rate = math.radians(self.params.rate_dps)
        return Plan(own.t_s, phase, HeadingTarget(heading % (2 * math.pi), rate))

    def summary(self) -> dict[str, float | None]:
        return {"turn_deg": self.params.turn_deg}


def build(params: Params, context: PlannerContext) -> TurnAway:
    return TurnAway(params, context)


build.Params = Params
