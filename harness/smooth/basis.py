"""Critically damped second-order responses: the building blocks of flat-output references.

The thesis defines every reference through the second-order model of eq. (29),
F̈* = −2ξω_n Ḟ* − ω_n² F* + ω_n² r(t), with ξ = 1 and ω_n ≈ 5.83 / t_s (eq. 31). The model is
linear, so its response to a schedule r(t) made of steps and slope changes is the sum of the
responses to each; both have closed forms, and so do their first three derivatives:

- a step of size Δ at t₀ (eqs. 30, 33–35, 49), with τ = t − t₀ ≥ 0:
  F = Δ[1 − (1 + ωτ)e^{−ωτ}], Ḟ = Δω²τe^{−ωτ}, F̈ = Δω²(1 − ωτ)e^{−ωτ},
  F⃛ = Δω³(ωτ − 2)e^{−ωτ};
- a slope change of s at t₀ (the response to the ramp s·τ):
  F = s[τ − 2/ω + (τ + 2/ω)e^{−ωτ}], Ḟ = s[1 − (1 + ωτ)e^{−ωτ}], F̈ = sω²τe^{−ωτ},
  F⃛ = sω²(1 − ωτ)e^{−ωτ}.

Typesetting corrections: eq. (49) prints 5.83³/t_s where the cube of ω_n, 5.83³/t_s³, belongs;
eq. (36) is the rate at t = t_s/5.83, not at t_s.
"""

import math
from dataclasses import dataclass
from enum import StrEnum
from functools import cached_property

import numpy as np
from numpy.typing import ArrayLike, NDArray

SETTLING_FACTOR = 5.83
"""ω_n·t_s of a critically damped second-order response, eq. (31) [-]."""

Array = NDArray[np.float64]


def natural_frequency(settling_s: float) -> float:
    """ω_n ≈ 5.83 / t_s, eq. (31).

    Parameters
    ----------
    settling_s : float
        Settling time t_s [s], > 0.

    Returns
    -------
    float
        Natural frequency ω_n [rad/s].
    """
    if not settling_s > 0.0:
        raise ValueError(f"settling time must be positive, got {settling_s!r} s")
    return SETTLING_FACTOR / settling_s


class Shape(StrEnum):
    """What a component adds to the reference's input r(t) of eq. (29)."""

    STEP = "step"
    """A jump of the input by ``size`` [unit]."""
    SLOPE = "slope"
    """A change of the input's slope by ``size`` [unit/s]."""


@dataclass(frozen=True)
class Component:
    """One step or slope change of the input, filtered by the critically damped model.

    Attributes
    ----------
    shape : Shape
        Step or slope change.
    t0_s : float
        When it starts [s].
    size : float
        Step size [unit] or slope change [unit/s].
    settling_s : float
        Settling time t_s of the filter for this component [s].
    """

    shape: Shape
    t0_s: float
    size: float
    settling_s: float

    @cached_property
    def omega_rps(self) -> float:
        """ω_n = 5.83 / t_s [rad/s] (computed once: references evaluate it every tick)."""
        return natural_frequency(self.settling_s)

    @property
    def end_s(self) -> float:
        """t₀ + t_s: a step has settled to 2 %, a slope change reached 98 % of its slope [s]."""
        return self.t0_s + self.settling_s

    def derivatives(self, t_s: ArrayLike) -> Array:
        """The component's value and first three time derivatives.

        Parameters
        ----------
        t_s : array_like
            Times [s], shape (N,) or scalar.

        Returns
        -------
        numpy.ndarray
            Shape (4, N): value [unit], rate [unit/s], acceleration [unit/s²], jerk [unit/s³];
            zero before ``t0_s``.
        """
        t = np.atleast_1d(np.asarray(t_s, dtype=float))
        w = self.omega_rps
        tau = np.maximum(t - self.t0_s, 0.0)
        e = np.exp(-w * tau)
        wt = w * tau
        out = np.empty((4, t.size))
        if self.shape is Shape.STEP:
            out[0] = 1.0 - (1.0 + wt) * e  # eq. (30)
            out[1] = w * w * tau * e  # eq. (34)
            out[2] = w * w * (1.0 - wt) * e  # eq. (35)
            out[3] = w**3 * (wt - 2.0) * e  # eq. (49), corrected
        else:
            out[0] = tau - 2.0 / w + (tau + 2.0 / w) * e
            out[1] = 1.0 - (1.0 + wt) * e
            out[2] = w * w * tau * e
            out[3] = w * w * (1.0 - wt) * e
        out *= self.size
        out[:, t < self.t0_s] = 0.0
        return out

    def at(self, t_s: float) -> tuple[float, float, float, float]:
        """:meth:`derivatives` at one time, without arrays (the controller's fast path)."""
        tau = t_s - self.t0_s
        if tau <= 0.0:
            return 0.0, 0.0, 0.0, 0.0
        w = self.omega_rps
        e = math.exp(-w * tau)
        wt = w * tau
        k = self.size
        if self.shape is Shape.STEP:
            return (
                k * (1.0 - (1.0 + wt) * e),
                k * w * w * tau * e,
                k * w * w * (1.0 - wt) * e,
                k * w**3 * (wt - 2.0) * e,
            )
        return (
            k * (tau - 2.0 / w + (tau + 2.0 / w) * e),
            k * (1.0 - (1.0 + wt) * e),
            k * w * w * tau * e,
            k * w * w * (1.0 - wt) * e,
        )

    def peak_rate(self) -> float:
        """Largest |rate| of this component alone: ω|Δ|/e (eq. 36) or |s| [unit/s]."""
        if self.shape is Shape.STEP:
            return self.omega_rps * abs(self.size) / math.e
        return abs(self.size)


def step_settling_for_rate(size: float, rate_max: float) -> float:
    """Smallest t_s that keeps a step's rate within ``rate_max``: eq. (37) / eq. (46).

    t_s ≥ 5.83|Δ| / (e·rate_max).

    Parameters
    ----------
    size : float
        Step size Δ [unit].
    rate_max : float
        Rate bound [unit/s], > 0.

    Returns
    -------
    float
        Settling time [s] (0 for a zero step).
    """
    return SETTLING_FACTOR * abs(size) / (math.e * rate_max)


def slope_settling_for_accel(slope_change: float, accel_max: float) -> float:
    """Smallest t_s that keeps the acceleration of a slope change (ω|s|/e) within a bound.

    Parameters
    ----------
    slope_change : float
        Change of the slope s [unit/s].
    accel_max : float
        Acceleration bound [unit/s²], > 0.
    """
    return SETTLING_FACTOR * abs(slope_change) / (math.e * accel_max)
