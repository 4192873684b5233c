"""Flatness-based references: critically damped steps and ramps that keep the aircraft's limits.

The pipeline's smoothing stage (thesis eqs. 29–37, 44–51, 75–78): a schedule of targets
becomes a :class:`~harness.smooth.flight.FlightReference` evaluable at any time, whose
settling times are the smallest that keep the limits it was built for.
"""

from harness.smooth.basis import SETTLING_FACTOR, Component, Shape, natural_frequency
from harness.smooth.flight import FlightReference, FlightSample, FlightTrajectory
from harness.smooth.limits import (
    HeadingLimits,
    InfeasibleReferenceError,
    PitchAuthority,
    PitchLimits,
    fit_settling,
)
from harness.smooth.reference import ReferenceSample, ScalarReference
from harness.smooth.schedule import (
    AltitudeLimits,
    altitude_reference,
    flight_path,
    heading_reference,
    piecewise_linear,
    pitch_reference,
    step_chain,
    waypoint_heading,
)

__all__ = [
    "SETTLING_FACTOR",
    "AltitudeLimits",
    "Component",
    "FlightReference",
    "FlightSample",
    "FlightTrajectory",
    "HeadingLimits",
    "InfeasibleReferenceError",
    "PitchAuthority",
    "PitchLimits",
    "ReferenceSample",
    "ScalarReference",
    "Shape",
    "altitude_reference",
    "fit_settling",
    "flight_path",
    "heading_reference",
    "natural_frequency",
    "piecewise_linear",
    "pitch_reference",
    "step_chain",
    "waypoint_heading",
]
