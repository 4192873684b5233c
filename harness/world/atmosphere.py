"""The scenario's weather flown by JSBSim: steady wind (optionally by altitude), discrete
1 − cos gusts and JSBSim's own Dryden turbulence, per aircraft, seeded from the run's seed.

The edge between the ``atmosphere:`` section (SI, weather-report directions) and JSBSim's
``atmosphere/*`` properties (feet per second, NED, the direction the air moves *to*).

Each aircraft is trimmed in calm air (``harness.world.aircraft``), then put into the wind
with the same motion *relative to the air*: its ground velocity gains the wind and the
initial condition is run again, so it starts trimmed in the moving air mass instead of
taking a step of sideslip and airspeed at t = 0.
"""

import math
from collections.abc import Mapping

import numpy as np

from harness.randomness import RandomStreams
from harness.scenario.atmosphere import (
    AtmosphereSpec,
    GustAxis,
    GustSpec,
    TurbType,
    TurbulenceModel,
    WindSpec,
)
from harness.units import FT_TO_M, M_TO_FT
from harness.world.aircraft import Aircraft

_TURB_TYPE = {TurbulenceModel.MILSPEC: TurbType.MILSPEC, TurbulenceModel.TUSTIN: TurbType.TUSTIN}


def _towards_ned(from_deg: float, speed_mps: float) -> np.ndarray:
    """The horizontal NED velocity [m/s], shape (3,), of air blowing from ``from_deg``."""
    to = math.radians(from_deg) + math.pi
    return np.array([speed_mps * math.cos(to), speed_mps * math.sin(to), 0.0])


def wind_ned_mps(spec: WindSpec | None, alt_msl_m: float) -> np.ndarray:
    """The steady wind at an altitude [m/s], NED, shape (3,): the layers of a profile
    interpolated linearly (as vectors), held constant above and below its ends."""
    if spec is None:
        return np.zeros(3)
    if not spec.profile:
        assert spec.from_deg is not None and spec.speed_mps is not None
        return _towards_ned(spec.from_deg, spec.speed_mps)
    layers = spec.profile
    heights = np.array([layer.altitude_m for layer in layers])
    vectors = np.array([_towards_ned(layer.from_deg, layer.speed_mps) for layer in layers])
    return np.array([np.interp(alt_msl_m, heights, vectors[:, i]) for i in range(3)])


def gust_factor(distance_m: float, length_m: float) -> float:
    """The 1 − cos shape (1 − cos(π s/H))/2 at ``distance_m`` s into a gust of gradient
    length H [m] (CS-25.341): 0 at the edges, 1 at s = H, 0 beyond 2H."""
    if distance_m <= 0.0 or distance_m >= 2.0 * length_m:
        return 0.0
    return 0.5 * (1.0 - math.cos(math.pi * distance_m / length_m))


def gust_direction_ned(gust: GustSpec) -> np.ndarray:
    """Unit NED vector of a positive gust: up for a vertical one, downwind for a horizontal."""
    if gust.axis == GustAxis.VERTICAL:
        return np.array([0.0, 0.0, -1.0])
    return _towards_ned(gust.from_deg, 1.0)


class Weather:
    """The atmosphere applied to every aircraft of a world.

    Parameters
    ----------
    spec : AtmosphereSpec
        The scenario's ``atmosphere:`` section.
    aircraft : Mapping[str, Aircraft]
        The trimmed aircraft, by id.
    seed : int
        The run's seed; each aircraft's turbulence draws from its own stream of it.
    """

    def __init__(self, spec: AtmosphereSpec, aircraft: Mapping[str, Aircraft], seed: int) -> None:
        self.spec = spec
        self.aircraft = dict(aircraft)
        self.varying = bool(spec.gusts) or (spec.wind is not None and bool(spec.wind.profile))
        streams = RandomStreams(seed)
        # Airspeed of each aircraft as each gust began, which paces the gust's shape [m/s].
        self._gust_speed: dict[tuple[str, int], float] = {}
        for aid, a in self.aircraft.items():
            if spec.wind is not None:
                enter_wind(a, wind_ned_mps(spec.wind, a.state().alt_msl_m))
            if spec.turbulence is not None:
                t = spec.turbulence
                fdm = a.fdm
                fdm["atmosphere/randomseed"] = int(
                    streams.stream(f"turbulence/{aid}").integers(1, 2**31 - 1)
                )
                fdm["atmosphere/turb-type"] = int(_TURB_TYPE[t.model])
                fdm["atmosphere/turbulence/milspec/severity"] = t.severity_index
                fdm["atmosphere/turbulence/milspec/windspeed_at_20ft_AGL-fps"] = (
                    t.low_altitude_wind_mps * M_TO_FT
                )

    def step(self) -> None:
        """Set each aircraft's wind and gusts for the coming FDM step (only when they vary
        with altitude or time; a steady wind stays as set)."""
        if not self.varying:
            return
        for aid, a in self.aircraft.items():
            self.step_aircraft(aid, a)

    def step_aircraft(self, aid: str, a: Aircraft) -> None:
        """:meth:`step` for one aircraft: each aircraft's air depends on it alone (its
        altitude, its time and the airspeed it met each gust at)."""
        if not self.varying:
            return
        fdm = a.fdm
        if self.spec.wind is not None and self.spec.wind.profile:
            w = wind_ned_mps(self.spec.wind, float(fdm["position/h-sl-ft"]) * FT_TO_M)
            fdm["atmosphere/wind-north-fps"] = w[0] * M_TO_FT
            fdm["atmosphere/wind-east-fps"] = w[1] * M_TO_FT
            fdm["atmosphere/wind-down-fps"] = w[2] * M_TO_FT
        if self.spec.gusts:
            g = self._gusts(aid, a)
            fdm["atmosphere/gust-north-fps"] = g[0] * M_TO_FT
            fdm["atmosphere/gust-east-fps"] = g[1] * M_TO_FT
            fdm["atmosphere/gust-down-fps"] = g[2] * M_TO_FT

    def _gusts(self, aid: str, a: Aircraft) -> np.ndarray:
        """The sum of the gusts at an aircraft now [m/s], NED, shape (3,)."""
        t = a.sim_time_s()
        total = np.zeros(3)
        for n, gust in enumerate(self.spec.gusts):
            if t < gust.start_s:
                continue
            key = (aid, n)
            if key not in self._gust_speed:
                self._gust_speed[key] = max(float(a.fdm["velocities/vt-fps"]) * FT_TO_M, 1.0)
            s = self._gust_speed[key] * (t - gust.start_s)
            total += gust.amplitude_mps * gust_factor(s, gust.length_m) * gust_direction_ned(gust)
        return total


def enter_wind(aircraft: Aircraft, wind_ned: np.ndarray) -> None:
    """Put a trimmed aircraft into a steady wind with its motion relative to the air kept.

    Parameters
    ----------
    aircraft : Aircraft
        Trimmed in calm air, at t = 0.
    wind_ned : numpy.ndarray
        The wind [m/s], NED, shape (3,) (its vertical part is ignored: JSBSim's initial
        condition takes a horizontal wind).
    """
    fdm = aircraft.fdm
    w_fps = np.asarray(wind_ned, dtype=float) * M_TO_FT
    vn, ve, vd = (fdm[f"velocities/v-{d}-fps"] for d in ("north", "east", "down"))
    theta, psi, phi = (fdm[f"attitude/{a}-rad"] for a in ("theta", "psi", "phi"))
    # The order matters to JSBSim's initial condition: ground velocity, then attitude, then
    # the wind, which keeps the ground velocity and recomputes the air-relative angles.
    fdm["ic/vn-fps"] = vn + w_fps[0]
    fdm["ic/ve-fps"] = ve + w_fps[1]
    fdm["ic/vd-fps"] = vd
    fdm["ic/theta-rad"] = theta
    fdm["ic/psi-true-rad"] = psi
    fdm["ic/phi-rad"] = phi
    fdm["ic/vw-mag-fps"] = math.hypot(w_fps[0], w_fps[1])
    # JSBSim's ic/vw-dir-deg is the direction the air moves towards.
    fdm["ic/vw-dir-deg"] = math.degrees(math.atan2(w_fps[1], w_fps[0])) % 360.0
    fdm.run_ic()
