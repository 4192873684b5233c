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

**Turn direction.** The thesis always turns right: its encounters are head-on, where the
right turn opens the miss as well as the left. An intruder that would pass a little to the
ownship's right (chapter 4 scenario 1 with the intruder's heading turned by −6°: unavoided
miss 1808 m, just inside D_safe) is the counter-example: turning right crosses its path, and
the 80° right turn flown as printed ended at 1393 m, closer than with no avoidance. So the
planner predicts both turns (with the smoother below, or a turn at the heading-rate bound
without one) and takes the right one if it reaches D_safe·margin with a turn at most
``_RIGHT_OF_WAY_DEG`` wider than the left's, else the left one; when neither reaches it,
the side with the larger predicted miss, and no turn at all when even that predicts less
than holding the present heading. A turn widened later stays on its side.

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
takes, on each side, the smallest ψ' ≥ ρψ (in whole degrees, at most 80°) whose predicted
miss distance reaches D_safe·margin, or the best one when none does.

**Holding the track.** The original track is the route the ownship started on (its first
position and course) when it is still on it at the first avoidance — within 3° of that
course and 1 km of that line — else the low-passed course flown then, from where it is.
Back on it, the heading ψ_i alone leaves every drift a gust or turbulence puts across the
track in place (in light and moderate turbulence chapter 4 scenario 1 ended 246–388 m off
it); so once the last turn has settled the planner re-checks the cross-track error x every
2 s and flies the course ψ_i − atan(x / L), L the distance of 30 s of flight (the bearing
of a point that far ahead on the track, as carrot chasing), at most 10° off ψ_i.

**More than one conflict, more than once.** Every intruder in conflict within R becomes a
threat of the manoeuvre. The turn ψ' is the smallest whose predicted miss reaches
D_safe·margin against every threat at once (the minimum over their tracks); a conflict that
appears during the manoeuvre joins the threats and widens the turn, and one that appears
while returning or after the rejoin starts a new avoidance from the heading flown then,
always relative to the original track ψ_i. The turn back waits until every threat is clear;
a threat whose track has dropped out counts as clear only once its last predicted closest
approach is ``lost_track_margin_s`` behind and its track, extrapolated, is beyond D_safe and
opening — losing a track never ends an avoidance by itself.

**On final approach, go around.** An ownship that flies an approach (the pilot hands the
planner its runway) and is on final — within ``final_approach_m`` before the threshold (or
over the runway), within 1 km of the extended centreline and below ``go_around_below_m``
above the runway — does not turn off the centreline when a conflict appears: it goes
around (climb to the pattern altitude and fly the circuit, ``harness.pilots.approach``). The
planner then waits in its ``go_around`` phase until every threat is clear, and acts on later
conflicts with its turns again.
"""

import math
from dataclasses import dataclass, field

import numpy as np

from harness.geometry import wrap_2pi, wrap_pi
from harness.plan.base import GoAround, HeadingTarget, Perception, Plan
from harness.plan.dgg_geometry import (
    LEFT,
    RIGHT,
    HeadingProfileFn,
    air_speed_h_mps,
    choose_turn,
    clear_of,
    dgg_heading_change,
    influence_factor,
    predicted_miss_m,
    rate_limited_course,
    tau_s,
    wind_correction_rad,
)
from harness.plan.wind import WindEstimator
from harness.scenario.planners import DggSpec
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
_ON_ROUTE_DEG = 3.0  # within this of its first course, the ownship is on its route [deg]
_ON_ROUTE_M = 1000.0  # [m] within this of its first line, the ownship is on its route
_HOLD_LOOKAHEAD_S = 30.0  # [s] the track hold aims this far ahead along the original track
_HOLD_MAX_DEG = 10.0  # the track hold's largest course correction [deg]
_HOLD_SETTLED_DEG = 2.0  # the hold starts once the course is this close to its target [deg]
_HOLD_DEADBAND_DEG = 0.25  # a smaller change of the correction is not flown [deg]
_HOLD_PERIOD_S = 2.0  # [s] the track hold re-checks the cross-track error this often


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
    lost_track_margin_s : float
        How long past its last predicted closest approach a threat whose track was lost
        is still avoided [s].
    go_around_below_m : float
        On final approach below this height above the runway, a conflict means a go-around
        instead of a turn [m] (0: never).
    final_approach_m : float
        How far before the threshold the final approach begins [m].
    """

    detection_range_m: float = 10000.0
    max_heading_rate_radps: float = math.radians(2.0)
    rejoin_tolerance_m: float = 50.0
    margin: float = 1.0
    lost_track_margin_s: float = 10.0
    go_around_below_m: float = 300.0
    final_approach_m: float = 10000.0

    @classmethod
    def from_spec(cls, spec: DggSpec, max_heading_rate_radps: float) -> "DggConfig":
        """The configuration of a scenario's ``planner: {type: dgg}`` section (every field
        but ``type`` and ``lag_correction``, which picks the planner's predictor), with the
        pilot's heading-rate bound [rad/s]."""
        fields = spec.model_dump(exclude=set(DGG_SPEC_ONLY))
        return cls(max_heading_rate_radps=max_heading_rate_radps, **fields)


DGG_SPEC_ONLY = ("type", "lag_correction")
"""Fields of the scenario's DGG section that are not :class:`DggConfig`'s."""


@dataclass
class _Threat:
    """An intruder the manoeuvre avoids: its last track and predicted closest approach."""

    track: Track
    t_cpa_s: float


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
    """

    config: DggConfig = field(default_factory=DggConfig)
    heading_profile: HeadingProfileFn | None = None
    approach: Runway | None = None
    name: str = "dgg"
    phases: tuple[str, ...] = PHASES
    phase: str = CRUISE
    psi_star_rad: float = 0.0
    rho: float = 1.0
    avoidances: int = 0
    go_arounds: int = 0
    _offset_rad: float = 0.0
    _side: float = RIGHT
    _largest_rad: float = 0.0
    _psi_i: float | None = None
    _track_origin: np.ndarray | None = None
    _route: tuple[np.ndarray, float] | None = None  # start position [m] and course [rad]
    _threats: dict[int, _Threat] = field(default_factory=dict)
    _next_check_s: float = 0.0
    _estimate: WindEstimator = field(default_factory=WindEstimator)

    def update(self, own: AircraftState, perception: Perception) -> Plan | None:
        """Advance the manoeuvre's state machine; a new plan when the phase or turn changes."""
        # The steady wind, not the gust of the instant, sets the plans' crab and drift.
        own = self._estimate.update(own)
        if self._route is None:
            self._route = (np.array(own.pos_enu_m[:2], dtype=float), own.course_rad)
        tracks = {t.icao: t for t in perception.tracks}
        for icao, threat in self._threats.items():
            if icao in tracks:
                threat.track = tracks[icao]
                tau = tau_s(own, tracks[icao])
                if tau > 0.0:
                    threat.t_cpa_s = own.t_s + tau
        new = self._new_threats(own, perception, tracks)
        d_safe = perception.d_safe_m
        if self.phase == GO_AROUND:
            for track, tau in new:
                self._threats[track.icao] = _Threat(track, own.t_s + tau)
            if all(self._threatclear_of(own, icao, tracks, d_safe) for icao in self._threats):
                self._threats.clear()
                self.phase = CRUISE
            return None
        if new and self.phase in (CRUISE, RESUME) and self._on_final(own):
            return self._go_around(own, new)
        if self.phase in (CRUISE, RETURN, RESUME):
            return self._start(own, perception, new) if new else self._maybe_rejoin(own)
        if new:
            return self._widen(own, perception, new)
        if all(self._threatclear_of(own, icao, tracks, d_safe) for icao in self._threats):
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
        for track, tau in new:
            self._threats[track.icao] = _Threat(track, own.t_s + tau)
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

    def _new_threats(
        self, own: AircraftState, perception: Perception, tracks: dict[int, Track]
    ) -> list[tuple[Track, float]]:
        """Intruders newly in conflict within R, with their time to the CPA [s]."""
        out = []
        for c in perception.conflicts:
            track = tracks.get(c.icao)
            if track is None or c.icao in self._threats:
                continue
            rng = float(np.linalg.norm(track.pos_enu_m[:2] - own.pos_enu_m[:2]))
            if rng <= self.config.detection_range_m:
                out.append((track, c.tau_s))
        return out

    def _threatclear_of(
        self, own: AircraftState, icao: int, tracks: dict[int, Track], d_safe_m: float
    ) -> bool:
        threat = self._threats[icao]
        if icao in tracks:
            return clear_of(own, tracks[icao], d_safe_m)
        # A lost track: keep avoiding until its predicted CPA is well behind.
        if own.t_s < threat.t_cpa_s + self.config.lost_track_margin_s:
            return False
        t = threat.track
        extrapolated = t.pos_enu_m + t.vel_enu_mps * (own.t_s - t.t_s)
        ghost = Track(t.icao, t.callsign, own.t_s, extrapolated, t.vel_enu_mps, t.cov,
                      t.last_update_s, t.n_updates)  # fmt: skip
        return clear_of(own, ghost, d_safe_m)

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
        if self._psi_i is None:
            self._psi_i, self._track_origin = self._original_track(own)
        for track, tau in new:
            self._threats[track.icao] = _Threat(track, own.t_s + tau)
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
        for track, tau in new:
            self._threats[track.icao] = _Threat(track, own.t_s + tau)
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
        tracks = [t.track for t in self._threats.values()]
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
        visible = {t.icao for t in perception.tracks}
        taus = [tau_s(own, th.track) for i, th in self._threats.items() if i in visible]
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
        """Back on the track, keep it: the course ψ_i − atan(x / L), with x the cross-track
        error and L the distance ``_HOLD_LOOKAHEAD_S`` of flight ahead (the bearing of a
        point that far ahead on the original track, as carrot chasing), bounded by
        ``_HOLD_MAX_DEG``. Without it the heading ψ_i alone leaves every drift a gust or
        turbulence puts across the track in place."""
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
        lookahead_m = _HOLD_LOOKAHEAD_S * max(own.ground_speed_mps, 1.0)
        bound = math.radians(_HOLD_MAX_DEG)
        offset = min(max(-math.atan2(x, lookahead_m), -bound), bound)
        if abs(offset - self._offset_rad) < math.radians(_HOLD_DEADBAND_DEG):
            return None
        return self._turn_to(
            own,
            offset,
            f"{x:.0f} m right of the original track: hold it with ψ_i "
            f"{'+' if offset >= 0.0 else '−'} {abs(math.degrees(offset)):.2f}°",
        )

    def _rejoin_lead_m(self, own: AircraftState) -> float:
        """Cross-track distance covered by the final turn, from now [m]."""
        psi_i = self.original_heading_rad
        change = wrap_pi(psi_i - own.course_rad)
        v = own.ground_speed_mps
        if self.heading_profile is None:
            # A turn at the maximum heading rate: (V/ω)(1 − cos Δψ).
            return (v / self.config.max_heading_rate_radps) * (1.0 - math.cos(change))
        step = 0.25
        t = own.t_s + np.arange(0.0, 600.0, step)
        # The final turn goes from the return heading ψ_i − ψ* back to ψ_i; the profile is
        # the track through the air, and the wind adds its own drift across the track.
        rate = self.config.max_heading_rate_radps
        course = self.heading_profile(own, self._heading_change(own, 0.0), rate)(t)
        v_air, w = air_speed_h_mps(own), own.wind_mps
        right = np.array([math.cos(psi_i), -math.sin(psi_i)])
        vel = np.stack([v_air * np.sin(course) + w[0], v_air * np.cos(course) + w[1]], axis=1)
        # Only the turn's own drift: relative to the velocity it ends on (along the track in
        # calm air or a steady wind), so a wind estimate off by a little does not add its
        # error times the whole horizon.
        across = -((vel - vel[-1]) @ right) * step  # towards the track from the right
        return self._side * float(np.sum(across))

    def _original_track(self, own: AircraftState) -> tuple[float, np.ndarray]:
        """ψ_i [rad] and a point of the original track [m], when the first avoidance starts.

        The route the ownship started on (its first position and course), while it is
        still on it — within ``_ON_ROUTE_DEG`` of its course and ``_ON_ROUTE_M`` of its
        line: the drift gusts and turbulence add before the conflict is then taken out
        too, and the rejoin ends on the route rather than on a line beside it. Otherwise
        (the ownship has turned since) the course flown until now, low-passed, from here.
        """
        low_passed = self._estimate.course_rad
        here = np.array(own.pos_enu_m[:2], dtype=float)
        if self._route is not None:
            start, course = self._route
            right = np.array([math.cos(course), -math.sin(course)])
            off_m = float((here - start) @ right)
            off_rad = wrap_pi(low_passed - course)
            if abs(off_rad) <= math.radians(_ON_ROUTE_DEG) and abs(off_m) <= _ON_ROUTE_M:
                return course, start
        return low_passed, here

    def cross_track_m(self, own: AircraftState) -> float:
        """Signed distance right of the original track [m] (0 before any avoidance)."""
        if self._track_origin is None:
            return 0.0
        psi_i = self.original_heading_rad
        d = np.asarray(own.pos_enu_m[:2]) - self._track_origin
        along = np.array([math.sin(psi_i), math.cos(psi_i)])
        right = np.array([along[1], -along[0]])
        return float(d @ right)

    @property
    def original_heading_rad(self) -> float:
        """ψ_i, the heading before the first avoidance [rad] (0 before it)."""
        return self._psi_i if self._psi_i is not None else 0.0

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
