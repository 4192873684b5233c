"""Differential geometric guidance (thesis chapter 4.1): avoid a face-to-face intruder.

When an intruder in conflict is within the detection distance R, the ownship turns to the
reference heading ψ_r = ψ_i ± ψ* (eq. 24; right, by the right-of-way rules, unless the left
turn is the one that opens the miss: see below), with ψ from the tangent to the intruder's
safety circle seen at range R (eq. 25):

    sin ψ / (1 + cos ψ) = tan(ψ/2) = D_safe / R,   so   ψ = 2 atan(D_safe / R),

scaled by the influence factor of the relative velocity, ψ* = ρ ψ (eq. 26). When the ownship
is out of the intruder's safety bound — the closest approach is behind it and the range is
opening beyond D_safe — it turns by ∓2ψ* (to ψ_i ∓ ψ*), which brings it back to its original
track along the mirror image of its first leg; on reaching the track it turns back to ψ_i.

**Turn direction, influence factor, turn lag.** The right turn unless the left is the one
that opens the miss; ρ = |V_r| / (2 |V_own|); and, with the pilot's smoother, the smallest
turn whose predicted miss reaches D_safe·margin (``harness.plan.dgg.geometry``).

**Holding the track.** The original track ψ_i and the hold that keeps the ownship on it
once back are ``harness.plan.dgg.track``'s.

**More than one conflict, more than once.** Every intruder in conflict within R becomes a
threat of the manoeuvre. The turn ψ' is the smallest whose predicted miss reaches
D_safe·margin against every threat at once (the minimum over their tracks); a conflict that
appears during the manoeuvre joins the threats and widens the turn, and one that appears
while returning or after the rejoin starts a new avoidance from the heading flown then,
always relative to the original track ψ_i. The turn back waits until every threat is clear
(``harness.plan.dgg.threats``: a lost track never ends an avoidance by itself).

**On final approach, go around.** An ownship that flies an approach (the pilot hands the
planner its runway) and is on final — within ``final_approach_m`` before the threshold (or
over the runway), within 1 km of the extended centreline and below ``go_around_below_m``
above the runway — does not turn off the centreline when a conflict appears: it goes
around (climb to the pattern altitude and fly the circuit, ``harness.pilots.approach``). The
planner then waits in its ``go_around`` phase until every threat is clear, and acts on later
conflicts with its turns again.
"""

import math
from dataclasses import dataclass, field, replace

import numpy as np

from harness.geometry import wrap_2pi, wrap_pi
from harness.plan.base import GoAround, HeadingTarget, Perception, Plan
from harness.plan.clearance import tau_s
from harness.plan.dgg.config import DGG_SPEC_ONLY, DggConfig
from harness.plan.dgg.geometry import (
    LEFT,
    RIGHT,
    HeadingProfileFn,
    choose_turn,
    dgg_heading_change,
    influence_factor,
    predicted_miss_m,
    rate_limited_course,
    wind_correction_rad,
)
from harness.plan.dgg.threats import Threats
from harness.plan.dgg.track import OriginalTrack, hold_offset_rad, turn_drift_m
from harness.plan.dgg.wind import WindEstimator
from harness.plan.route import FlightRoute
from harness.tracks.track import Track
from harness.world.runway import Runway
from harness.world.state import AircraftState

CRUISE = "cruise"  # on the original plan, no conflict acted on
AVOID = "avoid"  # turned away from the threats
RETURN = "return"  # heading back towards the original track
RESUME = "resume"  # back on the original track and heading
GO_AROUND = "go_around"  # a conflict on final approach: the approach abandoned
PHASES = (CRUISE, AVOID, RETURN, RESUME, GO_AROUND)
_FINAL_CROSS_M = 1000.0  # [m] on final: this close to the extended centreline
_MAX_TURN_DEG = 80.0  # the largest lag-corrected turn tried [deg]
_RIGHT_OF_WAY_DEG = 5.0  # the right turn is taken if no wider than the left by this [deg]
_HOLD_SETTLED_DEG = 2.0  # the hold starts once the course is this close to its target [deg]
_HOLD_DEADBAND_DEG = 0.25  # a smaller change of the correction is not flown [deg]
_HOLD_PERIOD_S = 2.0  # [s] the track hold re-checks the cross-track error this often


@dataclass
class DggPlanner:
    """The chapter 4 planner: a turn around every threat, then back to the track.

    Parameters
    ----------
    config : DggConfig
        Its parameters.
    heading_profile : HeadingProfileFn | None
        The smoother the pilot flies, for the turn-lag correction; None applies eq. (26) as
        printed.
    approach : Runway | None
        The runway the ownship flies an approach to, None without one.
    route : FlightRoute | None
        The pilot's waypoints: the original track is the leg active at each avoidance's
        start, and the track hold (``resume``) is where the pilot takes them back.
    """

    config: DggConfig = field(default_factory=DggConfig)
    heading_profile: HeadingProfileFn | None = None
    approach: Runway | None = None
    route: FlightRoute | None = None
    name: str = "dgg"
    phases: tuple[str, ...] = PHASES
    holding_phases: tuple[str, ...] = (RESUME,)
    phase: str = CRUISE
    psi_star_rad: float = 0.0
    rho: float = 1.0
    avoidances: int = 0
    go_arounds: int = 0
    _offset_rad: float = 0.0
    _side: float = RIGHT
    _largest_rad: float = 0.0
    _track: OriginalTrack = field(default_factory=OriginalTrack)
    _threats: Threats = field(init=False)
    _next_check_s: float = 0.0
    _estimate: WindEstimator = field(default_factory=WindEstimator)

    def __post_init__(self) -> None:
        self._threats = Threats(self.config.lost_track_margin_s)
        if self.route is not None:
            self._track = OriginalTrack(leg=self.route.leg)

    def hand_back(self, own: AircraftState) -> None:
        """The pilot flies its waypoints again: the next avoidance starts from ``cruise``
        against the leg active then."""
        self.phase = CRUISE
        self._offset_rad = 0.0
        self._threats.clear()
        self._track = OriginalTrack(leg=self.route.leg if self.route is not None else None)

    def update(self, own: AircraftState, perception: Perception) -> Plan | None:
        """Advance the manoeuvre's state machine; a new plan when the phase or turn changes."""
        # The steady wind, not the gust of the instant, sets the plans' crab and drift.
        own = self._estimate.update(own)
        self._track.note_start(own)
        tracks = {t.icao: t for t in perception.tracks}
        self._threats.refresh(own, tracks)
        new = self._threats.new_in_conflict(own, perception, tracks, self.config.detection_range_m)
        d_safe = perception.d_safe_m
        if self.phase == GO_AROUND:
            self._threats.add(own, new)
            if self._threats.all_clear(own, tracks, d_safe):
                self._threats.clear()
                self.phase = CRUISE
            return None
        if new and self.phase in (CRUISE, RESUME) and self._on_final(own):
            return self._go_around(own, new)
        if self.phase in (CRUISE, RETURN, RESUME):
            return self._start(own, perception, new) if new else self._maybe_rejoin(own)
        if new:
            return self._widen(own, perception, new)
        if self._threats.all_clear(own, tracks, d_safe):
            return self._turn_back(own)
        return self._maybe_widen(own, perception)

    def _on_final(self, own: AircraftState) -> bool:
        """On the final approach to the runway, low enough that a go-around beats a turn."""
        if self.approach is None or self.config.go_around_below_m <= 0.0:
            return False
        p = self.approach.locate(own.pos_enu_m, own.alt_msl_m)
        return (
            -self.config.final_approach_m <= p.along_m <= self.approach.length_m
            and abs(p.cross_m) <= _FINAL_CROSS_M
            and p.height_m <= self.config.go_around_below_m
        )

    def _go_around(self, own: AircraftState, new: list[tuple[Track, float]]) -> Plan:
        self._threats.add(own, new)
        self.phase = GO_AROUND
        self.go_arounds += 1
        names = ", ".join(f"{t.icao:06X} (τ = {tau:.1f} s)" for t, tau in new)
        reason = f"conflict on final approach with {names}"
        return Plan(own.t_s, GO_AROUND, GoAround(reason), note=f"{reason}: go around")

    def summary(self) -> dict[str, float | None]:
        """The largest turn ψ* [deg], the influence factor ρ of the first avoidance, and the
        numbers of avoidances and go-arounds."""
        go_arounds = float(self.go_arounds)
        if not self.avoidances:
            return {"psi_star_deg": None, "rho": None, "avoidances": 0.0, "go_arounds": go_arounds}
        return {
            "psi_star_deg": math.degrees(self._largest_rad),
            "rho": self.rho,
            "avoidances": float(self.avoidances),
            "go_arounds": go_arounds,
        }

    def _geometric_turn(
        self, own: AircraftState, perception: Perception, new: list[tuple[Track, float]]
    ) -> tuple[float, str]:
        """ψ* = margin·ρ·ψ (eqs. 25–26) of the closest new threat, and its note."""
        track, tau = min(new, key=lambda n: n[1])
        rng = float(np.linalg.norm(track.pos_enu_m[:2] - own.pos_enu_m[:2]))
        psi = dgg_heading_change(perception.d_safe_m, rng)  # eq. (25)
        rho = influence_factor(own.vel_enu_mps, track.vel_enu_mps)
        if not self.avoidances:
            self.rho = rho
        psi_star = self.config.margin * rho * psi  # eq. (26)
        note = (
            f"intruder {track.icao:06X} at {rng:.0f} m: ψ = {math.degrees(psi):.2f}°, "
            f"ρ = {rho:.3f}, ρψ = {math.degrees(rho * psi):.2f}° (τ = {tau:.1f} s)"
        )
        return psi_star, note

    def _start(
        self, own: AircraftState, perception: Perception, new: list[tuple[Track, float]]
    ) -> Plan:
        self._track.fix(own, self._estimate.course_rad)
        self._threats.add(own, new)
        psi_star, note = self._geometric_turn(own, perception, new)
        horizon = max(tau for _, tau in new)
        offset = self._chosen_turn(own, max(psi_star, 0.0), perception.d_safe_m, horizon,
                                   (RIGHT, LEFT))  # fmt: skip
        self.avoidances += 1
        self.phase = AVOID
        self._next_check_s = own.t_s + 1.0
        if offset == self._offset_rad and offset == 0.0:
            verb = "no turn opens the miss: hold the heading"
        else:
            verb = "turn right to ψ_i + ψ*" if offset >= 0.0 else "turn left to ψ_i − ψ*"
        return self._turn_to(own, offset, f"{note}: {verb}")

    def _widen(
        self, own: AircraftState, perception: Perception, new: list[tuple[Track, float]]
    ) -> Plan | None:
        """A further intruder came into conflict mid-manoeuvre: turn wider if it needs it."""
        self._threats.add(own, new)
        psi_star, note = self._geometric_turn(own, perception, new)
        wanted = max(psi_star, abs(self._offset_rad))
        horizon = max(tau for _, tau in new)
        wanted = self._chosen_turn(own, wanted, perception.d_safe_m, horizon, self._sides())
        if abs(wanted) - abs(self._offset_rad) < math.radians(0.5):
            return None
        return self._turn_to(own, wanted, f"{note}: widen the turn")

    def _sides(self) -> tuple[float, ...]:
        """The sides a wider turn may take: its own once the turn has one."""
        if self._offset_rad > 0.0:
            return (RIGHT,)
        if self._offset_rad < 0.0:
            return (LEFT,)
        return (RIGHT, LEFT)

    def _chosen_turn(
        self,
        own: AircraftState,
        psi_star: float,
        d_safe_m: float,
        tau_s: float,
        sides: tuple[float, ...],
    ) -> float:
        """The signed offset from ψ_i [rad] (positive right) of the turn to fly: on each of
        ``sides``, the smallest magnitude ≥ ``psi_star`` [rad] predicted to miss every threat
        by D_safe·margin (only ``psi_star`` itself without a smoother), then the side by the
        rule of the module docstring; the present offset when no turn beats holding it."""
        horizon = 1.5 * max(tau_s, 1.0)
        need = d_safe_m * self.config.margin
        tracks = self._threats.tracks()
        rate = self.config.max_heading_rate_radps
        profile = self.heading_profile or rate_limited_course

        def miss(offset: float) -> float:
            course = profile(own, self._heading_change(own, offset), rate)
            return min(predicted_miss_m(own, tr, course, horizon) for tr in tracks)

        if self.heading_profile is None:
            magnitudes = [psi_star]
        else:
            # The predicted miss is not monotonic in ψ': a larger step gets a longer
            # settling time (eq. 37, roll limits) and so a slower start. Scan upwards in 1°
            # steps and take the first that suffices, or the best when none does.
            first = math.ceil(math.degrees(psi_star)) + 1.0
            scan = np.arange(first, _MAX_TURN_DEG + 1.0, 1.0)
            magnitudes = [psi_star, *(math.radians(float(d)) for d in scan)]
        right_of_way = math.radians(_RIGHT_OF_WAY_DEG)
        return choose_turn(miss, magnitudes, sides, need, self._offset_rad, right_of_way)

    def _maybe_widen(self, own: AircraftState, perception: Perception) -> Plan | None:
        """Re-check the turn once a second while closing: when a threat's track has
        changed (it sped up, say), the turn widens to keep the predicted miss at D_safe."""
        if self.heading_profile is None or own.t_s + 1e-9 < self._next_check_s:
            return None
        self._next_check_s = own.t_s + 1.0
        taus = [tau_s(own, tr) for tr in self._threats.visible_tracks(perception)]
        taus = [t for t in taus if t > 0.0]
        if not taus:
            return None
        wider = self._chosen_turn(
            own, abs(self._offset_rad), perception.d_safe_m, max(taus), self._sides()
        )
        if abs(wider) - abs(self._offset_rad) < math.radians(0.5):
            return None
        return self._turn_to(
            own,
            wider,
            f"a threat's track changed: widen the turn to ψ* = {math.degrees(wider):.2f}°",
        )

    def _turn_back(self, own: AircraftState) -> Plan:
        self.phase = RETURN
        self._threats.clear()
        self.psi_star_rad = psi_star = self._offset_rad
        self._side = RIGHT if psi_star >= 0.0 else LEFT
        return self._turn_to(
            own,
            -psi_star,
            f"out of every threat's safety bound: turn by {-2 * math.degrees(psi_star):.2f}°"
            f" (−2ψ*)",
        )

    def _maybe_rejoin(self, own: AircraftState) -> Plan | None:
        if self.phase == RESUME:
            return self._hold_track(own)
        if self.phase != RETURN:
            return None
        # Lead the last turn by the cross-track distance the turn itself covers, so that it
        # ends on the track rather than beyond it.
        away = self._side * self.cross_track_m(own)
        if away > self._rejoin_lead_m(own) + self.config.rejoin_tolerance_m:
            return None
        self.phase = RESUME
        self._next_check_s = own.t_s + _HOLD_PERIOD_S
        return self._turn_to(own, 0.0, "back on the original track: turn back to ψ_i")

    def _hold_track(self, own: AircraftState) -> Plan | None:
        """Back on the track, keep it: every ``_HOLD_PERIOD_S``, once the last turn has
        settled, the course ψ_i + ``harness.plan.dgg.track.hold_offset_rad``."""
        if own.t_s + 1e-9 < self._next_check_s:
            return None
        self._next_check_s = own.t_s + _HOLD_PERIOD_S
        # Wait until the last turn has settled onto its course: the lead of the rejoin
        # already counts on the turn to take the remaining cross-track distance out.
        target = self.original_heading_rad + self._offset_rad
        course_error = wrap_pi(self._estimate.course_rad - target)
        if abs(course_error) > math.radians(_HOLD_SETTLED_DEG):
            return None
        x = self.cross_track_m(own)
        offset = hold_offset_rad(x, own.ground_speed_mps)
        if abs(offset - self._offset_rad) < math.radians(_HOLD_DEADBAND_DEG):
            return None
        plan = self._turn_to(
            own,
            offset,
            f"{x:.0f} m right of the original track: hold it with ψ_i "
            f"{'+' if offset >= 0.0 else '−'} {abs(math.degrees(offset)):.2f}°",
        )
        # A correction of the hold re-aims the plan in force (the turn back to ψ_i): flown
        # and logged, counted apart from the decisions (Plan.revises).
        return replace(plan, revises=True)

    def _rejoin_lead_m(self, own: AircraftState) -> float:
        """Cross-track distance covered by the final turn, from now [m]."""
        psi_i = self.original_heading_rad
        if self.heading_profile is None:
            # A turn at the maximum heading rate: (V/ω)(1 − cos Δψ).
            change = wrap_pi(psi_i - own.course_rad)
            v = own.ground_speed_mps
            return (v / self.config.max_heading_rate_radps) * (1.0 - math.cos(change))
        # The final turn goes from the return heading ψ_i − ψ* back to ψ_i.
        rate = self.config.max_heading_rate_radps
        profile = self.heading_profile(own, self._heading_change(own, 0.0), rate)
        return self._side * turn_drift_m(own, psi_i, profile)

    def cross_track_m(self, own: AircraftState) -> float:
        """Signed distance right of the original track [m] (0 before any avoidance)."""
        return self._track.cross_track_m(own)

    @property
    def original_heading_rad(self) -> float:
        """ψ_i, the heading before the first avoidance [rad] (0 before it)."""
        return self._track.heading_rad

    def _heading_target_rad(self, own: AircraftState, offset_rad: float) -> float:
        """The heading [rad] that flies the course ψ_i + ``offset_rad`` in the ownship's
        wind (ψ_i and the offsets are courses over ground; the pilot flies headings)."""
        course = self.original_heading_rad + offset_rad
        return course + wind_correction_rad(course, own)

    def _heading_change(self, own: AircraftState, offset_rad: float) -> float:
        """The heading change [rad] from the present target to the course offset."""
        now = self._heading_target_rad(own, self._offset_rad)
        return wrap_pi(self._heading_target_rad(own, offset_rad) - now)

    def _turn_to(self, own: AircraftState, offset_rad: float, note: str) -> Plan:
        """A plan to the course ψ_i + ``offset_rad`` (positive right), as a heading."""
        t_s = own.t_s
        self._offset_rad = offset_rad
        if self.phase == AVOID:
            self.psi_star_rad = offset_rad
            self._largest_rad = max(self._largest_rad, abs(offset_rad))
        return Plan(
            t_s=t_s,
            phase=self.phase,
            target=HeadingTarget(
                wrap_2pi(self._heading_target_rad(own, offset_rad)),
                self.config.max_heading_rate_radps,
            ),
            note=note,
        )


__all__ = [
    "AVOID",
    "CRUISE",
    "DGG_SPEC_ONLY",
    "GO_AROUND",
    "LEFT",
    "PHASES",
    "RESUME",
    "RETURN",
    "RIGHT",
    "DggConfig",
    "DggPlanner",
    "HeadingProfileFn",
    "dgg_heading_change",
    "influence_factor",
    "predicted_miss_m",
]
