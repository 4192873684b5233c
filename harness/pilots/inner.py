"""Inner loops a sense-and-avoid pilot can fly its smoothed heading reference with.

``AutopilotLoop`` uses the cascaded autopilot (any JSBSim aircraft); ``EnergyLoop`` the
energy-based controller of chapters 5.2 and 6.2 (aircraft with a model description: the
RCAM, the Aerosonde). Both hold the initial altitude and airspeed.
"""

from typing import Protocol

from harness.metrics.control import ControlSummary
from harness.pilots.autopilot import Autopilot
from harness.pilots.energy import EnergyPilot
from harness.pilots.events import PilotTargets
from harness.smooth.reference import ScalarReference
from harness.world.aircraft import ControlCommand
from harness.world.state import AircraftState


class InnerLoop(Protocol):
    """Flies a heading reference and holds altitude and airspeed."""

    def set_heading(self, heading: ScalarReference) -> None:
        """Fly this heading reference ψ*(t) [rad] from now on."""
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


class AutopilotLoop:
    """The cascaded autopilot tracking the reference's ψ* and ψ̇* (coordinated-turn
    feed-forward) — for aircraft without a model description.

    Parameters
    ----------
    autopilot : Autopilot
        The autopilot, built at the aircraft's trim.
    """

    def __init__(self, autopilot: Autopilot) -> None:
        self.autopilot = autopilot
        self._heading: ScalarReference | None = None

    def set_heading(self, heading: ScalarReference) -> None:
        """Fly this heading reference from now on."""
        self._heading = heading

    def fly(self, own: AircraftState) -> ControlCommand:
        """Advance the reference and the autopilot."""
        if self._heading is not None:
            value, rate, _accel, _jerk = self._heading.at(own.t_s)
            self.autopilot.follow_heading(value, rate, self._heading.target)
        return self.autopilot.update(own)

    def targets(self) -> PilotTargets:
        """The autopilot's targets and references."""
        ap = self.autopilot
        return ap.targets(heading_steady=self._heading is None or abs(ap.heading.rate) < 1e-6)

    def control_summary(self) -> None:
        """The autopilot keeps no flight-control statistics."""
        return None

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

    def set_heading(self, heading: ScalarReference) -> None:
        """Fly this heading reference from now on."""
        self.pilot.replace_heading(heading)

    def fly(self, own: AircraftState) -> ControlCommand:
        """The controller's command for this tick."""
        return self.pilot.update(own, {})

    def targets(self) -> PilotTargets:
        """The controller's targets and references."""
        return self.pilot.targets()

    def control_summary(self) -> ControlSummary:
        """The energy controller's statistics (actuators, envelope, tracking)."""
        return self.pilot.control_summary()

    def reference(self) -> dict[str, float]:
        """The controller's full reference."""
        return self.pilot.reference() or {}
