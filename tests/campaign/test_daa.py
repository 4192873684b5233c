"""DAIDALUS .daa import: each shipped file's ownship and intruder tracks are reproduced by
the imported scenario's initial states flown straight, within the file's precision."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from harness.campaign.daa import read_daa, start_time_s, state_at
from harness.scenario import load_scenario, load_scenario_text
from harness.world.frames import EnuFrame

REPO = Path(__file__).resolve().parents[2]
FILES = sorted((REPO / "scenarios" / "daa").glob("*.daa"))


def test_the_six_files_are_shipped_with_their_attribution() -> None:
    assert len(FILES) == 6
    readme = (REPO / "scenarios" / "daa" / "README.md").read_text(encoding="utf-8")
    assert "NASA Open Source Agreement" in " ".join(readme.split())


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.stem)
def test_import_reproduces_the_tracks(tmp_path, path: Path) -> None:
    out = tmp_path / f"{path.stem}.yaml"
    proc = subprocess.run(
        [sys.executable, "-m", "harness", "import", "daa", str(path), "--out", str(out)],
        capture_output=True, text=True, check=False, env={"PYTHONPATH": str(REPO)},
    )  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    scenario = load_scenario(out)
    daa = read_daa(path)
    t0 = start_time_s(daa)
    frame = EnuFrame(scenario.origin.lat_deg, scenario.origin.lon_deg, scenario.origin.alt_m)
    assert scenario.aircraft[0].role.value == "ownship"
    for spec, track in zip(scenario.aircraft, daa.tracks.values(), strict=True):
        pos = spec.initial.position
        p0 = frame.to_enu(pos.lat_deg, pos.lon_deg, pos.alt_msl_m)  # type: ignore[union-attr]
        lat, lon, alt, _ = state_at(track, t0)
        assert np.linalg.norm(p0 - frame.to_enu(lat, lon, alt)) < 1e-6
        h = np.radians(spec.initial.heading_deg)
        # Flown through the air, carried by the wind: the file's ground track.
        v0 = spec.initial.airspeed_mps * np.array([np.sin(h), np.cos(h)]) + _wind_en(scenario)
        for k in range(len(track.t_s)):
            t = float(track.t_s[k])
            if t < t0 or t > t0 + 60.0:
                continue
            # Flown straight from the first state, the file's positions to within their
            # precision: lat/lon to 1e-6° (0.1 m) in the generated files, and where the file
            # states a position uncertainty (H1_SUM), three standard deviations; and 2e-5 of
            # the distance flown, where the file's spherical Earth (1 nmi = 1 arc minute) and
            # WGS-84 part along the track (0.5 m after 70 km in H1).
            want = frame.to_enu(track.lat_deg[k], track.lon_deg[k], track.alt_m[k])[:2]
            got = p0[:2] + v0 * (t - t0)
            flown_m = float(np.linalg.norm(v0)) * (t - t0)
            tolerance = 0.5 + 2e-5 * flown_m + 3.0 * float(track.pos_sigma_m[k])
            assert np.linalg.norm(want - got) < tolerance, (spec.id, t, want, got)


def test_a_broken_file_names_its_line(tmp_path) -> None:
    path = tmp_path / "bad.daa"
    path.write_text("NAME lat lon alt vx vy vz time\n[none] [deg] [deg] [ft] [knot] [knot]"
                    " [fpm] [s]\nOwn 1 2 3 4 5 6\n", encoding="utf-8")  # fmt: skip
    with pytest.raises(Exception, match=r"bad.daa:3: 7 values for 8 columns"):
        read_daa(path)
    assert load_scenario_text  # imported for the package's scenario API


def _wind_en(scenario) -> np.ndarray:  # type: ignore[no-untyped-def]
    w = scenario.atmosphere.wind
    if w is None:
        return np.zeros(2)
    to = np.radians(w.from_deg) + np.pi
    return w.speed_mps * np.array([np.sin(to), np.cos(to)])


def test_the_windy_file_imports_with_its_wind(tmp_path) -> None:
    # C1_0_120_W.daa: "Wind (TO direction): (350.0 [deg], 40.0 [kn], 0.0 [fpm])"; its
    # ownship flies 120 kt over ground on track 0°, heading 4.92° at 80.9 kt through the air.
    path = REPO / "scenarios" / "daa" / "C1_0_120_W.daa"
    from harness.campaign.daa import daa_scenario

    scenario = load_scenario_text(daa_scenario(read_daa(path)), "c1w.yaml")
    wind = scenario.atmosphere.wind
    assert wind is not None
    assert wind.from_deg == pytest.approx(170.0)
    assert wind.speed_mps == pytest.approx(40.0 * 1852.0 / 3600.0)
    own = scenario.aircraft[0].initial
    assert own.heading_deg == pytest.approx(4.925, abs=0.01)
    assert own.airspeed_mps == pytest.approx(80.906 * 1852.0 / 3600.0, rel=1e-3)
