"""Differential geometric guidance (thesis chapter 4.1): avoid a face-to-face intruder.

When an intruder in conflict is within the detection distance R, the ownship turns right
(right-of-way rules) to the reference heading ψ_r = ψ_i + ψ* (eq. 24), with ψ from the
tangent to the intruder's safety circle seen at range R (eq. 25):

    sin ψ / (1 + cos ψ) = tan(ψ/2) = D_safe / R,   so   ψ = 2 atan(D_safe / R),

scaled by the influence factor of the relative velocity, ψ* = ρ ψ (eq. 26). When the ownship
is out of the intruder's safety bound — the closest approach is behind it and the range is
opening beyond D_safe — it turns by −2ψ* (to ψ_i − ψ*), which brings it back to its original
track along the mirror image of its first leg; on reaching the track it turns +ψ* back to ψ_i.

**Influence factor.** The thesis names ρ but gives no formula. Here ρ = |V_r| / (2 |V_own|):
eq. (25) is the geometry of two aircraft of equal speed meeting head-on, for which the
closing speed is twice the ownship's and ρ = 1; the lateral offset a heading change ψ builds
before the CPA is V_own sin ψ · R / |V_r|, so keeping that offset for another closing speed
asks for sin ψ* ≈ (|V_r| / 2V_own) sin ψ, i.e. ψ* ≈ ρψ to first order. A faster intruder
(thesis scenarios 2 and 3) gives ρ > 1 and a larger turn, a slower one (scenario 4) ρ < 1.
ρ is evaluated once, when the avoidance starts, from the track of the intruder.
"""

import math
from dataclasses import dataclass, field

import numpy as np

from harness.plan.base import Perception, Phase, Plan
from harness.tracks.track import Track
from harness.units import wrap_2pi
from harness.world.state import AircraftState


@dataclass(frozen=True)
class DggConfig:
    """Parameters of the geometric guidance.

    Attributes
    ----------
    d_safe_m : float
        Required separation D_safe [m] (chapter 4: 1852 m).
    detection_range_m : float
        Detection distance R [m]: the avoidance starts when an intruder in conflict is
        this close.
    max_heading_rate_radps : float
        Largest heading rate of the manoeuvre [rad/s] (chapter 4: 2°/s).
    rejoin_tolerance_m : float
        Cross-track distance at which the ownship counts as back on its track [m].
    margin : float
        Multiplier on ψ* (1 = the thesis's geometry).
    """

    d_safe_m: float = 1852.0
    detection_range_m: float = 10000.0
    max_heading_rate_radps: float = math.radians(2.0)
    rejoin_tolerance_m: float = 50.0
    margin: float = 1.0


def dgg_heading_change(d_safe_m: float, range_m: float) -> float:
    """ψ of eq. (25): the angle between the line of sight and the tangent to the safety
    circle of radius ``d_safe_m`` seen from ``range_m`` [rad]."""
    return 2.0 * math.atan(d_safe_m / range_m)


def influence_factor(own_vel_mps: np.ndarray, intruder_vel_mps: np.ndarray) -> float:
    """ρ = |V_r| / (2 |V_own|) (see the module docstring), horizontal components."""
    v_own = float(np.hypot(own_vel_mps[0], own_vel_mps[1]))
    v_rel = float(np.hypot(*(np.asarray(intruder_vel_mps[:2]) - np.asarray(own_vel_mps[:2]))))
    return v_rel / (2.0 * max(v_own, 1e-6))


@dataclass
class DggPlanner:
    """The chapter 4 planner: one face-to-face intruder, right turn, return to track.

    Parameters
    ----------
    config : DggConfig
        Its parameters.
    """

    config: DggConfig = field(default_factory=DggConfig)
    phase: Phase = Phase.CRUISE
    psi_star_rad: float = 0.0
    rho: float = 1.0
    intruder_icao: int | None = None
    _psi_i: float = 0.0
    _track_origin: np.ndarray | None = None

    def update(self, own: AircraftState, perception: Perception) -> Plan | None:
        """Advance the manoeuvre's state machine; a new plan when the phase changes."""
        if self.phase == Phase.CRUISE:
            return self._maybe_start(own, perception)
        if self.phase == Phase.AVOID:
            return self._maybe_turn_back(own, perception)
        if self.phase == Phase.RETURN:
            return self._maybe_rejoin(own)
        return None

    def _maybe_start(self, own: AircraftState, perception: Perception) -> Plan | None:
        tracks = {t.icao: t for t in perception.tracks}
        for c in perception.conflicts:
            track = tracks.get(c.icao)
            if track is None:
                continue
            rng = float(np.linalg.norm(track.pos_enu_m[:2] - own.pos_enu_m[:2]))
            if rng > self.config.detection_range_m:
                continue
            psi = dgg_heading_change(self.config.d_safe_m, rng)  # eq. (25)
            self.rho = influence_factor(own.vel_enu_mps, track.vel_enu_mps)
            self.psi_star_rad = self.config.margin * self.rho * psi  # eq. (26)
            self._psi_i = own.course_rad
            self._track_origin = np.array(own.pos_enu_m[:2], dtype=float)
            self.intruder_icao = c.icao
            self.phase = Phase.AVOID
            return self._plan(
                own.t_s,
                wrap_2pi(self._psi_i + self.psi_star_rad),  # eq. (24), to the right
                f"intruder {c.icao:06X} at {rng:.0f} m: ψ = {math.degrees(psi):.2f}°, "
                f"ρ = {self.rho:.3f}, turn right by ψ* = {math.degrees(self.psi_star_rad):.2f}°",
            )
        return None

    def _maybe_turn_back(self, own: AircraftState, perception: Perception) -> Plan | None:
        track = next((t for t in perception.tracks if t.icao == self.intruder_icao), None)
        if track is not None and not _clear(own, track, self.config.d_safe_m):
            return None
        self.phase = Phase.RETURN
        return self._plan(
            own.t_s,
            wrap_2pi(self._psi_i - self.psi_star_rad),
            f"out of the intruder's safety bound: turn by −2ψ* = "
            f"{-2 * math.degrees(self.psi_star_rad):.2f}°",
        )

    def _maybe_rejoin(self, own: AircraftState) -> Plan | None:
        assert self._track_origin is not None
        # Lead the last turn by the offset a turn of ψ* at the maximum heading rate builds,
        # (V/ω)(1 − cos ψ*), so the turn ends on the track rather than beyond it.
        lead = (own.ground_speed_mps / self.config.max_heading_rate_radps) * (
            1.0 - math.cos(self.psi_star_rad)
        )
        if self.cross_track_m(own) > lead + self.config.rejoin_tolerance_m:
            return None
        self.phase = Phase.RESUME
        return self._plan(own.t_s, self._psi_i, "back on the original track: turn by +ψ*")

    def cross_track_m(self, own: AircraftState) -> float:
        """Signed distance right of the original track [m] (0 before any avoidance)."""
        if self._track_origin is None:
            return 0.0
        d = np.asarray(own.pos_enu_m[:2]) - self._track_origin
        along = np.array([math.sin(self._psi_i), math.cos(self._psi_i)])
        right = np.array([along[1], -along[0]])
        return float(d @ right)

    @property
    def original_heading_rad(self) -> float:
        """ψ_i, the heading before the avoidance [rad]."""
        return self._psi_i

    def _plan(self, t_s: float, heading_rad: float, note: str) -> Plan:
        return Plan(
            t_s=t_s,
            phase=self.phase,
            heading_rad=heading_rad,
            heading_rate_radps=self.config.max_heading_rate_radps,
            note=note,
        )


def _clear(own: AircraftState, track: Track, d_safe_m: float) -> bool:
    """The closest approach is behind and the range is opening past D_safe."""
    rel_p = track.pos_enu_m - own.pos_enu_m
    rel_v = track.vel_enu_mps - own.vel_enu_mps
    opening = float(rel_p @ rel_v) > 0.0
    return opening and float(np.linalg.norm(rel_p)) > d_safe_m


