"""What the controller sees of its aircraft: a measurement, and the Euler rates it implies."""

import math
from dataclasses import dataclass, field

import numpy as np

from harness.control.model import FlightCondition, Vec, Vec3
from harness.values import fast_init


def plain_rates(rates_radps: Vec | Vec3) -> Vec3:
    """Body rates [p, q, r] [rad/s] as plain floats (``tolist`` for an array: faster than a
    ``float`` per element, and float arithmetic is faster than numpy scalars')."""
    if isinstance(rates_radps, np.ndarray):
        p, q, r = rates_radps.tolist()
        return p, q, r
    return float(rates_radps[0]), float(rates_radps[1]), float(rates_radps[2])


@fast_init
@dataclass(frozen=True)
class Measurement:
    """The controller's (possibly noisy) view of the aircraft (SI, body rates).

    Attributes
    ----------
    t_s : float
        Time [s].
    airspeed_mps : float
        True airspeed V [m/s].
    alpha_rad, beta_rad : float
        Angle of attack and sideslip [rad].
    roll_rad, pitch_rad, heading_rad : float
        Euler angles φ, θ, ψ [rad].
    rates_radps : numpy.ndarray or tuple[float, float, float]
        Body rates [p, q, r] [rad/s], shape (3,).
    altitude_m : float
        Altitude above mean sea level [m].
    climb_rate_mps : float
        Vertical speed, up positive (ż of eqs. 61–62) [m/s].
    density_kgm3 : float
        Air density [kg/m³].
    gust_airspeed_mps, gust_alpha_rad : float
        The part of the airspeed and of α the gusts make (``harness.control.gust``,
        ``speed_gust_tau_s`` of :class:`~harness.control.gains.EnergyGains`); 0 in calm air
        or a steady wind [m/s, rad].
    air_moving : bool
        True while the gust split is in force (the air moves against its low-pass).
    steady_up_mps : float
        The low-passed air mass's vertical velocity while the split is in force, up
        positive; 0 otherwise [m/s].
    """

    t_s: float
    airspeed_mps: float
    alpha_rad: float
    beta_rad: float
    roll_rad: float
    pitch_rad: float
    heading_rad: float
    rates_radps: Vec | Vec3
    altitude_m: float
    climb_rate_mps: float
    density_kgm3: float
    gust_airspeed_mps: float = 0.0
    gust_alpha_rad: float = 0.0
    air_moving: bool = False
    steady_up_mps: float = 0.0
    _body_rates: Vec3 = field(init=False, repr=False, compare=False)
    _euler_rates: Vec3 = field(init=False, repr=False, compare=False)
    _condition: FlightCondition = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        # Every control tick needs the rates, the Euler rates and the condition, several
        # times: computed once here (frozen, hence object.__setattr__).
        p, q, r = plain_rates(self.rates_radps)
        sp, cp = math.sin(self.roll_rad), math.cos(self.roll_rad)
        ct = max(math.cos(self.pitch_rad), 1e-3)
        tt = math.tan(self.pitch_rad)
        roll_rate = p + (q * sp + r * cp) * tt
        pitch_rate = q * cp - r * sp
        heading_rate = (q * sp + r * cp) / ct
        rates = (p, q, r)
        cond = FlightCondition(
            self.airspeed_mps, self.alpha_rad, self.beta_rad, rates, self.density_kgm3
        )
        object.__setattr__(self, "_body_rates", rates)
        object.__setattr__(self, "_euler_rates", (roll_rate, pitch_rate, heading_rate))
        object.__setattr__(self, "_condition", cond)

    def body_rates(self) -> Vec3:
        """p, q, r as plain floats [rad/s] (computed once per measurement)."""
        return self._body_rates

    def euler_rates(self) -> Vec3:
        """φ̇, θ̇, ψ̇ from the body rates [rad/s] (the kinematics behind eqs. 3–4; computed
        once per measurement)."""
        return self._euler_rates

    @property
    def gamma_rad(self) -> float:
        """Flight-path angle γ = asin(ż/V) [rad]."""
        return math.asin(max(-1.0, min(1.0, self.climb_rate_mps / self.airspeed_mps)))

    @property
    def steady_air_sin_gamma(self) -> float:
        """sin γ of the path through the low-passed air mass, (ż − w̄_up)/V; sin γ in calm
        air or a steady wind (where w̄_up is 0 and the thesis's γ = asin(ż/V) is kept)."""
        if not self.air_moving:
            return math.sin(self.gamma_rad)
        return max(-1.0, min(1.0, (self.climb_rate_mps - self.steady_up_mps) / self.airspeed_mps))

    def condition(self) -> FlightCondition:
        """The aerodynamic state for the model terms (built once per measurement)."""
        return self._condition
