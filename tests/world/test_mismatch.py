"""Plant mismatch: the ``mismatch:`` factors change the model JSBSim flies — its lift,
control power, mass and inertia — and leave the energy controller's model nominal."""

import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from harness.catalog import resolve_model
from harness.errors import ModelError
from harness.pilots.energy import EnergyPilot
from harness.scenario import load_scenario_text
from harness.scenario.mismatch import MismatchSpec
from harness.world.mismatch import perturb
from harness.world.world import World

TEXT = """\
schema_version: 1
name: mismatch
duration_s: 10
origin: {{lat_deg: 45.5, lon_deg: -73.6, alt_m: 0}}
aircraft:
  - id: uav
    role: ownship
    model: rcam
    initial: {{position: {{enu_m: [0, 0, 3000]}}, heading_deg: 0, airspeed_mps: 150}}
    pilot: {{type: energy, control_hz: 60}}
{mismatch}
rates: {{pilot_hz: 60}}
"""


def _world(mismatch: str = "") -> World:
    return World(load_scenario_text(TEXT.format(mismatch=mismatch)))


def _rcam_xml() -> ET.Element:
    loc = resolve_model("rcam")
    return ET.parse(loc.aircraft_dir / "rcam" / "rcam.xml").getroot()


def test_each_factor_finds_its_terms_in_the_rcam_model() -> None:
    spec = MismatchSpec(lift=1.1, drag=0.9, pitching_moment=1.1, control=0.9, mass=1.1, inertia=1.1)
    counts = perturb(_rcam_xml(), spec, "rcam")
    # One function per axis; the elevator in α_t and C_m, the aileron in C_l, the rudder in
    # C_Y, C_l and C_n; the empty weight; six inertia entries.
    assert counts == {"lift": 1, "drag": 1, "pitching_moment": 1, "control": 6, "mass": 1,
                      "inertia": 6}  # fmt: skip


def test_a_factor_with_nothing_to_scale_is_an_error() -> None:
    root = _rcam_xml()
    for axis in root.find("aerodynamics").findall("axis"):  # type: ignore[union-attr]
        if axis.get("name") == "YAW":
            root.find("aerodynamics").remove(axis)  # type: ignore[union-attr]
    with pytest.raises(ModelError, match="yawing_moment"):
        perturb(root, MismatchSpec(yawing_moment=1.1), "rcam")


def test_mismatch_scales_the_flown_plant() -> None:
    nominal = _world().aircraft["uav"]
    flown = _world("    mismatch: {lift: 1.2, control: 0.8, mass: 1.1, inertia: 1.1}")
    flown = flown.aircraft["uav"]
    a, b = nominal.fdm, flown.fdm
    # The lift force is 1.2 × the (unchanged) coefficient's q̄ S C_L.
    qsc = b["aero/qbar-psf"] * b["metrics/Sw-sqft"] * b["aero/rcam/CL"]
    assert b["aero/force/lift-lbs"] / qsc == pytest.approx(1.2, rel=1e-9)
    qsc = a["aero/qbar-psf"] * a["metrics/Sw-sqft"] * a["aero/rcam/CL"]
    assert a["aero/force/lift-lbs"] / qsc == pytest.approx(1.0, rel=1e-9)
    assert b["inertia/ixx-slugs_ft2"] / a["inertia/ixx-slugs_ft2"] == pytest.approx(1.1)
    assert b["inertia/mass-slugs"] / a["inertia/mass-slugs"] == pytest.approx(1.1, rel=1e-3)
    # Heavier and with more lift per α: trimmed at another α, with more tail deflection for
    # the weaker elevator. Both still fly level at 150 m/s.
    assert not math.isclose(flown.trim.alpha_rad, nominal.trim.alpha_rad, abs_tol=1e-4)
    assert flown.state().airspeed_mps == pytest.approx(150.0, abs=0.1)


def test_the_controller_keeps_the_nominal_model() -> None:
    pilots = []
    for mismatch in ("", "    mismatch: {lift: 1.2, pitching_moment: 0.8, control: 0.8}"):
        scenario = load_scenario_text(TEXT.format(mismatch=mismatch))
        world = World(scenario)
        aircraft = world.aircraft["uav"]
        spec = scenario.aircraft[0].pilot
        pilots.append(EnergyPilot("uav", spec, aircraft, aircraft.state(),  # type: ignore[arg-type]
                                  np.random.default_rng(0)))  # fmt: skip
    nominal, mismatched = pilots
    cond = nominal.trim
    for p in pilots:
        assert type(p.model).__name__ == "RcamModel"
    from harness.control.model import FlightCondition

    c = FlightCondition(150.0, cond.alpha_rad, 0.0, (0.0, 0.0, 0.0), cond.density_kgm3)
    assert mismatched.model.lift_slope_per_rad(c) == nominal.model.lift_slope_per_rad(c)
    f_nom = nominal.model.forces_moments(c, cond.surfaces)
    f_mis = mismatched.model.forces_moments(c, cond.surfaces)
    assert np.array_equal(np.asarray(f_nom[0]), np.asarray(f_mis[0]))
    assert np.array_equal(np.asarray(f_nom[1]), np.asarray(f_mis[1]))
