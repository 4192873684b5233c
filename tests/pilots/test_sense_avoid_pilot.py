"""The sense-and-avoid pilot acts on its perception only, never on the truth it is handed."""

import math

import numpy as np

from harness.pilots.autopilot import Autopilot
from harness.pilots.inner import AutopilotLoop
from harness.pilots.sense_avoid import SenseAvoidPilot
from harness.plan.dgg import DggConfig, DggPlanner
from harness.world.aircraft import Aircraft, InitialCondition
from harness.world.frames import EnuFrame
from harness.world.limits import load_limits
from harness.world.models import resolve_model


def test_commands_do_not_depend_on_the_truth_of_the_traffic() -> None:
    frame = EnuFrame(45.5, -73.6, 0.0)
    aircraft = Aircraft(
        "own",
        resolve_model("rcam"),
        1 / 120,
        frame,
        InitialCondition(45.5, -73.6, 3000.0, math.radians(161), 150.0),
    )
    start = aircraft.state()

    def pilot() -> SenseAvoidPilot:
        inner = AutopilotLoop(Autopilot(aircraft.trim, start))
        p = SenseAvoidPilot("own", None, inner, start, load_limits("rcam"))
        p.planner = DggPlanner(DggConfig(), p.predict_course)
        return p

    a, b = pilot(), pilot()
    intruder = start.__class__(
        **{
            **{f: getattr(start, f) for f in start.__slots__},
            "pos_enu_m": np.array([0.0, 1000.0, 3000.0]),
        }
    )
    for _ in range(50):
        s = aircraft.state()
        ca = a.update(s, {})
        cb = b.update(s, {"own": s, "intruder": intruder})
        assert ca == cb
        aircraft.command(ca)
        for _ in range(6):
            aircraft.step()
