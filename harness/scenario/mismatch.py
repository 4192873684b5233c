"""The per-aircraft ``mismatch:`` section: scale factors that make the plant JSBSim flies
differ from the nominal model (the energy controller keeps the nominal one)."""

from typing import Annotated

from pydantic import Field

from harness.scenario.base import StrictModel as _Strict

Scale = Annotated[float, Field(gt=0.0, le=5.0)]


class MismatchSpec(_Strict):
    """Multipliers [-] on the flown model; 1 leaves a term as it is.

    Attributes
    ----------
    lift, drag : float
        The lift (``LIFT`` or stability ``Z`` axis) and drag (``DRAG`` or ``X``) forces.
    side_force, rolling_moment, pitching_moment, yawing_moment : float
        The other aerodynamic axes (``SIDE``/``Y``, ``ROLL``, ``PITCH``, ``YAW``).
    control : float
        Every linear term in a control-surface position (the control derivatives).
    mass, inertia : float
        Empty weight and point masses; every moment and product of inertia.
    """

    lift: Scale = 1.0
    drag: Scale = 1.0
    side_force: Scale = 1.0
    rolling_moment: Scale = 1.0
    pitching_moment: Scale = 1.0
    yawing_moment: Scale = 1.0
    control: Scale = 1.0
    mass: Scale = 1.0
    inertia: Scale = 1.0

    @property
    def nominal(self) -> bool:
        """Every factor is 1."""
        return all(v == 1.0 for v in self.model_dump().values())
