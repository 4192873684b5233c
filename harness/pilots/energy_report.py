"""What the energy pilot reports of each control tick: the monitor's sample (true state
against the reference, the demands), its targets for the tracking metrics, and the reference
the log records."""

import math

from harness.control.controller import ControlOutput
from harness.control.measure import plain_rates
from harness.control.model import AircraftModel
from harness.geometry import wrap_2pi, wrap_pi
from harness.metrics.control import _DEG, ControlMonitor, ControlSample
from harness.pilots.events import PilotTargets
from harness.smooth import FlightReference, FlightSample
from harness.world.state import AircraftState

STEADY_RATE = 1e-5  # [unit/s] a reference slower than this sits on its target
SETTLED_RAD = math.radians(0.1)  # heading reference this close to its last target: settled


def control_sample(
    s: AircraftState,
    ref: FlightSample,
    out: ControlOutput,
    heading_target_rad: float,
    heading_last_start_s: float,
    throttle_is_angle: bool,
    model: AircraftModel,
) -> ControlSample:
    """One control tick for the monitor: the true attitude and its Euler rates, the
    reference, the demands before clipping (the throttle also as an angle when
    ``throttle_is_angle``), and whether the heading reference has settled on
    ``heading_target_rad`` since its last change at ``heading_last_start_s`` [s]."""
    p, q, r = plain_rates(s.rates_radps)
    sp, cp = math.sin(s.roll_rad), math.cos(s.roll_rad)
    d = out.demand
    return ControlSample(
        pitch_rad=s.pitch_rad,
        pitch_rate_radps=q * cp - r * sp,
        roll_rad=s.roll_rad,
        roll_rate_radps=p + (q * sp + r * cp) * math.tan(s.pitch_rad),
        heading_rad=s.heading_rad,
        airspeed_mps=s.airspeed_mps,
        altitude_m=s.alt_msl_m,
        pitch_ref_rad=out.pitch.pitch_rad,
        roll_ref_rad=ref.roll_rad,
        heading_ref_rad=ref.heading_rad,
        altitude_ref_m=ref.altitude_m,
        heading_target_rad=heading_target_rad,
        heading_settled=s.t_s >= heading_last_start_s
        and abs(ref.heading_rad - heading_target_rad) < SETTLED_RAD,
        elevator_rad=d.elevator_rad,
        aileron_rad=d.aileron_rad,
        rudder_rad=d.rudder_rad,
        throttle_rad=d.throttle if throttle_is_angle else math.nan,
        throttle_norm=model.throttle_to_norm(d.throttle),
        saturated=d != out.surfaces,
    )


def record_tick(
    monitor: ControlMonitor,
    s: AircraftState,
    ref: FlightSample,
    out: ControlOutput,
    heading_target_rad: float,
    heading_last_start_s: float,
    throttle_is_angle: bool,
    model: AircraftModel,
) -> float:
    """Add one control tick to ``monitor`` (:func:`control_sample`, then
    :meth:`ControlMonitor.update`, in one compiled call where it is built); returns the
    tick's true roll rate φ̇ [rad/s]."""
    tick = monitor.compiled_tick
    if tick is None:
        sample = control_sample(
            s, ref, out, heading_target_rad, heading_last_start_s, throttle_is_angle, model
        )
        monitor.update(sample)
        return sample.roll_rate_radps
    p, q, r = plain_rates(s.rates_radps)
    d, u = out.demand, out.surfaces
    roll_rate: float = tick(
        monitor.flat,
        p,
        q,
        r,
        s.roll_rad,
        s.pitch_rad,
        s.heading_rad,
        s.airspeed_mps,
        s.alt_msl_m,
        s.t_s,
        out.pitch.pitch_rad,
        ref.roll_rad,
        ref.heading_rad,
        ref.altitude_m,
        heading_target_rad,
        heading_last_start_s,
        SETTLED_RAD,
        d.elevator_rad,
        d.aileron_rad,
        d.rudder_rad,
        d.throttle,
        1.0 if d != u else 0.0,
        1.0 if throttle_is_angle else 0.0,
        model.throttle_to_norm(d.throttle),
        _DEG,
    )
    return roll_rate


def guided_targets(ref: FlightSample) -> PilotTargets:
    """Targets under closed-loop guidance (an approach): no schedule, never steady."""
    return PilotTargets(
        heading_target_rad=wrap_2pi(ref.heading_rad),
        heading_ref_rad=wrap_2pi(ref.heading_rad),
        altitude_target_m=ref.altitude_m,
        altitude_ref_m=ref.altitude_m,
        airspeed_target_mps=ref.airspeed_mps,
        airspeed_ref_mps=ref.airspeed_mps,
        heading_steady=False,
        altitude_steady=False,
        airspeed_steady=False,
    )


def schedule_targets(
    flight: FlightReference, ref: FlightSample, own: AircraftState
) -> PilotTargets:
    """Heading, altitude and airspeed: the schedules' targets now and the smoothed reference
    (steady once a reference has stopped on its target)."""
    t = own.t_s
    heading_target = flight.heading.schedule(t)
    heading_steady = abs(ref.heading_rate_radps) < STEADY_RATE and (
        abs(wrap_pi(ref.heading_rad - heading_target)) < 1e-3
    )
    if flight.altitude is not None:
        alt_target = flight.altitude.schedule(t)
        alt_ref = ref.altitude_m
        alt_steady = abs(ref.altitude_rate_mps) < STEADY_RATE and abs(alt_ref - alt_target) < 0.01
    else:  # a pitch schedule: no altitude target
        alt_target = alt_ref = own.alt_msl_m
        alt_steady = False
    return PilotTargets(
        heading_target_rad=wrap_2pi(heading_target),
        heading_ref_rad=wrap_2pi(ref.heading_rad),
        altitude_target_m=alt_target,
        altitude_ref_m=alt_ref,
        airspeed_target_mps=ref.airspeed_mps,
        airspeed_ref_mps=ref.airspeed_mps,
        heading_steady=heading_steady,
        altitude_steady=alt_steady,
        airspeed_steady=True,
    )


def logged_reference(
    ref: FlightSample, output: ControlOutput | None, trim_pitch_rad: float
) -> dict[str, float]:
    """The controller's reference at the last control tick (SI keys), as the log records
    it: the pitch the controller derived (the trim pitch before the first tick)."""
    pitch = output.pitch if output is not None else None
    out = {
        "pitch_rad": pitch.pitch_rad if pitch else trim_pitch_rad,
        "pitch_rate_radps": pitch.pitch_rate_radps if pitch else 0.0,
        "roll_rad": ref.roll_rad,
        "roll_rate_radps": ref.roll_rate_radps,
        "heading_rad": wrap_2pi(ref.heading_rad),
        "heading_rate_radps": ref.heading_rate_radps,
        "airspeed_mps": ref.airspeed_mps,
        "airspeed_rate_mps2": ref.airspeed_rate_mps2,
    }
    if not math.isnan(ref.altitude_m):
        out["altitude_m"] = ref.altitude_m
        out["altitude_rate_mps"] = ref.altitude_rate_mps
        out["gamma_rad"] = ref.gamma_rad
    return out
