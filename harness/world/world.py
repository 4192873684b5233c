"""The world: every aircraft of a scenario, one FDM each, in the scenario's weather, stepped
in lock step."""

import math
from dataclasses import dataclass

from harness.scenario.model import Scenario
from harness.scenario.position import EnuPosition
from harness.world.aircraft import Aircraft, InitialCondition
from harness.world.atmosphere import Weather
from harness.world.frames import EnuFrame
from harness.world.mismatch import flown_model
from harness.world.models import resolve_model
from harness.world.runway import Runway, runways_of, terrain_elevation_m
from harness.world.state import AircraftState


@dataclass(frozen=True)
class WorldClock:
    """The FDM time base.

    Attributes
    ----------
    fdm_hz : float
        FDM rate [Hz].
    dt_s : float
        FDM time step [s].
    """

    fdm_hz: float

    @property
    def dt_s(self) -> float:
        """FDM time step [s]."""
        return 1.0 / self.fdm_hz

    def every(self, rate_hz: float) -> int:
        """FDM steps between two ticks of a loop running at ``rate_hz`` (at least 1)."""
        return max(1, round(self.fdm_hz / rate_hz))


class World:
    """All aircraft of a scenario in one ENU frame, over flat terrain at the runways' elevation
    (sea level without runways).

    Parameters
    ----------
    scenario : Scenario
        The validated scenario.

    Raises
    ------
    ModelError
        When an aircraft's model is unknown.
    TrimError
        When an aircraft cannot be trimmed at its initial condition.
    """

    def __init__(self, scenario: Scenario) -> None:
        o = scenario.origin
        self.frame = EnuFrame(o.lat_deg, o.lon_deg, o.alt_m)
        self.clock = WorldClock(scenario.rates.fdm_hz)
        self.aircraft: dict[str, Aircraft] = {}
        self.runways: list[Runway] = runways_of(scenario.runways, self.frame)
        terrain_m = terrain_elevation_m(scenario.runways)
        for spec in scenario.aircraft:
            pos = spec.initial.position
            if isinstance(pos, EnuPosition):
                lat, lon, alt = self.frame.to_geodetic(pos.enu_m)
            else:
                lat, lon, alt = pos.lat_deg, pos.lon_deg, pos.alt_msl_m
            ic = InitialCondition(
                lat_deg=lat,
                lon_deg=lon,
                alt_msl_m=alt,
                heading_rad=math.radians(spec.initial.heading_deg),
                airspeed_mps=spec.initial.airspeed_mps,
                flight_path_rad=math.radians(spec.initial.flight_path_deg),
                terrain_elevation_m=terrain_m,
            )
            # With a mismatch: section JSBSim flies a perturbed copy of the model.
            with flown_model(resolve_model(spec.model), spec.mismatch) as location:
                self.aircraft[spec.id] = Aircraft(
                    spec.id, location, self.clock.dt_s, self.frame, ic
                )
        # Trimmed in calm air, then put into the scenario's weather.
        self.weather = (
            None
            if scenario.atmosphere.calm
            else Weather(scenario.atmosphere, self.aircraft, scenario.seed)
        )

    def step(self) -> None:
        """Advance every aircraft by one FDM step (in the weather of that step)."""
        if self.weather is not None:
            self.weather.step()
        for a in self.aircraft.values():
            a.fdm.run()

    def step_many(self, n: int) -> None:
        """Advance every aircraft by ``n`` FDM steps: the same as ``n`` calls of
        :meth:`step`, each aircraft's steps one after another.

        Between two ticks of the loop nothing reads or sets an aircraft, and each flies in
        its own air (:meth:`Weather.step_aircraft`), so the order of the aircraft's steps
        changes nothing they compute; flown one aircraft at a time, its flight model's data
        stays in the processor's caches from one step to the next instead of being evicted
        by the others'.
        """
        if n == 1:
            self.step()
            return
        weather = self.weather if self.weather is not None and self.weather.varying else None
        for aid, a in self.aircraft.items():
            run = a.fdm.run
            if weather is None:
                for _ in range(n):
                    run()
            else:
                for _ in range(n):
                    weather.step_aircraft(aid, a)
                    run()

    def states(self) -> dict[str, AircraftState]:
        """The true state of every aircraft now, by id."""
        return {i: a.state() for i, a in self.aircraft.items()}
