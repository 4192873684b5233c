"""DAIDALUS ``.daa`` encounter files: read, and turn into a scenario.

The format (NASA DAIDALUS, ``Scenarios/``; see ``scenarios/daa/README.md``): comment lines
start with ``#``; a header of column names, then a line of units in brackets, both comma- or
space-separated; then one row per aircraft state, not necessarily grouped by time. The
aircraft of the first data row is the ownship. Velocities come either as ``vx, vy, vz``
(east, north, up) or as ``trk, gs, vs`` (track from north, ground speed, vertical speed);
the units line rules (deg, ft, m, knot, fpm, m/s, s, nmi, nmi/s, unitless, none).

The scenario starts when every aircraft has a state (the latest first time), each from its
state then: geodetic position, heading along its ground track, airspeed equal to its ground
speed. The ground velocity is fitted to the file's positions from then on (a straight line, in
the scenario's WGS-84 ENU frame), not read from its velocity
columns: DAIDALUS places positions on a sphere on which a nautical mile is an arc minute
(radius 6 366 707 m), so at 40° of latitude its stated ground speeds and the WGS-84 distance
between its positions differ by about 0.4 % — the positions are what the encounter is. A
file's wind (the DAA generator's header comment ``## Wind (TO direction): (350.0 [deg],
40.0 [kn], 0.0 [fpm])``) becomes the scenario's ``atmosphere.wind``; each aircraft then
starts with the heading and airspeed of its ground velocity minus the wind, so the ground
tracks — the encounter's geometry — are the file's.
"""

import math
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from harness.campaign.text import scenario_text
from harness.errors import ScenarioError
from harness.units import FT_TO_M, KT_TO_MPS

NMI_M = 1852.0  # [m/nmi], exact by definition
_UNITS: dict[str, float] = {
    "deg": 1.0,
    "ft": FT_TO_M,
    "m": 1.0,
    "knot": KT_TO_MPS,
    "kn": KT_TO_MPS,
    "kts": KT_TO_MPS,
    "fpm": FT_TO_M / 60.0,
    "m/s": 1.0,
    "s": 1.0,
    "nmi": NMI_M,
    "nmi/s": NMI_M,
    "none": 1.0,
    "unitless": 1.0,
}


@dataclass(frozen=True)
class DaaTrack:
    """One aircraft's states from a ``.daa`` file, in time order (SI).

    Attributes
    ----------
    name : str
        Its name in the file.
    t_s : numpy.ndarray, shape (K,)
        Times [s].
    lat_deg, lon_deg, alt_m : numpy.ndarray, shape (K,)
        Geodetic positions (altitude [m]).
    vel_enu_mps : numpy.ndarray, shape (K, 3)
        Velocities, east-north-up [m/s].
    pos_sigma_m : numpy.ndarray, shape (K,)
        Horizontal position standard deviation [m] (the larger of ``s_EW_std`` and
        ``s_NS_std``; 0 in files without them).
    """

    name: str
    t_s: np.ndarray
    lat_deg: np.ndarray
    lon_deg: np.ndarray
    alt_m: np.ndarray
    vel_enu_mps: np.ndarray
    pos_sigma_m: np.ndarray


@dataclass(frozen=True)
class DaaFile:
    """A parsed ``.daa`` file: its tracks, the ownship's name first, and its wind.

    Attributes
    ----------
    wind_enu_mps : numpy.ndarray | None
        The header comment's horizontal wind (the velocity of the air, east-north) [m/s],
        shape (2,); None without one.
    """

    path: Path
    ownship: str
    tracks: dict[str, DaaTrack]
    wind_enu_mps: np.ndarray | None = None


_WIND = re.compile(
    r"wind\s*\(to direction\)\s*:\s*\(\s*([-+0-9.eE]+)\s*\[(\w+)\]\s*,"
    r"\s*([-+0-9.eE]+)\s*\[([\w/]+)\]",
    re.IGNORECASE,
)


def _wind(p: Path, lines: list[str]) -> np.ndarray | None:
    """The wind of a header comment ``## Wind (TO direction): (DIR [deg], SPEED [unit], …)``."""
    for n, line in enumerate(lines):
        if not line.lstrip().startswith("#"):
            continue
        m = _WIND.search(line)
        if m is None:
            continue
        to_deg, angle_unit, speed, speed_unit = m.groups()
        if angle_unit.lower() != "deg" or speed_unit.lower() not in _UNITS:
            raise ScenarioError(f"{p}:{n + 1}: the wind's units [{angle_unit}], [{speed_unit}]")
        v = float(speed) * _UNITS[speed_unit.lower()]
        to = math.radians(float(to_deg))
        return np.array([v * math.sin(to), v * math.cos(to)])
    return None


def _split(line: str) -> list[str]:
    return [c for c in line.replace(",", " ").split() if c]


def read_daa(path: str | Path) -> DaaFile:
    """Parse a ``.daa`` file.

    Raises
    ------
    ScenarioError
        ``FILE:LINE``: a missing column, an unknown unit, a row of the wrong length or a
        value that is not a number.
    """
    p = Path(path)
    try:
        lines = p.read_text(encoding="utf-8").splitlines()
    except (OSError, UnicodeDecodeError) as exc:
        raise ScenarioError(f"{p}: cannot be read as a .daa file: {exc}") from None
    rows = [
        (n + 1, ln) for n, ln in enumerate(lines) if ln.strip() and not ln.lstrip().startswith("#")
    ]
    if len(rows) < 3:
        raise ScenarioError(f"{p}: expected a header, a units line and states")
    header = [c.lower() for c in _split(rows[0][1])]
    units = [u.strip("[]").lower() for u in _split(rows[1][1])]
    if len(units) != len(header):
        raise ScenarioError(f"{p}:{rows[1][0]}: {len(units)} units for {len(header)} columns")
    col = {name: i for i, name in enumerate(header)}
    for need in ("name", "lat", "lon", "alt", "time"):
        if need not in col:
            raise ScenarioError(f"{p}:{rows[0][0]}: no {need!r} column; got {', '.join(header)}")
    cartesian = all(c in col for c in ("vx", "vy", "vz"))
    if not cartesian and not all(c in col for c in ("trk", "gs", "vs")):
        raise ScenarioError(f"{p}:{rows[0][0]}: expected vx, vy, vz or trk, gs, vs columns")
    scale = []
    for name, unit in zip(header, units, strict=True):
        if unit not in _UNITS:
            raise ScenarioError(f"{p}:{rows[1][0]}: unknown unit [{unit}] of column {name!r}")
        scale.append(_UNITS[unit])
    by_name: dict[str, list[list[float]]] = {}
    order: list[str] = []
    for line_no, line in rows[2:]:
        cells = _split(line)
        if len(cells) != len(header):
            raise ScenarioError(f"{p}:{line_no}: {len(cells)} values for {len(header)} columns")
        name = cells[col["name"]]
        try:
            values = [
                float(c) * s if i != col["name"] else 0.0
                for i, (c, s) in enumerate(zip(cells, scale, strict=True))
            ]
        except ValueError:
            raise ScenarioError(
                f"{p}:{line_no}: a value is not a number: {line.strip()!r}"
            ) from None
        if name not in by_name:
            by_name[name] = []
            order.append(name)
        by_name[name].append(values)
    tracks = {}
    for name in order:
        a = np.array(by_name[name])
        a = a[np.argsort(a[:, col["time"]], kind="stable")]
        if cartesian:
            vel = a[:, [col["vx"], col["vy"], col["vz"]]]
        else:
            trk = np.radians(a[:, col["trk"]])
            gs = a[:, col["gs"]]
            vel = np.stack([gs * np.sin(trk), gs * np.cos(trk), a[:, col["vs"]]], axis=1)
        sigma = np.zeros(len(a))
        for c in ("s_ew_std", "s_ns_std"):
            if c in col:
                sigma = np.maximum(sigma, a[:, col[c]])
        tracks[name] = DaaTrack(
            name,
            a[:, col["time"]],
            a[:, col["lat"]],
            a[:, col["lon"]],
            a[:, col["alt"]],
            vel,
            sigma,
        )
    if len(tracks) < 2:
        raise ScenarioError(f"{p}: expected an ownship and at least one intruder")
    return DaaFile(p, order[0], tracks, _wind(p, lines))


def start_time_s(daa: DaaFile) -> float:
    """When every aircraft of the file has a state [s]."""
    return max(float(t.t_s[0]) for t in daa.tracks.values())


def state_at(track: DaaTrack, t_s: float) -> tuple[float, float, float, np.ndarray]:
    """Latitude, longitude [deg], altitude [m] and velocity [m/s] at ``t_s``: the row at
    that time, or linearly interpolated between the two around it."""
    lat = float(np.interp(t_s, track.t_s, track.lat_deg))
    lon = float(np.interp(t_s, track.t_s, track.lon_deg))
    alt = float(np.interp(t_s, track.t_s, track.alt_m))
    vel = np.array([np.interp(t_s, track.t_s, track.vel_enu_mps[:, k]) for k in range(3)])
    return lat, lon, alt, vel


def fitted_velocity(track: DaaTrack, t0_s: float, frame: Any) -> np.ndarray:
    """Ground velocity [m/s] (ENU of ``frame``; vertical from the file) of the straight line
    fitted to the positions from ``t0_s`` on (the file's own velocity with fewer than two
    states): the files' encounters are straight, and a fit over all of a noisy file's
    states (``H1_SUM.daa``) averages its noise out."""
    keep = track.t_s >= t0_s - 1e-9
    _, _, _, vel = state_at(track, t0_s)
    if int(keep.sum()) < 2:
        return vel
    t = track.t_s[keep] - t0_s
    points = zip(track.lat_deg[keep], track.lon_deg[keep], track.alt_m[keep], strict=True)
    xy = np.array([frame.to_enu(a, b, c)[:2] for a, b, c in points])
    slope = np.polyfit(t, xy, 1)[0]
    return np.array([slope[0], slope[1], vel[2]])


def _model_for(speed_mps: float, ownship: bool) -> str:
    """A model that trims at the files' airspeeds and altitudes (15 000–17 000 ft): the RCAM
    from 80 m/s for the ownship (its energy controller), the DHC-6 from 50 m/s, the
    Cessna 172 below (``C1_0_120_W.daa``'s ownship flies 120 kt over ground into a 40 kt
    wind, 81 kt through the air, where the DHC-6 does not trim); the F-16 for intruders
    from 90 m/s (the 737 does not trim at H1's 600 kt, nor at 180 kt at 15 000 ft), the
    DHC-6 below."""
    if ownship:
        return "rcam" if speed_mps >= 80.0 else "DHC6" if speed_mps >= 50.0 else "c172x"
    return "f16" if speed_mps >= 90.0 else "DHC6"


def daa_scenario(
    daa: DaaFile,
    ownship_model: str | None = None,
    intruder_model: str | None = None,
    after_cpa_s: float = 30.0,
    planner: dict[str, Any] | None = None,
) -> str:
    """The scenario YAML text of a ``.daa`` encounter.

    The ownship flies the sense-and-avoid pilot (the energy controller on the RCAM, the
    autopilot otherwise); intruders are scripted, holding their first heading, speed and
    altitude. The run lasts to the file's last time, or the straight-line closest approach
    plus ``after_cpa_s`` [s] when that is later.
    """
    from harness.world.frames import EnuFrame

    t0 = start_time_s(daa)
    own = daa.tracks[daa.ownship]
    lat0, lon0, _, _ = state_at(own, t0)
    frame = EnuFrame(lat0, lon0, 0.0)
    aircraft = []
    t_end = max(float(t.t_s[-1]) for t in daa.tracks.values()) - t0
    own_pos = own_vel = None
    wind = np.zeros(2) if daa.wind_enu_mps is None else daa.wind_enu_mps
    for k, (name, track) in enumerate(daa.tracks.items()):
        lat, lon, alt, _ = state_at(track, t0)
        vel = fitted_velocity(track, t0, frame)
        # Heading and airspeed from the velocity through the air: ground velocity − wind.
        air = vel[:2] - wind
        speed = float(np.hypot(air[0], air[1]))
        heading = math.degrees(math.atan2(air[0], air[1])) % 360.0
        is_own = name == daa.ownship
        model = (ownship_model if is_own else intruder_model) or _model_for(speed, is_own)
        spec: dict[str, Any] = {
            "id": "ownship" if is_own else f"intruder_{k}",
            "role": "ownship" if is_own else "intruder",
            "model": model,
            "icao": 0xC0FFEE if is_own else 0xA00000 + k,
            "initial": {
                "position": {"lat_deg": lat, "lon_deg": lon, "alt_msl_m": alt},
                "heading_deg": round(heading, 9) % 360.0,
                "airspeed_mps": round(speed, 6),
            },
        }
        pos = frame.to_enu(lat, lon, alt)
        if is_own:
            own_pos, own_vel = pos, vel
            spec["pilot"] = {
                "type": "sense_and_avoid",
                "planner": planner or {"type": "dgg"},
                "max_heading_rate_dps": 2,
                "controller": "energy" if model == "rcam" else "autopilot",
            }
        else:
            assert own_pos is not None and own_vel is not None
            rel_p, rel_v = (pos - own_pos)[:2], (vel - own_vel)[:2]
            vv = float(rel_v @ rel_v)
            if vv > 0.0:
                t_end = max(t_end, -float(rel_p @ rel_v) / vv + after_cpa_s)
        aircraft.append(spec)
    scenario = {
        "schema_version": 1,
        "name": daa.path.stem.replace(" ", "_")[:64] or "daa",
        "description": f"imported from the DAIDALUS encounter {daa.path.name} (t = {t0:g} s on)",
        "seed": 1,
        "duration_s": round(max(t_end, 1.0), 3),
        "rates": {"pilot_hz": 60},
        "origin": {"lat_deg": lat0, "lon_deg": lon0, "alt_m": 0.0},
        "aircraft": aircraft,
        "link": {"sensor": {"rate_hz": 5}},
        "detect": {"rate_hz": 10, "d_safe_m": 1852, "p_na": 0.1, "lookahead_s": 120},
    }
    if daa.wind_enu_mps is not None:
        from_deg = math.degrees(math.atan2(-wind[0], -wind[1])) % 360.0
        scenario["atmosphere"] = {
            "wind": {
                "from_deg": round(from_deg, 9) % 360.0,
                "speed_mps": round(float(np.hypot(*wind)), 6),
            }
        }
    return scenario_text(scenario)
