"""Smooth references: a target approached with a bounded rate and a bounded acceleration."""

import math
from dataclasses import dataclass

from harness.geometry import wrap_pi


@dataclass
class RampedReference:
    """A scalar reference that moves toward its target time-optimally.

    The reference's rate is bounded by ``rate_max`` and its acceleration by ``accel_max``,
    so the commanded change starts and ends smoothly and never overshoots the target.

    Attributes
    ----------
    value : float
        Current reference [unit].
    rate : float
        Current reference rate [unit/s].
    target : float
        Target the reference moves to [unit].
    rate_max : float
        Rate bound [unit/s], > 0.
    accel_max : float
        Acceleration bound [unit/s²], > 0.
    angular : bool
        When true, values are angles [rad] and the error is wrapped to [−π, π).
    direction : int
        For angular references: +1 forces increasing, −1 decreasing, 0 the shortest way.
    """

    value: float
    target: float
    rate_max: float
    accel_max: float
    rate: float = 0.0
    angular: bool = False
    direction: int = 0

    def remaining(self) -> float:
        """Signed distance from the reference to its target [unit]."""
        err = self.target - self.value
        if not self.angular:
            return err
        err = wrap_pi(err)
        if self.direction > 0 and err < -1e-9:
            err += 2.0 * math.pi
        elif self.direction < 0 and err > 1e-9:
            err -= 2.0 * math.pi
        return err

    @property
    def settled(self) -> bool:
        """True when the reference sits on its target at rest."""
        return self.rate == 0.0 and abs(self.remaining()) < 1e-12

    def advance(self, dt_s: float) -> None:
        """Move the reference by one time step [s]."""
        rem = self.remaining()
        if abs(rem) < 1e-12 and abs(self.rate) < 1e-12:
            self.value, self.rate = self.target, 0.0
            self.direction = 0
            return
        # Largest rate from which the reference can still stop on the target.
        stop_rate = math.sqrt(2.0 * self.accel_max * abs(rem))
        desired = math.copysign(min(self.rate_max, stop_rate, abs(rem) / dt_s), rem)
        dv = desired - self.rate
        max_dv = self.accel_max * dt_s
        self.rate += max(-max_dv, min(max_dv, dv))
        step = self.rate * dt_s
        if abs(step) >= abs(rem) and (
            step == 0.0 or math.copysign(1.0, step) == math.copysign(1.0, rem)
        ):
            self.value, self.rate = self.target, 0.0
            self.direction = 0
        else:
            self.value += step
        if self.angular:
            self.value %= 2.0 * math.pi
        if self.rate == 0.0 and abs(self.remaining()) < 1e-12:
            self.value = self.target  # at rest within rounding of the target: on it
