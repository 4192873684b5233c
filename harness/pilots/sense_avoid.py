"""The sense-and-avoid pilot: plan → smooth → control, from the perception alone.

It flies the ownship. At each sense-and-avoid tick the run loop hands it the station's
perception (tracks and the conflict set, never intruder truth); its planner may answer with a
new plan, which the flatness smoother (``harness.smooth``, eqs. 29–37) turns into a heading
reference whose settling time is the smallest that keeps the heading-rate, roll and roll-rate
limits; the inner controller flies that reference every pilot tick.
"""

import math
from collections.abc import Callable, Mapping

import numpy as np

from harness.pilots.autopilot import G_MPS2, Autopilot
from harness.pilots.events import EventKind, PilotEvent, PilotTargets
from harness.plan.base import Perception, Phase, Plan, Planner
from harness.smooth.basis import Component, Shape
from harness.smooth.limits import HeadingLimits
from harness.smooth.reference import ScalarReference
from harness.world.aircraft import ControlCommand
from harness.world.limits import AircraftLimits
from harness.world.state import AircraftState

_PHASE_EVENT = {
    Phase.AVOID: EventKind.AVOID,
    Phase.RETURN: EventKind.RETURN,
    Phase.RESUME: EventKind.RESUME,
}


def heading_limits(
    limits: AircraftLimits, airspeed_mps: float, heading_rate_radps: float
) -> HeadingLimits:
    """The smoother's heading limits: the plan's heading rate (eq. 37) and the aircraft's
    roll and roll-rate limits (eqs. 75–78), at an airspeed [m/s]."""
    return HeadingLimits(
        airspeed_mps=max(airspeed_mps, 1.0),
        heading_rate_max_rps=heading_rate_radps,
        roll_max_rad=limits.roll_max_rad,
        roll_rate_max_rps=limits.roll_rate_max_rps,
    )


class SenseAvoidPilot:
    """Flies the ownship along the plans of a collision-avoidance planner.

    Parameters
    ----------
    aircraft_id : str
        The ownship's id.
    planner : Planner | None
        The planner (e.g. ``DggPlanner``); may be set after construction, when the planner
        needs the pilot's :meth:`predict_heading`.
    autopilot : Autopilot
        Inner loops: hold altitude and airspeed, track the smoothed heading.
    limits : AircraftLimits
        The aircraft's roll and roll-rate limits, used by the smoother.
    avoid : bool
        False flies the original plan whatever is perceived (the baseline run).
    """

    def __init__(
        self,
        aircraft_id: str,
        planner: Planner | None,
        autopilot: Autopilot,
        limits: AircraftLimits,
        avoid: bool = True,
    ) -> None:
        self.id = aircraft_id
        self.planner = planner
        self.autopilot = autopilot
        self.limits = limits
        self.avoid = avoid
        self.events: list[PilotEvent] = []
        self.plans: list[Plan] = []
        self._heading: ScalarReference | None = None
        self._airspeed_mps = autopilot.initial.airspeed_mps
        self._last_heading_rad = autopilot.initial.heading_rad

    def perceive(self, own: AircraftState, perception: Perception) -> None:
        """One sense-and-avoid tick: let the planner act on what the station perceived."""
        if not self.avoid or self.planner is None:
            return
        plan = self.planner.update(own, perception)
        if plan is None:
            return
        self.plans.append(plan)
        self._heading = self._smooth(plan, own)
        if plan.phase in _PHASE_EVENT:
            self.events.append(
                PilotEvent(
                    own.t_s, self.id, _PHASE_EVENT[plan.phase], len(self.plans) - 1, plan.note
                )
            )

    def _smooth(self, plan: Plan, own: AircraftState) -> ScalarReference:
        """The heading reference with one more step, to the plan's heading."""
        target = self._heading.target if self._heading is not None else self._last_heading_rad
        change = (plan.heading_rad - target + math.pi) % (2.0 * math.pi) - math.pi
        return self._with_step(own, change, plan.heading_rate_radps)

    def _with_step(
        self, own: AircraftState, change_rad: float, rate_radps: float
    ) -> ScalarReference:
        """The present heading reference plus a step of ``change_rad`` starting now.

        Steps superpose (eq. 29 is linear), so the reference stays continuous in value and
        rate when a new plan arrives mid-turn; the new step's settling time is the smallest
        that keeps the combined reference inside the heading-rate, roll and roll-rate limits
        from now on (eqs. 37, 75–78).
        """
        limits = heading_limits(self.limits, own.airspeed_mps, rate_radps)
        base = self._heading or ScalarReference(self._last_heading_rad, (), "heading_rad")
        ts = max(limits.step_settling(change_rad), 1e-3)
        candidate = base
        for _ in range(400):
            step = Component(Shape.STEP, own.t_s, change_rad, ts)
            candidate = ScalarReference(base.initial, (*base.components, step), base.name)
            t = np.arange(own.t_s, own.t_s + 3.0 * ts + 1.0, 0.1)
            if float(np.max(limits.ratios(candidate.eval(t)))) <= 1.0 - 1e-3:
                break
            ts *= 1.02
        return candidate

    def predict_course(
        self, own: AircraftState, change_rad: float, rate_radps: float
    ) -> Callable[[np.ndarray], np.ndarray]:
        """The course over ground [rad] the pilot would fly after a further heading change of
        ``change_rad`` from its present target (for the planner's lookahead).

        In a banked turn the velocity leaves the nose by the angle of attack tilted with the
        bank: with body velocity V(cos α, 0, sin α) rolled by φ, its sideways part is
        −V sin α sin φ, so the course is ψ* − α sin φ, with φ = atan(V ψ̇*/g) (eq. 75). The RCAM
        flies at α ≈ −5° at 150 m/s (its zero-lift angle is −11.5°): its course leads the
        heading into a 15° banked turn by about 1.4°.
        """
        ref = self._with_step(own, change_rad, rate_radps)
        v, alpha = max(own.airspeed_mps, 1.0), own.alpha_rad

        def course(t: np.ndarray) -> np.ndarray:
            s = ref.eval(t)
            bank = np.arctan(v * s.rate / G_MPS2)
            out: np.ndarray = s.value - alpha * np.sin(bank)
            return out

        return course

    def observe(self, events: list[PilotEvent]) -> None:
        """Other pilots' events do not change this pilot."""

    def update(self, own: AircraftState, traffic: Mapping[str, AircraftState]) -> ControlCommand:
        """The controls for this tick (``traffic``, the truth, is not read)."""
        del traffic
        if self._heading is not None:
            value, rate, _accel, _jerk = self._heading.at(own.t_s)
            self.autopilot.follow_heading(value, rate, self._heading.target)
        return self.autopilot.update(own)

    def targets(self) -> PilotTargets:
        """Targets and references of the inner loops."""
        ap = self.autopilot
        return PilotTargets(
            heading_target_rad=ap.heading.target,
            heading_ref_rad=ap.heading.value,
            altitude_target_m=ap.altitude.target,
            altitude_ref_m=ap.altitude.value,
            airspeed_target_mps=ap.airspeed.target,
            airspeed_ref_mps=ap.airspeed.value,
            heading_steady=self._heading is None or abs(ap.heading.rate) < 1e-6,
            altitude_steady=ap.altitude.settled,
            airspeed_steady=ap.airspeed.settled,
        )

    def reference(self) -> dict[str, float] | None:
        """The smoothed heading reference and the planner's phase."""
        ap = self.autopilot
        return {
            "heading_rad": ap.heading.value,
            "heading_rate_radps": ap.heading.rate,
            "phase_index": float(
                list(Phase).index(self.planner.phase if self.planner else Phase.CRUISE)
            ),
        }
