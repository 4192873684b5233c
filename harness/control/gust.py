"""The gust part of the airspeed: the air mass's velocity split into a steady wind and gusts.

The speed loop (eq. 57) holds the airspeed with thrust. In turbulence the airspeed moves by
metres per second within seconds as the air mass does, faster than the engines can answer,
and the thesis's loop chases each gust to the throttle's stop. Here the air mass's velocity
w (ENU, as an aircraft's air data and inertial velocity give it: w = v − v_air) is low-passed
into the steady wind w̄, and the airspeed the aircraft would have in that steady air,
|v − w̄|, replaces the measured one in the speed error: the measured airspeed less the gust
part |v − w| − |v − w̄|; the drag of eq. (57) is taken at that airspeed and at the angle of
attack the steady air would give (the measured α less the gust's part, the difference of
the two air velocities' α in body axes), and the flight path of eq. (57)'s weight term is the
path through that air, sin γ = (ż − w̄_up)/V. In calm air or a steady wind both parts are 0: the
air counts as moving only while the mean square of |w − w̄| (low-passed with the same time
constant) exceeds (5 cm/s)², far above what a steady wind's ENU components drift by as the
aircraft's local vertical turns away from the origin's (10⁻⁶ m/s a tick) and far below any
gust.
"""

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class GustPart:
    """What the gusts add to the air data.

    Attributes
    ----------
    airspeed_mps : float
        |v − w| − |v − w̄| [m/s].
    alpha_rad : float
        α(v − w) − α(v − w̄), both in the body axes of the measured attitude [rad].
    moving : bool
        True while the air moves against its low-pass (the split is in force).
    steady_up_mps : float
        The low-passed air mass's vertical velocity w̄_up, up positive [m/s].
    """

    airspeed_mps: float
    alpha_rad: float
    moving: bool = True
    steady_up_mps: float = 0.0


CALM = GustPart(0.0, 0.0, False)
_MOVING_MS = 0.05**2  # [m²/s²] the mean square of |w − w̄| above which the air is moving


def _body_alpha(n: float, e: float, d: float, roll: float, pitch: float, yaw: float) -> float:
    """α of an air velocity given in NED [m/s], in the body axes of (φ, θ, ψ) [rad]."""
    sf, cf = math.sin(roll), math.cos(roll)
    st, ct = math.sin(pitch), math.cos(pitch)
    sy, cy = math.sin(yaw), math.cos(yaw)
    u = ct * cy * n + ct * sy * e - st * d
    w = (cf * st * cy + sf * sy) * n + (cf * st * sy - sf * cy) * e + cf * ct * d
    return math.atan2(w, u)


class GustEstimator:
    """Low-passes the air mass's velocity and gives the gusts' share of the airspeed.

    Parameters
    ----------
    tau_s : float
        Time constant of the first-order low-pass on the wind [s]; 0 gives no split (the
        gust part is always 0).
    """

    def __init__(self, tau_s: float) -> None:
        self.tau_s = tau_s
        self._steady: tuple[float, float, float] | None = None
        self._mean_square = 0.0

    def update(
        self,
        vel_enu_mps: np.ndarray,
        wind_enu_mps: np.ndarray | None,
        attitude_rad: tuple[float, float, float],
        dt_s: float,
    ) -> GustPart:
        """One control tick: the gusts' part of the airspeed and angle of attack.

        Parameters
        ----------
        vel_enu_mps : numpy.ndarray
            Ground velocity, ENU [m/s], shape (3,).
        wind_enu_mps : numpy.ndarray | None
            The air mass's velocity, ENU [m/s], shape (3,); None is calm air.
        attitude_rad : tuple[float, float, float]
            Roll, pitch and heading (φ, θ, ψ) [rad].
        dt_s : float
            Time since the previous tick [s].
        """
        if self.tau_s <= 0.0 or wind_enu_mps is None:
            return CALM
        we, wn, wu = wind_enu_mps.tolist()
        if self._steady is None:
            self._steady = (we, wn, wu)
            return CALM
        a = dt_s / (self.tau_s + dt_s)
        se, sn, su = self._steady
        se, sn, su = se + a * (we - se), sn + a * (wn - sn), su + a * (wu - su)
        self._steady = (se, sn, su)
        d2 = (we - se) ** 2 + (wn - sn) ** 2 + (wu - su) ** 2
        self._mean_square += a * (d2 - self._mean_square)
        if self._mean_square <= _MOVING_MS:
            return CALM
        ve, vn, vu = vel_enu_mps.tolist()
        gusty = math.sqrt((ve - we) ** 2 + (vn - wn) ** 2 + (vu - wu) ** 2)
        steady = math.sqrt((ve - se) ** 2 + (vn - sn) ** 2 + (vu - su) ** 2)
        roll, pitch, yaw = attitude_rad
        alpha = _body_alpha(vn - wn, ve - we, wu - vu, roll, pitch, yaw) - _body_alpha(
            vn - sn, ve - se, su - vu, roll, pitch, yaw
        )
        return GustPart(gusty - steady, alpha, True, su)
