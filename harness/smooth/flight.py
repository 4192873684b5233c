"""A whole flight's reference: heading, coordinated roll, pitch or altitude, airspeed, position."""

import math
from dataclasses import dataclass, fields

import numpy as np
from numpy.typing import ArrayLike

from harness.smooth.basis import Array
from harness.smooth.reference import COMPILED, ScalarReference
from harness.units import G_MPS2
from harness.values import compiled_layout, fast_init


@fast_init
@dataclass(frozen=True)
class FlightSample:
    """The reference at one instant (SI). NaN for an axis the reference does not drive.

    Attributes
    ----------
    t_s : float
        Time [s].
    heading_rad, heading_rate_radps, heading_accel_radps2 : float
        ψ* (unwrapped) and its derivatives.
    roll_rad, roll_rate_radps, roll_accel_radps2 : float
        φ* = atan(V ψ̇*/g) of the coordinated turn (eq. 75) and its derivatives.
    pitch_rad, pitch_rate_radps, pitch_accel_radps2 : float
        θ* and its derivatives (pitch schedules only; NaN otherwise).
    altitude_m, altitude_rate_mps : float
        h* and ḣ* (altitude schedules only; NaN otherwise).
    gamma_rad, gamma_rate_radps, gamma_accel_radps2 : float
        Flight-path angle γ* = asin(ḣ*/V) and its derivatives (altitude schedules; NaN otherwise).
    airspeed_mps, airspeed_rate_mps2 : float
        V* and V̇*.
    """

    t_s: float
    heading_rad: float
    heading_rate_radps: float
    heading_accel_radps2: float
    roll_rad: float
    roll_rate_radps: float
    roll_accel_radps2: float
    pitch_rad: float
    pitch_rate_radps: float
    pitch_accel_radps2: float
    altitude_m: float
    altitude_rate_mps: float
    gamma_rad: float
    gamma_rate_radps: float
    gamma_accel_radps2: float
    airspeed_mps: float
    airspeed_rate_mps2: float


# What the compiled flight_at needs to make a FlightSample itself (its fields in its order).
_SAMPLE_LAYOUT = compiled_layout(FlightSample, tuple(f.name for f in fields(FlightSample)))


@dataclass(frozen=True)
class FlightTrajectory:
    """The reference sampled at many times, with the position it flies.

    Attributes
    ----------
    t_s : numpy.ndarray
        Times [s], shape (N,).
    pos_enu_m : numpy.ndarray
        Reference position, east/north/up [m], shape (N, 3); up is NaN without an altitude
        schedule.
    heading_rad, roll_rad, pitch_rad, altitude_m, airspeed_mps : numpy.ndarray
        Shape (N,).
    heading_rate_radps, roll_rate_radps, pitch_rate_radps : numpy.ndarray
        Shape (N,).
    """

    t_s: Array
    pos_enu_m: Array
    heading_rad: Array
    heading_rate_radps: Array
    roll_rad: Array
    roll_rate_radps: Array
    pitch_rad: Array
    pitch_rate_radps: Array
    altitude_m: Array
    airspeed_mps: Array


@dataclass(frozen=True)
class FlightReference:
    """The flat outputs of one flight: heading and either a pitch or an altitude schedule.

    Roll is not scheduled on its own: a coordinated turn fixes it from the heading rate,
    φ* = atan(V ψ̇*/g) (eq. 75 written with the flat output's rate, eq. 34).

    Attributes
    ----------
    airspeed : ScalarReference
        V* [m/s].
    heading : ScalarReference
        ψ* [rad], unwrapped.
    pitch : ScalarReference or None
        θ* [rad] (chapter 5's pitch-tracking case).
    altitude : ScalarReference or None
        h* [m] (chapter 5's altitude-tracking case and chapter 6).
    g_mps2 : float
        Gravity of the coordinated-turn relation [m/s²].
    """

    airspeed: ScalarReference
    heading: ScalarReference
    pitch: ScalarReference | None = None
    altitude: ScalarReference | None = None
    g_mps2: float = G_MPS2

    def at(self, t_s: float) -> FlightSample:
        """The reference at one time [s] (compiled where it is built: :meth:`at_reference`'s
        arithmetic)."""
        if COMPILED is None:
            return self.at_reference(t_s)
        p, a = self.pitch, self.altitude
        sample: FlightSample = COMPILED.flight_at(
            t_s,
            self.g_mps2,
            self.airspeed.flat,
            self.airspeed.initial,
            self.heading.flat,
            self.heading.initial,
            p.flat if p is not None else None,
            p.initial if p is not None else 0.0,
            a.flat if a is not None else None,
            a.initial if a is not None else 0.0,
            _SAMPLE_LAYOUT,
        )
        return sample

    def at_reference(self, t_s: float) -> FlightSample:
        """:meth:`at` in Python: each reference's :meth:`ScalarReference.at_reference`, then
        :func:`flight_sample`."""
        pitch = self.pitch.at_reference(t_s) if self.pitch is not None else None
        altitude = self.altitude.at_reference(t_s) if self.altitude is not None else None
        return flight_sample(
            t_s,
            self.airspeed.at_reference(t_s),
            self.heading.at_reference(t_s),
            pitch,
            altitude,
            self.g_mps2,
        )

    def trajectory(
        self, t_s: ArrayLike, start_enu_m: ArrayLike = (0.0, 0.0, 0.0)
    ) -> FlightTrajectory:
        """The reference at many times, with the position it flies from ``start_enu_m`` [m].

        Parameters
        ----------
        t_s : array_like
            Increasing times [s], shape (N,).
        start_enu_m : array_like
            Position at ``t_s[0]`` [m], shape (3,).
        """
        t = np.atleast_1d(np.asarray(t_s, dtype=float))
        samples = [self.at(float(x)) for x in t]
        col = {
            f: np.array([getattr(s, f) for s in samples]) for f in FlightSample.__dataclass_fields__
        }
        v, psi = col["airspeed_mps"], col["heading_rad"]
        gamma = np.nan_to_num(col["gamma_rad"])
        ground = v * np.cos(gamma)
        start = np.asarray(start_enu_m, dtype=float)
        dt = np.diff(t)
        pos = np.empty((t.size, 3))
        for axis, rate in ((0, ground * np.sin(psi)), (1, ground * np.cos(psi))):
            pos[:, axis] = start[axis] + np.concatenate(
                [[0.0], np.cumsum(0.5 * (rate[1:] + rate[:-1]) * dt)]
            )
        pos[:, 2] = col["altitude_m"]
        return FlightTrajectory(
            t_s=t,
            pos_enu_m=pos,
            heading_rad=psi,
            heading_rate_radps=col["heading_rate_radps"],
            roll_rad=col["roll_rad"],
            roll_rate_radps=col["roll_rate_radps"],
            pitch_rad=col["pitch_rad"],
            pitch_rate_radps=col["pitch_rate_radps"],
            altitude_m=col["altitude_m"],
            airspeed_mps=v,
        )


Derivatives = tuple[float, float, float, float]
"""A flat output and its first three time derivatives [unit, unit/s, unit/s², unit/s³]."""


def flight_sample(
    t_s: float,
    airspeed: Derivatives,
    heading: Derivatives,
    pitch: Derivatives | None = None,
    altitude: Derivatives | None = None,
    g_mps2: float = G_MPS2,
) -> FlightSample:
    """The full reference from the flat outputs' derivatives at one time.

    Roll from the coordinated turn, φ* = atan(V ψ̇*/g) (eq. 75), and, with an altitude, the
    flight path γ* = asin(ḣ*/V) with its first two derivatives.

    Parameters
    ----------
    t_s : float
        Time [s].
    airspeed, heading : Derivatives
        V* [m/s] and ψ* [rad] with their derivatives.
    pitch, altitude : Derivatives or None
        θ* [rad] or h* [m] with their derivatives (NaN in the sample when None).
    g_mps2 : float
        Gravity [m/s²].
    """
    v, vd, vdd, _ = airspeed
    psi, psi_d, psi_dd, psi_ddd = heading
    g = g_mps2
    # u = V ψ̇ / g, φ = atan u (eq. 75); φ̇ = u̇/(1+u²) (eq. 76 corrected).
    u = v * psi_d / g
    u_d = (vd * psi_d + v * psi_dd) / g
    u_dd = (vdd * psi_d + 2.0 * vd * psi_dd + v * psi_ddd) / g
    k = 1.0 + u * u
    roll, roll_d = math.atan(u), u_d / k
    roll_dd = u_dd / k - 2.0 * u * u_d * u_d / (k * k)
    nan = math.nan
    th = th_d = th_dd = nan
    if pitch is not None:
        th, th_d, th_dd, _ = pitch
    h = h_d = gam = gam_d = gam_dd = nan
    if altitude is not None:
        h, h_d, h_dd, h_ddd = altitude
        s = max(-0.999, min(0.999, h_d / v))
        gam = math.asin(s)
        vc = v * math.cos(gam)
        gam_d = (h_dd - vd * s) / vc
        gam_dd = (h_ddd + v * gam_d * gam_d * s - vdd * s - 2.0 * vd * gam_d * math.cos(gam)) / vc
    return FlightSample(
        t_s, psi, psi_d, psi_dd, roll, roll_d, roll_dd, th, th_d, th_dd,
        h, h_d, gam, gam_d, gam_dd, v, vd,
    )  # fmt: skip
