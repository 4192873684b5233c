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

**Turn lag.** Eq. (25) gives the tangent heading for a turn made at once. The flatness
reference (eqs. 30–37) reaches a heading step only gradually — at 150 m/s the RCAM's roll
limits (±25°, ±3°/s) hold it below about 1.7°/s — and the lateral offset the geometry counts
on is not built in time: flown as printed, the chapter 4 turn misses the 1852 m circle by
several hundred metres. With ``heading_profile`` given (the smoother the pilot will fly), the
planner predicts the closest approach of the smoothed turn against the intruder's track and
takes the smallest ψ' ≥ ρψ (in whole degrees, at most 80°) whose predicted miss distance
reaches D_safe·margin, or the best one when none does.
"""

import math
from collections.abc import Callable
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


HeadingProfileFn = Callable[[AircraftState, float, float], Callable[[np.ndarray], np.ndarray]]
"""Given the ownship's state, a further heading change [rad] and the heading-rate bound
[rad/s], the course over ground [rad] the pilot would fly (vectorised over times [s])."""


def predicted_miss_m(
    own: AircraftState,
    track: Track,
    heading: Callable[[np.ndarray], np.ndarray],
    horizon_s: float,
    step_s: float = 0.25,
) -> float:
    """Closest predicted horizontal distance [m] between the ownship flying the course
    profile ``heading(t)`` [rad] at its present ground speed and the intruder's track
    extrapolated at constant velocity, over ``horizon_s`` [s] from ``own.t_s``."""
    t = own.t_s + np.arange(0.0, horizon_s + step_s, step_s)
    psi = heading(t)
    v = own.ground_speed_mps
    own_xy = np.asarray(own.pos_enu_m[:2]) + np.cumsum(
        np.stack([v * np.sin(psi), v * np.cos(psi)], axis=1) * step_s, axis=0
    )
    dt = (t - track.t_s)[:, None]
    intr_xy = np.asarray(track.pos_enu_m[:2]) + dt * np.asarray(track.vel_enu_mps[:2])
    return float(np.min(np.linalg.norm(intr_xy - own_xy, axis=1)))


@dataclass
class DggPlanner:
    """The chapter 4 planner: one face-to-face intruder, right turn, return to track.

    Parameters
    ----------
    config : DggConfig
        Its parameters.
    heading_profile : HeadingProfileFn | None
        The smoother the pilot flies, for the turn-lag correction; None applies eq. (26) as
        printed.
    """

    config: DggConfig = field(default_factory=DggConfig)
    heading_profile: HeadingProfileFn | None = None
    phase: Phase = Phase.CRUISE
    psi_star_rad: float = 0.0
    rho: float = 1.0
    intruder_icao: int | None = None
    _psi_i: float = 0.0
    _track_origin: np.ndarray | None = None
    _next_check_s: float = 0.0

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
            psi = dgg_heading_change(perception.d_safe_m, rng)  # eq. (25)
            self.rho = influence_factor(own.vel_enu_mps, track.vel_enu_mps)
            psi_star = self.config.margin * self.rho * psi  # eq. (26)
            if self.heading_profile is not None:
                psi_star = self._lag_corrected(own, track, psi_star, perception.d_safe_m, c.tau_s)
            self.psi_star_rad = psi_star
            self._psi_i = own.course_rad
            self._track_origin = np.array(own.pos_enu_m[:2], dtype=float)
            self.intruder_icao = c.icao
            self.phase = Phase.AVOID
            return self._plan(
                own.t_s,
                wrap_2pi(self._psi_i + self.psi_star_rad),  # eq. (24), to the right
                f"intruder {c.icao:06X} at {rng:.0f} m: ψ = {math.degrees(psi):.2f}°, "
                f"ρ = {self.rho:.3f}, ρψ = {math.degrees(self.rho * psi):.2f}°, turn right by "
                f"ψ* = {math.degrees(self.psi_star_rad):.2f}° (τ = {c.tau_s:.1f} s)",
            )
        return None

    def _lag_corrected(
        self,
        own: AircraftState,
        track: Track,
        psi_star: float,
        d_safe_m: float,
        tau_s: float,
        current_rad: float = 0.0,
    ) -> float:
        """The smallest ψ' ≥ ψ* whose smoothed turn is predicted to miss by D_safe·margin.

        ``current_rad`` is the turn already commanded (the present target is ψ_i + it).
        """
        profile = self.heading_profile
        assert profile is not None
        horizon = 1.5 * max(tau_s, 1.0)
        need = d_safe_m * self.config.margin

        def miss(psi: float) -> float:
            change = psi - current_rad
            return predicted_miss_m(
                own, track, profile(own, change, self.config.max_heading_rate_radps), horizon
            )

        # The predicted miss is not monotonic in ψ': a larger step gets a longer settling
        # time (eq. 37, roll limits) and so a slower start. Scan upwards in 1° steps and take
        # the first that suffices, or the best when none does.
        lo = psi_star
        if miss(lo) >= need:
            return lo
        best, best_miss = lo, miss(lo)
        for psi in np.arange(math.ceil(math.degrees(lo)) + 1.0, 81.0, 1.0):
            m = miss(math.radians(float(psi)))
            if m >= need:
                return math.radians(float(psi))
            if m > best_miss:
                best, best_miss = math.radians(float(psi)), m
        return best

    def _maybe_turn_back(self, own: AircraftState, perception: Perception) -> Plan | None:
        track = next((t for t in perception.tracks if t.icao == self.intruder_icao), None)
        if track is not None and not _clear(own, track, perception.d_safe_m):
            return self._maybe_widen(own, track, perception)
        self.phase = Phase.RETURN
        return self._plan(
            own.t_s,
            wrap_2pi(self._psi_i - self.psi_star_rad),
            f"out of the intruder's safety bound: turn by −2ψ* = "
            f"{-2 * math.degrees(self.psi_star_rad):.2f}°",
        )

    def _maybe_widen(self, own: AircraftState, track: Track, perception: Perception) -> Plan | None:
        """Re-check the turn once a second while closing: when the intruder's track has
        changed (it sped up, say), the turn widens to keep the predicted miss at D_safe."""
        if self.heading_profile is None or own.t_s + 1e-9 < self._next_check_s:
            return None
        self._next_check_s = own.t_s + 1.0
        cpa = self._tau(own, track)
        if cpa <= 0.0:
            return None
        wider = self._lag_corrected(
            own, track, self.psi_star_rad, perception.d_safe_m, cpa, self.psi_star_rad
        )
        if wider - self.psi_star_rad < math.radians(0.5):
            return None
        self.psi_star_rad = wider
        return self._plan(
            own.t_s,
            wrap_2pi(self._psi_i + wider),
            f"the intruder's track changed: widen the turn to ψ* = {math.degrees(wider):.2f}°",
        )

    @staticmethod
    def _tau(own: AircraftState, track: Track) -> float:
        rel_p = track.pos_enu_m - own.pos_enu_m
        rel_v = track.vel_enu_mps - own.vel_enu_mps
        return float(-(rel_p @ rel_v) / max(float(rel_v @ rel_v), 1e-9))  # eq. (16)

    def _maybe_rejoin(self, own: AircraftState) -> Plan | None:
        assert self._track_origin is not None
        # Lead the last turn by the cross-track distance the turn itself covers, so that it
        # ends on the track rather than beyond it.
        if self.cross_track_m(own) > self._rejoin_lead_m(own) + self.config.rejoin_tolerance_m:
            return None
        self.phase = Phase.RESUME
        return self._plan(own.t_s, self._psi_i, "back on the original track: turn by +ψ*")

    def _rejoin_lead_m(self, own: AircraftState) -> float:
        """Cross-track distance covered by the final turn, from now [m]."""
        change = (self._psi_i - own.course_rad + math.pi) % (2.0 * math.pi) - math.pi
        v = own.ground_speed_mps
        if self.heading_profile is None:
            # A turn at the maximum heading rate: (V/ω)(1 − cos Δψ).
            return (v / self.config.max_heading_rate_radps) * (1.0 - math.cos(change))
        step = 0.25
        t = own.t_s + np.arange(0.0, 600.0, step)
        # The final turn goes from the return heading ψ_i − ψ* back to ψ_i: +ψ*.
        psi = self.heading_profile(own, self.psi_star_rad, self.config.max_heading_rate_radps)(t)
        across = v * np.sin(self._psi_i - psi) * step  # towards the track, positive
        return float(np.sum(across))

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
