"""The log's per-tick Foxglove messages as bytes: each aircraft's ``LocationFix`` and the
``FrameTransforms`` of every aircraft frame, at every log tick.

The foxglove SDK's message objects cost more than the bytes: a ``FrameTransforms`` of two
aircraft is seven objects built and encoded, ~17 µs, at every log tick. Where it is built,
``harness/record/_log_encode.c`` writes the same protobuf bytes directly (~1 µs); the
``*_reference`` functions build the SDK's objects and encode them, the reference
``tests/record/test_log_encode.py`` holds the compiled bytes to, byte for byte.
"""

import math

import foxglove.messages as fm

from harness.compiled import extension
from harness.record import channels as ch
from harness.world.state import AircraftState

LOG_ENCODE = "harness.record._log_encode"
COMPILED = extension(LOG_ENCODE)


def timestamp(t_ns: int) -> fm.Timestamp:
    """A log time [ns] as a Foxglove timestamp (whole seconds and nanoseconds)."""
    return fm.Timestamp(sec=t_ns // 1_000_000_000, nsec=t_ns % 1_000_000_000)


def log_time_ns(t_s: float) -> int:
    """The log time [ns] of simulation time ``t_s`` [s]."""
    return ch.LOG_EPOCH_NS + round(t_s * 1e9)


def enu_flu_quaternion(heading_rad: float, pitch_rad: float, roll_rad: float) -> tuple[float, ...]:
    """Quaternion (x, y, z, w) rotating ENU into the body frame x forward, y left, z up.

    Intrinsic z-y-x rotation by yaw = π/2 − ψ (counter-clockwise from east), −θ (about the
    left axis, nose up is negative) and φ (about the forward axis).
    """
    cy, sy = (
        math.cos(0.5 * (math.pi / 2.0 - heading_rad)),
        math.sin(0.5 * (math.pi / 2.0 - heading_rad)),
    )
    cp, sp = math.cos(-0.5 * pitch_rad), math.sin(-0.5 * pitch_rad)
    cr, sr = math.cos(0.5 * roll_rad), math.sin(0.5 * roll_rad)
    return (
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
        cr * cp * cy + sr * sp * sy,
    )


def location_fix(t_ns: int, frame_id: str, s: AircraftState) -> bytes:
    """The ``LocationFix`` of state ``s`` at log time ``t_ns`` [ns] (compiled where built)."""
    if COMPILED is None:
        return location_fix_reference(t_ns, frame_id, s)
    data: bytes = COMPILED.location_fix(t_ns, frame_id, s.lat_deg, s.lon_deg, s.alt_msl_m)
    return data


def location_fix_reference(t_ns: int, frame_id: str, s: AircraftState) -> bytes:
    """:func:`location_fix` through the SDK's message object."""
    fix = fm.LocationFix(
        timestamp=timestamp(t_ns),
        frame_id=frame_id,
        latitude=s.lat_deg,
        longitude=s.lon_deg,
        altitude=s.alt_msl_m,
    )
    return fix.encode()


def frame_transforms(t_ns: int, states: dict[str, AircraftState]) -> bytes:
    """The ENU → aircraft-frame transforms of every aircraft at log time ``t_ns`` [ns]
    (aircraft frames are x forward, y left, z up; compiled where built)."""
    if COMPILED is None:
        return frame_transforms_reference(t_ns, states)
    data: bytes = COMPILED.frame_transforms(
        t_ns, ch.ENU_FRAME_ID, list(states), list(states.values())
    )
    return data


def frame_transforms_reference(t_ns: int, states: dict[str, AircraftState]) -> bytes:
    """:func:`frame_transforms` through the SDK's message objects."""
    stamp = timestamp(t_ns)
    tfs = []
    for aid, s in states.items():
        q = enu_flu_quaternion(s.heading_rad, s.pitch_rad, s.roll_rad)
        tfs.append(
            fm.FrameTransform(
                timestamp=stamp,
                parent_frame_id=ch.ENU_FRAME_ID,
                child_frame_id=aid,
                translation=fm.Vector3(
                    x=float(s.pos_enu_m[0]), y=float(s.pos_enu_m[1]), z=float(s.pos_enu_m[2])
                ),
                rotation=fm.Quaternion(x=q[0], y=q[1], z=q[2], w=q[3]),
            )
        )
    return fm.FrameTransforms(transforms=tfs).encode()
