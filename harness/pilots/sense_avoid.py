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

from harness.metrics.avoidance import AvoidanceSummary, degrees_or_none
from harness.metrics.control import ControlSummary
from harness.pilots.autopilot import G_MPS2
from harness.pilots.events import EventKind, PilotEvent, PilotTargets
from harness.pilots.inner import InnerLoop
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
    inner : InnerLoop
        Inner loops: hold altitude and airspeed, fly the smoothed heading.
    initial : AircraftState
        The ownship's state at the start.
    limits : AircraftLimits
        The aircraft's roll and roll-rate limits, used by the smoother.
    avoid : bool
        False flies the original plan whatever is perceived (the baseline run).
    """

    def __init__(
        self,
        aircraft_id: str,
        planner: Planner | None,
        inner: InnerLoop,
        initial: AircraftState,
        limits: AircraftLimits,
        avoid: bool = True,
    ) -> None:
        self.id = aircraft_id
        self.planner = planner
        self.inner = inner
        self.initial = initial
        self.limits = limits
        self.avoid = avoid
        self.events: list[PilotEvent] = []
        self.plans: list[Plan] = []
        self._heading: ScalarReference | None = None
        self._last_heading_rad = initial.heading_rad

    def perceive(self, own: AircraftState, perception: Perception) -> None:
        """One sense-and-avoid tick: let the planner act on what the station perceived."""
        if not self.avoid or self.planner is None:
            return
        plan = self.planner.update(own, perception)
        if plan is None:
            return
        self.plans.append(plan)
        self._heading = self._smooth(plan, own)
        self.inner.set_heading(self._heading)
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

    def avoidance_summary(self) -> AvoidanceSummary:
        """When each phase began, the first turn and the largest ψ* (from the plans)."""
        start = {p.phase: p.t_s for p in reversed(self.plans)}
        first = None
        if self.plans:
            h0 = self.initial.heading_rad
            first = math.degrees(
                (self.plans[0].heading_rad - h0 + math.pi) % (2 * math.pi) - math.pi
            )
        planner = self.planner
        psi_star = getattr(planner, "psi_star_rad", None) if self.plans else None
        rho = getattr(planner, "rho", None) if self.plans else None
        return AvoidanceSummary(
            aircraft=self.id,
            planner=type(planner).__name__ if planner is not None else "none",
            plans=len(self.plans),
            t_avoid_s=start.get(Phase.AVOID),
            t_return_s=start.get(Phase.RETURN),
            t_resume_s=start.get(Phase.RESUME),
            first_turn_deg=first,
            psi_star_deg=degrees_or_none(psi_star),
            rho=rho,
        )

    def control_summary(self) -> ControlSummary | None:
        """The inner loop's flight-control statistics (the energy controller keeps them)."""
        return self.inner.control_summary()

    def observe(self, events: list[PilotEvent]) -> None:
        """Other pilots' events do not change this pilot."""

    def update(self, own: AircraftState, traffic: Mapping[str, AircraftState]) -> ControlCommand:
        """The controls for this tick (``traffic``, the truth, is not read)."""
        del traffic
        return self.inner.fly(own)

    def targets(self) -> PilotTargets:
        """Targets and references of the inner loops."""
        return self.inner.targets()

    def reference(self) -> dict[str, float] | None:
        """The inner loop's reference and the planner's phase."""
        phase = self.planner.phase if self.planner is not None else Phase.CRUISE
        return {**self.inner.reference(), "phase_index": float(list(Phase).index(phase))}
