"""What the energy controller measures: the true state, with optional white noise on the
angles and velocities (chapter 5: 0.01 rad, 1.5 m/s) from the pilot's own random stream, an
optional low-pass on the air data, and the gusts' part of the air data
(:mod:`harness.control.gust`)."""

import numpy as np

from harness.control.energy_step import MeasuredValues
from harness.control.gust import GustEstimator
from harness.control.measure import Measurement, plain_rates
from harness.control.model import air_density_kgm3
from harness.scenario.energy import NoiseSpec
from harness.world.state import AircraftState


class ControllerSensors:
    """Builds each control tick's :class:`~harness.control.measure.Measurement`.

    Parameters
    ----------
    noise : NoiseSpec
        The scenario's measurement noise.
    rng : numpy.random.Generator
        The pilot's random stream (the noise draws).
    gust_tau_s : float
        The gust split's time constant (``EnergyGains.speed_gust_tau_s``) [s].
    """

    def __init__(self, noise: NoiseSpec, rng: np.random.Generator, gust_tau_s: float) -> None:
        self.noise = noise
        self._rng = rng
        self._gusts = GustEstimator(gust_tau_s)
        self._filtered: tuple[float, float, float, float] | None = None

    def measure(self, s: AircraftState, dt_s: float) -> Measurement:
        """What the controller sees of ``s`` this control tick (``dt_s`` [s] since the last)."""
        (airspeed, alpha, beta, roll, pitch, heading, _p, _q, _r, altitude, climb, density,
         gust_airspeed, gust_alpha, moving, steady_up) = self.measure_values(s, dt_s)  # fmt: skip
        return Measurement(
            t_s=s.t_s,
            airspeed_mps=airspeed,
            alpha_rad=alpha,
            beta_rad=beta,
            roll_rad=roll,
            pitch_rad=pitch,
            heading_rad=heading,
            rates_radps=s.rates_radps,
            altitude_m=altitude,
            climb_rate_mps=climb,
            density_kgm3=density,
            gust_airspeed_mps=gust_airspeed,
            gust_alpha_rad=gust_alpha,
            air_moving=moving != 0.0,
            steady_up_mps=steady_up,
        )

    def measure_values(self, s: AircraftState, dt_s: float) -> MeasuredValues:
        """:meth:`measure`'s values in the compiled step's order (``MeasuredValues``), without
        the :class:`Measurement` (one draw of the noise and one gust update, as it)."""
        n = self.noise
        gust = self._gusts.update(
            s.vel_enu_mps, s.wind_enu_mps, (s.roll_rad, s.pitch_rad, s.heading_rad), dt_s
        )
        airspeed, climb, alpha, beta = (
            s.airspeed_mps, s.vertical_speed_mps, s.alpha_rad, s.beta_rad
        )  # fmt: skip
        roll, pitch, heading = s.roll_rad, s.pitch_rad, s.heading_rad
        if n.enabled:
            ang, vel = n.angle_sigma_rad, n.velocity_sigma_mps
            draw = self._rng.normal(0.0, 1.0, 7).tolist()
            air = (airspeed + vel * draw[5], climb + vel * draw[6],
                   alpha + ang * draw[0], beta + ang * draw[1])  # fmt: skip
            if n.filter_tau_s > 0.0:
                # First-order low-pass on the air data (airspeed, climb rate, α, β) only; the
                # attitude the inner loops feed back stays unfiltered.
                prev = self._filtered or air
                a = dt_s / (n.filter_tau_s + dt_s)
                air = tuple(f + a * (x - f) for f, x in zip(prev, air, strict=True))
                self._filtered = air
            airspeed, climb, alpha, beta = air
            roll, pitch, heading = (
                roll + ang * draw[2],
                pitch + ang * draw[3],
                heading + ang * draw[4],
            )
        p, q, r = plain_rates(s.rates_radps)
        return (
            airspeed, alpha, beta, roll, pitch, heading, p, q, r, s.alt_msl_m, climb,
            air_density_kgm3(s), gust.airspeed_mps, gust.alpha_rad,
            1.0 if gust.moving else 0.0, gust.steady_up_mps,
        )  # fmt: skip
