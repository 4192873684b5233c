"""Generated encounters in a steady wind: the ``atmosphere`` part reaches the scenario, the
id and the row's parameters, and the ground tracks still meet at the designed closest
approach; without it the ids and scenarios are those of before."""

import hashlib
import json
import math
from pathlib import Path

import numpy as np
import pytest

from harness.campaign.encounters import build_encounters
from harness.campaign.generator import encounter_geometry
from harness.campaign.spec import load_campaign
from harness.campaign.task import RunTask, run_task
from harness.errors import ScenarioError
from harness.replay.reader import read_log
from harness.scenario import load_scenario_text

CAMPAIGN = """\
schema_version: 1
name: windy
methods: [none]
encounters:
  - type: generator
    relative_heading_deg: {rel}
    horizontal_miss_m: 1000
    time_to_cpa_s: 40
    after_cpa_s: 5
{atmosphere}"""
WIND = "    atmosphere: {wind_from_deg: 60, wind_speed_mps: 15}\n"
AIR = "    atmosphere: {wind_from_deg: 0, wind_speed_mps: 15, velocities: air}\n"


def _encounters(tmp_path: Path, atmosphere: str = "", rel: str = "180") -> list:
    path = tmp_path / "c.yaml"
    path.write_text(CAMPAIGN.format(atmosphere=atmosphere, rel=rel), encoding="utf-8")
    return build_encounters(load_campaign(path), tmp_path)


def test_without_an_atmosphere_ids_and_scenarios_are_unchanged(tmp_path: Path) -> None:
    text = """\
schema_version: 1
name: c
methods: [none, dgg]
encounters:
  - type: generator
    horizontal_miss_m: {grid: [0, 500]}
    relative_heading_deg: {uniform: [150, 210]}
    intruder: {speed_change_mps: {grid: [0, 20]}}
    samples: 2
"""
    path = tmp_path / "c.yaml"
    path.write_text(text, encoding="utf-8")
    got = build_encounters(load_campaign(path), tmp_path)
    # Pinned before the atmosphere part existed: ids and scenario texts must not change.
    pinned = [("c4df8ba5e4ef", "15a17f9d71b9"), ("88fa8e989bbe", "a0bf6fed5bc9"),
              ("406552d4a7a8", "0a5d09056fb5")]  # fmt: skip
    have = [(e.id, hashlib.sha1(e.text.encode()).hexdigest()[:12]) for e in got]
    assert len(have) == 8 and have[0] == pinned[0] and have[1] == pinned[1]
    assert have[-1] == pinned[2]
    assert not any(k.startswith("atmosphere") for e in got for k in e.params)
    assert all("atmosphere" not in e.text for e in got)


def test_the_atmosphere_reaches_the_scenario_the_id_and_the_parameters(tmp_path: Path) -> None:
    (calm,) = _encounters(tmp_path)
    part = "    atmosphere: {wind_from_deg: {grid: [60, 420]}, wind_speed_mps: 15,"
    part += " turbulence: {grid: [none, moderate]}}\n"
    windy = _encounters(tmp_path, part)
    assert (
        len(windy) == 4 and len({e.id for e in windy}) == 4 and calm.id not in {e.id for e in windy}
    )
    for e in windy:
        assert e.params["atmosphere.wind_speed_mps"] == 15.0
        assert e.params["atmosphere.turbulence"] in ("none", "moderate")
        s = load_scenario_text(e.text, e.filename)
        assert s.atmosphere.wind is not None
        assert s.atmosphere.wind.from_deg == pytest.approx(60.0)  # 420 wraps to 60
        assert s.atmosphere.wind.speed_mps == 15.0
        turbulent = e.params["atmosphere.turbulence"] == "moderate"
        assert (s.atmosphere.turbulence is not None) == turbulent
    # Heading and airspeed are air data: the ground velocity less the wind.
    own = load_scenario_text(windy[0].text, "w.yaml").aircraft[0].initial
    wind = -15.0 * _unit(60.0)
    air = 150.0 * _unit(0.0) - wind
    assert own.airspeed_mps == pytest.approx(math.hypot(*air), abs=1e-9)
    assert own.heading_deg == pytest.approx(math.degrees(math.atan2(*air)), abs=1e-6)
    # Through the air: the parameters are the heading and airspeed, the starts move upwind.
    (over_air,) = _encounters(tmp_path, AIR)
    assert over_air.params["atmosphere.velocities"] == "air"
    own_air = load_scenario_text(over_air.text, "a.yaml").aircraft[0].initial
    assert (own_air.heading_deg, own_air.airspeed_mps) == (0.0, 150.0)
    start = np.asarray(own_air.position.enu_m[:2])  # type: ignore[union-attr]
    assert start == pytest.approx(-40.0 * (150.0 - 15.0) * _unit(0.0))  # a 15 m/s head wind


def _unit(deg: float) -> np.ndarray:
    return np.array([math.sin(math.radians(deg)), math.cos(math.radians(deg))])


def test_a_bad_turbulence_is_located(tmp_path: Path) -> None:
    with pytest.raises(ScenarioError) as err:
        _encounters(tmp_path, "    atmosphere: {turbulence: {choice: [light, rough]}}\n")
    first = str(err.value).splitlines()[0]
    assert first.startswith(f"{tmp_path / 'c.yaml'}:10:"), first
    assert "unknown turbulence 'rough'" in first and "encounters[0].atmosphere.turbulence" in first


def _fly(tmp_path: Path, rel: str, wind: str) -> tuple[dict, np.ndarray, np.ndarray]:
    """The row of a run without avoidance, and the ownship's and the intruder's ENU
    positions [m] at the designed closest approach (t = 40 s)."""
    (e,) = _encounters(tmp_path, wind, rel)
    logs = tmp_path / f"logs{len(list(tmp_path.glob('logs*')))}"
    row = run_task(RunTask("windy", e, "none", None, 1, log_dir=str(logs), log_policy="all"))
    assert row["status"] == "ok", row["error"]
    log = read_log(Path(row["log"]))
    at = [
        int(np.argmin(np.abs(t.t_s - 40.0)))
        for t in (log.tracks["ownship"], log.tracks["intruder"])
    ]
    return row, log.tracks["ownship"].pos_enu_m[at[0]], log.tracks["intruder"].pos_enu_m[at[1]]


@pytest.mark.parametrize("rel", ["180", "100"])
def test_flown_without_avoidance_the_ground_tracks_meet_as_designed(
    tmp_path: Path, rel: str
) -> None:
    calm, own_calm, intr_calm = _fly(tmp_path, rel, "")
    assert "atmosphere.wind_speed_mps" not in json.loads(calm["params_json"])
    # Without avoidance both fly straight: the calm run misses by the designed 1000 m to a
    # few metres (the trim's small transients).
    assert calm["min_horizontal_m"] == pytest.approx(1000.0, abs=10.0)
    # 15 m/s from 60° with ground speeds and courses (the default), and a 15 m/s head wind
    # on the ownship with airspeeds and headings (over ground the RCAM would need 165 m/s).
    for wind in (WIND, AIR):
        windy, own, intr = _fly(tmp_path, rel, wind)
        assert json.loads(windy["params_json"])["atmosphere.wind_speed_mps"] == 15.0
        assert windy["min_horizontal_m"] == pytest.approx(calm["min_horizontal_m"], abs=1.0)
        # Where it was designed: the ownship at the origin, the intruder at m·n, at T. Had
        # the starts or the air data not been corrected for the wind, both would be w·T =
        # 600 m off.
        (e,) = _encounters(tmp_path, wind, rel)
        g = encounter_geometry(e.params)
        intr_cpa = g["intruder_start_m"] + 40.0 * g["intruder_ground_speed_mps"] * _unit(
            g["intruder_course_deg"]
        )
        for own_at, intr_at in ((own_calm, intr_calm), (own, intr)):
            assert float(np.hypot(*own_at[:2])) < 5.0
            assert float(np.hypot(*(intr_at[:2] - intr_cpa))) < 5.0
        assert float(np.hypot(*(own - own_calm)[:2])) < 1.0, wind
        assert float(np.hypot(*(intr - intr_calm)[:2])) < 1.0, wind
