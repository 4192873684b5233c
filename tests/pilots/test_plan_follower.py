"""The plan follower flies every kind of plan on the RCAM and on the Aerosonde, in JSBSim,
with its references and the aircraft's states inside the aircraft's limits."""

import math
from dataclasses import dataclass

import numpy as np
import pytest

from harness.pilots.registry import build_pilot
from harness.pilots.sense_avoid import SenseAvoidPilot
from harness.plan.base import AltitudeProfile, HeadingTarget, PathTarget, Plan
from harness.scenario.model import AircraftSpec
from harness.world.aircraft import Aircraft, InitialCondition
from harness.world.frames import EnuFrame
from harness.world.limits import load_limits
from harness.world.models import resolve_model

FDM_HZ, PILOT_HZ, SENSE_HZ = 120, 60, 10
FRAME = EnuFrame(45.5, -73.6, 0.0)

# The Aerosonde's lateral loop needs its own gains (scenarios/aircraft/aerosonde_energy.yaml).
AEROSONDE_ENERGY = {
    "type": "energy",
    "control_hz": 60,
    "min_settling_s": 15,
    "gains": {"roll_kp_ps2": 16, "roll_kd_ps": 8, "heading_kp_ps2": 4, "heading_kd_ps": 4},
}
CASES = {
    "rcam": {"alt_m": 3000.0, "v_mps": 150.0, "energy": None},
    "aerosonde": {"alt_m": 500.0, "v_mps": 20.0, "energy": AEROSONDE_ENERGY},
}


@dataclass
class Flight:
    t_s: np.ndarray
    pos_enu_m: np.ndarray
    heading_rad: np.ndarray
    alt_m: np.ndarray
    roll_rad: np.ndarray
    roll_rate_radps: np.ndarray
    pitch_rate_radps: np.ndarray
    ref_roll_rad: np.ndarray
    ref_alt_m: np.ndarray


def fly(model: str, plan_at: float, make_plan, duration_s: float) -> Flight:
    case = CASES[model]
    pilot_spec = {"type": "sense_and_avoid", "planner": "none", "controller": "energy"}
    if case["energy"] is not None:
        pilot_spec["energy"] = case["energy"]
    spec = AircraftSpec.model_validate(
        {
            "id": "own",
            "role": "ownship",
            "model": model,
            "initial": {
                "position": {"enu_m": [0, 0, case["alt_m"]]},
                "heading_deg": 0,
                "airspeed_mps": case["v_mps"],
            },
            "pilot": pilot_spec,
        }
    )
    ic = InitialCondition(45.5, -73.6, case["alt_m"], 0.0, case["v_mps"])
    aircraft = Aircraft("own", resolve_model(model), 1 / FDM_HZ, FRAME, ic)
    start = aircraft.state()
    pilot = build_pilot(spec, aircraft, start, FRAME, np.random.default_rng(0))
    assert isinstance(pilot, SenseAvoidPilot)
    rows = []
    planned = False
    for k in range(round(duration_s * FDM_HZ)):
        if k % (FDM_HZ // PILOT_HZ) == 0:
            s = aircraft.state()
            if k % (FDM_HZ // SENSE_HZ) == 0:
                if not planned and s.t_s >= plan_at:
                    pilot.follower.follow(make_plan(s), s)
                    planned = True
                pilot.follower.check(s)
            aircraft.command(pilot.update(s))
            ref = pilot.reference() or {}
            p, q, r = (float(x) for x in s.rates_radps)
            sp, cp = math.sin(s.roll_rad), math.cos(s.roll_rad)
            rows.append(
                (
                    s.t_s, *s.pos_enu_m, s.heading_rad, s.alt_msl_m, s.roll_rad,
                    p + (q * sp + r * cp) * math.tan(s.pitch_rad), q * cp - r * sp,
                    ref.get("roll_rad", math.nan), ref.get("altitude_m", math.nan),
                )
            )  # fmt: skip
        aircraft.step()
    a = np.array(rows)
    return Flight(a[:, 0], a[:, 1:4], *(a[:, k] for k in range(4, 11)))


def assert_inside_limits(model: str, f: Flight) -> None:
    lim = load_limits(model)
    assert np.max(np.abs(f.ref_roll_rad)) <= lim.roll_max_rad
    # The aircraft follows its reference closely: 5 % over a limit at most.
    assert np.max(np.abs(f.roll_rad)) <= 1.05 * lim.roll_max_rad
    assert np.max(np.abs(f.roll_rate_radps)) <= 1.05 * lim.roll_rate_max_rps
    assert np.max(np.abs(f.pitch_rate_radps)) <= 1.05 * lim.pitch_rate_max_rps


@pytest.mark.parametrize("model", ["rcam", "aerosonde"])
def test_a_heading_plan_turns_to_its_heading(model: str) -> None:
    target = math.radians(60.0)

    def plan(s):
        return Plan(s.t_s, "avoid", HeadingTarget(target, math.radians(3.0)))

    f = fly(model, 5.0, plan, 150.0 if model == "rcam" else 90.0)  # the RCAM turns at 1.7°/s
    assert_inside_limits(model, f)
    final = math.degrees((f.heading_rad[-1] - target + math.pi) % (2 * math.pi) - math.pi)
    assert abs(final) < 0.5
    # The altitude is held through the turn.
    assert np.max(np.abs(f.alt_m - f.alt_m[0])) < 15.0


@pytest.mark.parametrize("model", ["rcam", "aerosonde"])
def test_an_altitude_profile_climbs_to_its_level(model: str) -> None:
    v = CASES[model]["v_mps"]
    climb = 100.0 if model == "rcam" else 30.0

    def plan(s):
        gamma = math.radians(2.0)
        profile = AltitudeProfile.flight_path(s.t_s, s.alt_msl_m, gamma, v, s.alt_msl_m + climb)
        return Plan(s.t_s, "climb", profile)

    f = fly(model, 5.0, plan, 90.0)
    assert_inside_limits(model, f)
    assert f.alt_m[-1] - f.alt_m[0] == pytest.approx(climb, abs=3.0)
    # The reference never overshoots its level.
    assert np.nanmax(f.ref_alt_m) <= f.alt_m[0] + climb + 0.5
    assert abs(math.degrees(f.heading_rad[-1])) < 0.5


@pytest.mark.parametrize("model", ["rcam", "aerosonde"])
def test_a_3d_path_flies_by_its_waypoints(model: str) -> None:
    v = CASES[model]["v_mps"]
    h0 = CASES[model]["alt_m"]
    leg = (120.0 if model == "rcam" else 60.0) * v  # legs longer than the turns
    climb = 0.01 * leg  # a 0.6° climb on the middle leg, then back down
    waypoints = np.array(
        [[0.0, leg, h0], [0.7 * leg, 1.7 * leg, h0 + climb], [0.7 * leg, 2.7 * leg, h0]]
    )

    def plan(s):
        return Plan(s.t_s, "path", PathTarget(waypoints))

    f = fly(model, 2.0, plan, 3.1 * leg / v)
    assert_inside_limits(model, f)
    # A fly-by: each turn ends on the next leg, so the middle of every leg is flown on it
    # (within 1 % of the leg's length: the aircraft lags its reference a little).
    starts = np.vstack([[0.0, 0.0], waypoints[:-1, :2]])
    for a, b in zip(starts, waypoints[:, :2], strict=True):
        mid = 0.5 * (a + b)
        k = int(np.argmin(np.hypot(*(f.pos_enu_m[:, :2] - mid).T)))
        u = (b - a) / np.hypot(*(b - a))
        d = f.pos_enu_m[k, :2] - a
        off = abs(u[0] * d[1] - u[1] * d[0])
        assert off < 0.01 * leg + 30.0, f"{off:.0f} m off the leg {a} → {b}"
    # It cuts the corners, by no more than three times a circular turn at the roll limit
    # would, R (sec(Δψ/2) − 1) (the smoothed turn also keeps the roll-rate limit).
    radius = v * v / (9.80665 * math.tan(load_limits(model).roll_max_rad))
    cut = radius * (1.0 / math.cos(math.radians(22.5)) - 1.0)
    for wp in waypoints[:2]:
        miss = np.min(np.hypot(*(f.pos_enu_m[:, :2] - wp[:2]).T))
        assert miss < 3.0 * cut + 50.0, f"cut the corner at {wp} by {miss:.0f} m"
    # The last waypoint is reached, and the climb made: the highest point is within 15 % of
    # the middle waypoint's altitude (its ENU height, as the Earth curves away below it).
    assert np.min(np.hypot(*(f.pos_enu_m[:, :2] - waypoints[2, :2]).T)) < 50.0
    top = FRAME.to_geodetic(waypoints[1])[2]
    assert np.max(f.alt_m) == pytest.approx(top, abs=0.15 * climb)


def test_a_path_planned_in_altitude_flies_its_altitudes_far_from_the_origin() -> None:
    # Waypoints every 5 km to 20 km north, on a gentle 0.3° descent planned in altitude MSL:
    # ENU "up" falls 7.8 m below the altitude at 10 km and 31 m at 20 km, so a path flown in
    # "up" would be that much low there.
    h0 = CASES["rcam"]["alt_m"]
    north = np.array([5000.0, 10000.0, 15000.0, 20000.0])
    altitudes = h0 - math.tan(math.radians(0.3)) * north
    waypoints = np.column_stack([np.zeros_like(north), north])

    def plan(s):
        return Plan(s.t_s, "path", PathTarget(waypoints, altitudes_msl_m=altitudes))

    f = fly("rcam", 2.0, plan, 20500.0 / CASES["rcam"]["v_mps"])
    for wp, planned in zip(waypoints[1:], altitudes[1:], strict=True):
        k = int(np.argmin(np.hypot(*(f.pos_enu_m[:, :2] - wp).T)))
        assert f.alt_m[k] == pytest.approx(planned, abs=3.0), f"at {wp[1]:.0f} m north"
