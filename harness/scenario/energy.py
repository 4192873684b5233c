"""The energy pilot's scenario section: reference schedules, noise, gains, control rate.

Selected by ``pilot.type: energy``. Schedules follow the thesis's tables: Table 5.1's pitch
levels and Table 5.2's altitude levels as (time, value) knots joined by straight lines, and
chapter 6.2's heading changes; the flatness smoother (``harness/smooth``) turns them into
references that respect the aircraft's limits.
"""

from typing import Annotated, Literal

from pydantic import Field, model_validator

from harness.scenario.base import StrictModel as _Strict
from harness.scenario.base import TurnDirection

_Time = Annotated[float, Field(ge=0.0)]


class PitchKnot(_Strict):
    """One knot of a piecewise-linear pitch schedule (a corner of Table 5.1)."""

    t_s: _Time
    pitch_deg: Annotated[float, Field(ge=-90.0, le=90.0)]


class AltitudeKnot(_Strict):
    """One knot of a piecewise-linear altitude schedule (a corner of Table 5.2), MSL."""

    t_s: _Time
    altitude_m: float


class HeadingChange(_Strict):
    """A heading step: a signed change, or a new heading flown the given way round."""

    at_s: _Time
    change_deg: Annotated[float, Field(ge=-360.0, le=360.0)] | None = None
    heading_deg: Annotated[float, Field(ge=0.0, lt=360.0)] | None = None
    turn_direction: TurnDirection = TurnDirection.SHORTEST

    @model_validator(mode="after")
    def _one_target(self) -> "HeadingChange":
        if (self.change_deg is None) == (self.heading_deg is None):
            raise ValueError("give exactly one of change_deg and heading_deg")
        if self.change_deg is not None and self.turn_direction != TurnDirection.SHORTEST:
            raise ValueError("turn_direction goes with heading_deg; change_deg carries its sign")
        return self


class NoiseSpec(_Strict):
    """White measurement noise on what the controller sees (chapter 5: 0.01 rad, 1.5 m/s).

    Angles (roll, pitch, heading, angle of attack, sideslip) get ``angle_sigma_rad``;
    velocities (airspeed, climb rate) get ``velocity_sigma_mps``. With ``filter_tau_s`` > 0 the
    controller low-passes the noisy air data (airspeed, climb rate, α, β) with that time
    constant; the attitude it feeds back is not filtered.
    """

    enabled: bool = False
    angle_sigma_rad: Annotated[float, Field(ge=0.0, le=0.5)] = 0.01
    velocity_sigma_mps: Annotated[float, Field(ge=0.0, le=50.0)] = 1.5
    filter_tau_s: Annotated[float, Field(ge=0.0, le=60.0)] = 0.0


class EnergyGainsSpec(_Strict):
    """Optional overrides of the controller's gains (``harness.control.gains.EnergyGains``)."""

    pitch_zeta_ps: Annotated[float, Field(gt=0.0)] | None = None
    pitch_kd_ps: Annotated[float, Field(gt=0.0)] | None = None
    pitch_ki_ps3: Annotated[float, Field(ge=0.0)] | None = None
    throttle_pitch_mps2_per_rad: float | None = None
    throttle_pitch_rate_mps2_per_radps: float | None = None
    speed_kds_ps: Annotated[float, Field(gt=0.0)] | None = None
    gust_speed_kds_ps: Annotated[float, Field(gt=0.0)] | None = None
    speed_ki_ps2: Annotated[float, Field(ge=0.0)] | None = None
    thrust_filter_tau_s: Annotated[float, Field(ge=0.0, le=60.0)] | None = None
    speed_gust_tau_s: Annotated[float, Field(ge=0.0, le=600.0)] | None = None
    gust_thrust_filter_tau_s: Annotated[float, Field(ge=0.0, le=60.0)] | None = None
    altitude_k1_rad_per_m: float | None = None
    altitude_k2_rad: float | None = None
    altitude_integral_scale_per_m_s: Annotated[float, Field(ge=0.0)] | None = None
    altitude_k3_rad_per_mps: float | None = None
    altitude_k4_mps2_per_m: float | None = None
    roll_kp_ps2: Annotated[float, Field(gt=0.0)] | None = None
    roll_kd_ps: Annotated[float, Field(gt=0.0)] | None = None
    heading_kp_ps2: Annotated[float, Field(gt=0.0)] | None = None
    heading_kd_ps: Annotated[float, Field(gt=0.0)] | None = None
    lateral_observer_tau_s: Annotated[float, Field(ge=0.0, le=10.0)] | None = None
    pitch_observer_tau_s: Annotated[float, Field(ge=0.0, le=10.0)] | None = None
    idle_reserve_fraction: Annotated[float, Field(ge=0.0, lt=1.0)] | None = None
    full_reserve_fraction: Annotated[float, Field(ge=0.0, lt=1.0)] | None = None
    reserve_pitch_gain: Annotated[float, Field(ge=0.0, le=50.0)] | None = None
    pitch_rate_margin_radps: Annotated[float, Field(le=1.0)] | None = None


class GoAroundSpec(_Strict):
    """A go-around: climb to ``pattern_altitude_m`` (MSL), fly a circuit (upwind, crosswind,
    downwind, base, final) on the ``circuit`` side and land on the second approach; scripted
    at ``at_height_m`` above the runway on the first approach, or without it only when a
    planner calls one."""

    at_height_m: Annotated[float, Field(gt=0.0, le=3000.0)] | None = None
    pattern_altitude_m: float
    circuit: Literal["left", "right"] = "left"


class ApproachSpec(_Strict):
    """Approach and landing on a runway of the scenario (``harness.pilots.approach``).

    The pilot captures and tracks the extended centreline, descends on a glide path of
    ``glide_slope_deg`` once it meets it, and flares from ``flare_height_m`` (wheels above the
    runway) on h_dot = −(h + h0)/τ, which meets the glide path's sink rate at the flare height
    and ``touchdown_sink_rate_mps`` on the ground. It slows to ``approach_airspeed_mps``
    (default: the initial airspeed) on the approach and to ``touchdown_airspeed_mps``
    (default: the approach airspeed) in the flare. With ``aim: touchdown`` (the default) the
    glide path is placed short of the runway's aim point by as far as the flare carries the
    reference beyond the glide path's own touchdown, so the reference touches down on the aim
    point; with ``aim: glide_path`` the glide path meets the runway at the aim point and the
    flare touches down beyond it.
    """

    runway: Annotated[str, Field(min_length=1)]
    glide_slope_deg: Annotated[float, Field(gt=0.0, le=10.0)] = 3.0
    flare_height_m: Annotated[float, Field(gt=0.0, le=100.0)] = 15.0
    touchdown_sink_rate_mps: Annotated[float, Field(gt=0.0, le=5.0)] = 0.5
    approach_airspeed_mps: Annotated[float, Field(gt=0.0, le=400.0)] | None = None
    touchdown_airspeed_mps: Annotated[float, Field(gt=0.0, le=400.0)] | None = None
    intercept_angle_deg: Annotated[float, Field(gt=0.0, le=90.0)] = 30.0
    aim: Literal["touchdown", "glide_path"] = "touchdown"
    go_around: GoAroundSpec | None = None
    # [s] when the guidance takes over; None: from the start. With a time the pilot flies
    # its schedules until then (chapter 6.2's twelve segments end on the glide path).
    start_s: Annotated[float, Field(ge=0.0)] | None = None


class EnergyPilotSpec(_Strict):
    """The energy-based controller flying flatness-smoothed references (chapters 5.2, 6.2).

    Longitudinally it tracks either ``pitch_schedule`` (Table 5.1) or ``altitude_schedule``
    (Table 5.2), or holds its initial altitude without either; laterally it flies
    ``heading_changes`` or ``waypoints`` (ENU east/north [m]) or holds its heading. With
    ``approach`` it flies an approach and landing on a runway instead.
    """

    type: Literal["energy"]
    airspeed_mps: Annotated[float, Field(gt=0.0, le=400.0)] | None = None
    pitch_schedule: Annotated[list[PitchKnot], Field(min_length=1)] | None = None
    pitch_relative_to_trim: bool = True
    altitude_schedule: Annotated[list[AltitudeKnot], Field(min_length=1)] | None = None
    heading_changes: list[HeadingChange] = Field(default_factory=list)
    waypoints: list[tuple[float, float]] = Field(default_factory=list)
    limit_fraction: Annotated[float, Field(gt=0.0, le=1.0)] = 0.9
    min_settling_s: Annotated[float, Field(ge=0.0, le=600.0)] = 5.0
    control_hz: Annotated[float, Field(gt=0.0, le=1000.0)] = 60.0
    noise: NoiseSpec = NoiseSpec()
    gains: EnergyGainsSpec = EnergyGainsSpec()
    approach: ApproachSpec | None = None

    @model_validator(mode="after")
    def _consistent(self) -> "EnergyPilotSpec":
        if (
            self.approach is not None
            and self.approach.start_s is None
            and (
                self.pitch_schedule
                or self.altitude_schedule
                or self.heading_changes
                or self.waypoints
            )
        ):
            raise ValueError(
                "approach: flies its own references; give no pitch_schedule, altitude_schedule, "
                "heading_changes or waypoints with it, or give approach.start_s"
            )
        if self.pitch_schedule is not None and self.altitude_schedule is not None:
            raise ValueError("give pitch_schedule or altitude_schedule, not both")
        if self.heading_changes and self.waypoints:
            raise ValueError("give heading_changes or waypoints, not both")
        for name in ("pitch_schedule", "altitude_schedule"):
            knots = getattr(self, name)
            if knots is not None:
                times = [k.t_s for k in knots]
                if times != sorted(times):
                    raise ValueError(f"{name} times must not decrease, got {times}")
        times = [c.at_s for c in self.heading_changes]
        if times != sorted(times):
            raise ValueError(f"heading_changes must be in time order, got {times}")
        return self
