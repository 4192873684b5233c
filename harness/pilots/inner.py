"""Inner loops a sense-and-avoid pilot flies its smoothed references with.

``AutopilotLoop`` uses the cascaded autopilot (any JSBSim aircraft); ``EnergyLoop`` the
energy-based controller of chapters 5.2 and 6.2 (aircraft with a model description: the
RCAM, the Aerosonde). Both hold the initial heading, altitude and airspeed until the plan
follower hands them a new heading or altitude reference or a new airspeed.
"""

from typing import Protocol

from harness.metrics.control import ControlSummary
from harness.pilots.autopilot import Autopilot
from harness.pilots.energy import EnergyPilot
from harness.pilots.events import PilotEvent, PilotTargets
from harness.pilots.path_tracker import PathGuidance
from harness.smooth.limits import PitchLimits
from harness.smooth.reference import ScalarReference
from harness.smooth.schedule import AltitudeLimits
from harness.smooth.superpose import profile_components, truncated
from harness.world.aircraft import ControlCommand
from harness.world.limits import AircraftLimits
from harness.world.state import AircraftState

_AIRSPEED_ACCEL_MPS2 = 0.5  # [m/s²] how fast a planned airspeed change is flown


class InnerLoop(Protocol):
    """Flies heading and altitude references and an airspeed.

    Attributes
    ----------
    events : list[PilotEvent]
        What the controller reported (an approach's phases); the sense-and-avoid pilot logs
        them with its own.
    """

    events: list[PilotEvent]

    def set_heading(self, heading: ScalarReference) -> None:
        """Fly this heading reference ψ*(t) [rad] from now on."""
        ...

    def set_altitude(self, altitude: ScalarReference) -> None:
        """Fly this altitude reference h*(t) MSL [m] from now on."""
        ...

    def altitude_reference(self) -> ScalarReference:
        """The altitude reference flown now [m]."""
        ...

    def altitude_limits(self, own: AircraftState) -> AltitudeLimits:
        """What a new altitude reference must keep (flight path, pitch rate, elevator)."""
        ...

    def set_airspeed(self, airspeed_mps: float, t_s: float) -> None:
        """Change to this airspeed [m/s] from ``t_s`` [s] on."""
        ...

    def set_path_guidance(self, tracker: PathGuidance | None, t_s: float) -> None:
        """Fly the references through a path tracker from ``t_s`` [s] on (None: no more;
        the references continue from the last guided ones)."""
        ...

    def heading_reference(self) -> ScalarReference | None:
        """The heading reference flown now [rad], None while an approach guides it."""
        ...

    def go_around(self, t_s: float, reason: str) -> bool:
        """Abandon the approach being flown; False when none is."""
        ...

    def release(self, t_s: float) -> bool:
        """Stop an approach's guidance and hold the present heading, altitude and airspeed
        from now on (a planner's plan takes over); False when none was guiding."""
        ...

    def rejoin(self, t_s: float) -> bool:
        """Fly the landing references again after a plan (the approach guidance released, or
        the scenario's schedules); False when there is nothing to rejoin."""
        ...

    def fly(self, own: AircraftState) -> ControlCommand:
        """The controls for this tick."""
        ...

    def targets(self) -> PilotTargets:
        """Targets and references now."""
        ...

    def reference(self) -> dict[str, float]:
        """The full reference now (SI keys), for the log."""
        ...

    def control_summary(self) -> ControlSummary | None:
        """Flight-control statistics, if the loop keeps them."""
        ...

    def roll_rate_margin_rps(self) -> float:
        """The roll rate a turn must leave below the limit for the disturbances the loop
        has measured [rad/s] (0: none measured)."""
        ...


class AutopilotLoop:
    """The cascaded autopilot tracking the reference's ψ* and ψ̇* (coordinated-turn
    feed-forward) — for aircraft without a model description.

    Parameters
    ----------
    autopilot : Autopilot
        The autopilot, built at the aircraft's trim.
    """

    def __init__(self, autopilot: Autopilot, limits: AircraftLimits) -> None:
        self.events: list[PilotEvent] = []
        self.autopilot = autopilot
        self.limits = limits
        self._heading: ScalarReference | None = None
        self._altitude: ScalarReference | None = None

    def set_heading(self, heading: ScalarReference) -> None:
        """Fly this heading reference from now on."""
        self._heading = heading

    def set_altitude(self, altitude: ScalarReference) -> None:
        """Fly this altitude reference from now on."""
        self._altitude = altitude

    def altitude_reference(self) -> ScalarReference:
        """The altitude reference flown now (the initial altitude until one is set)."""
        if self._altitude is None:
            return ScalarReference(self.autopilot.initial.alt_msl_m, (), "altitude_m")
        return self._altitude

    def altitude_limits(self, own: AircraftState) -> AltitudeLimits:
        """The autopilot's flight-path limit and the aircraft's pitch-rate limit."""
        gamma = self.autopilot.gains.gamma_max_rad
        pitch = PitchLimits(self.limits.pitch_rate_max_rps)
        return AltitudeLimits(max(own.airspeed_mps, 1.0), -gamma, gamma, pitch)

    def set_airspeed(self, airspeed_mps: float, t_s: float) -> None:
        """Change airspeed at the planned acceleration."""
        self.autopilot.set_airspeed(airspeed_mps, _AIRSPEED_ACCEL_MPS2)

    def set_path_guidance(self, tracker: PathGuidance | None, t_s: float) -> None:
        """The autopilot holds heading targets: it cannot track a timed path."""
        if tracker is not None:
            raise ValueError("a tracked path needs the energy controller (controller: energy)")

    def heading_reference(self) -> ScalarReference | None:
        """The heading reference set, None before one is."""
        return self._heading

    def go_around(self, t_s: float, reason: str) -> bool:
        """The autopilot flies no approach."""
        return False

    def release(self, t_s: float) -> bool:
        """The autopilot flies no approach."""
        return False

    def rejoin(self, t_s: float) -> bool:
        """The autopilot has no landing references to rejoin."""
        return False

    def fly(self, own: AircraftState) -> ControlCommand:
        """Advance the references and the autopilot."""
        if self._heading is not None:
            value, rate, _accel, _jerk = self._heading.at(own.t_s)
            self.autopilot.follow_heading(value, rate, self._heading.target)
        if self._altitude is not None:
            value, rate, _accel, _jerk = self._altitude.at(own.t_s)
            self.autopilot.follow_altitude(value, rate, self._altitude.target)
        return self.autopilot.update(own)

    def targets(self) -> PilotTargets:
        """The autopilot's targets and references."""
        ap = self.autopilot
        return ap.targets(heading_steady=self._heading is None or abs(ap.heading.rate) < 1e-6)

    def control_summary(self) -> None:
        """The autopilot keeps no flight-control statistics."""
        return None

    def roll_rate_margin_rps(self) -> float:
        """The autopilot measures no disturbance: no margin."""
        return 0.0

    def reference(self) -> dict[str, float]:
        """ψ* and ψ̇*."""
        ap = self.autopilot
        return {"heading_rad": ap.heading.value, "heading_rate_radps": ap.heading.rate}


class EnergyLoop:
    """The energy-based controller (pitch, energy and altitude loops, lateral roll/heading
    loop, eqs. 52–62 and 79–80) flying the reference.

    Parameters
    ----------
    pilot : EnergyPilot
        An energy pilot holding its initial altitude, airspeed and heading.
    """

    def __init__(self, pilot: EnergyPilot) -> None:
        self.pilot = pilot
        self.events = pilot.events  # the approach guidance reports into this list

    def set_heading(self, heading: ScalarReference) -> None:
        """Fly this heading reference from now on."""
        self.pilot.replace_heading(heading)

    def set_altitude(self, altitude: ScalarReference) -> None:
        """Fly this altitude reference from now on."""
        self.pilot.replace_altitude(altitude)

    def altitude_reference(self) -> ScalarReference:
        """The controller's altitude reference."""
        return self.pilot.altitude_reference()

    def altitude_limits(self, own: AircraftState) -> AltitudeLimits:
        """The controller's flight-path, pitch-rate and elevator limits."""
        return self.pilot.altitude_limits(own)

    def set_airspeed(self, airspeed_mps: float, t_s: float) -> None:
        """A ramp to the new airspeed at the planned acceleration, smoothed (eq. 29)."""
        base = truncated(self.pilot.flight.airspeed, t_s)
        v0 = base.schedule(t_s)
        dt = max(abs(airspeed_mps - v0) / _AIRSPEED_ACCEL_MPS2, 1e-3)
        ramp = profile_components(base, ((t_s, v0), (t_s + dt, airspeed_mps)), t_s, 2.0)
        self.pilot.replace_airspeed(
            ScalarReference(base.initial, (*base.components, *ramp), base.name)
        )

    def set_path_guidance(self, tracker: PathGuidance | None, t_s: float) -> None:
        """Fly the references through a path tracker from ``t_s`` [s] on; None ends it: the
        heading continues from the last guided one and the airspeed ramps from the last
        guided one back to the airspeed reference's target."""
        if tracker is None and self.pilot.path_guidance is not None:
            target = self.pilot.flight.airspeed.target
            self.pilot.set_path_guidance(None, t_s)
            self.set_airspeed(target, t_s)
            return
        self.pilot.set_path_guidance(tracker, t_s)

    def heading_reference(self) -> ScalarReference | None:
        """The controller's heading reference, None while an approach guides it."""
        return None if self.pilot.guidance is not None else self.pilot.flight.heading

    def go_around(self, t_s: float, reason: str) -> bool:
        """The approach guidance's go-around (also after a plan took over from it)."""
        return self.pilot.go_around(t_s, reason)

    def release(self, t_s: float) -> bool:
        """Hold what the approach guidance (or a pitch schedule) flies now, as references."""
        return self.pilot.release_guidance(t_s)

    def rejoin(self, t_s: float) -> bool:
        """Fly the landing references again (approach guidance or schedules)."""
        return self.pilot.rejoin(t_s)

    def fly(self, own: AircraftState) -> ControlCommand:
        """The controller's command for this tick."""
        return self.pilot.update(own)

    def targets(self) -> PilotTargets:
        """The controller's targets and references."""
        return self.pilot.targets()

    def control_summary(self) -> ControlSummary:
        """The energy controller's statistics (actuators, envelope, tracking)."""
        return self.pilot.control_summary()

    def roll_rate_margin_rps(self) -> float:
        """The roll rate the measured disturbances take from a turn [rad/s]."""
        return self.pilot.roll_rate_margin_rps()

    def reference(self) -> dict[str, float]:
        """The controller's full reference."""
        return self.pilot.reference() or {}
