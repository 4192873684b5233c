"""The environment's reward, from the true states (the agent never sees them; the reward
and ``info`` may).

Between two decisions the reward sums, at each sense tick (``dt`` its period [s]):

- ``lowc``: −``w_lowc`` × ``dt`` while any intruder is inside DO-365 well clear
  (:func:`harness.metrics.wellclear.assess`; −``w_lowc`` per second of loss);
- ``nmac``: −``w_nmac`` once, at the tick an NMAC with an intruder begins (500 ft
  horizontally and 100 ft vertically at once);
- ``deviation``: −``w_deviation`` × ``dt`` × (|cross-track| / 100 m + |altitude offset| /
  30 m) from the route (the scales at which the campaign report counts time off the route);

and at each decision:

- ``effort``: −``w_effort`` × the decision's effort (turn and vertical speed as fractions of
  their bounds, :class:`harness.gym.actions.Command`).
"""

from dataclasses import dataclass, field

import numpy as np

from harness.metrics.separation import NMAC_HORIZONTAL_M, NMAC_VERTICAL_M
from harness.metrics.wellclear import assess
from harness.plan.route import Route
from harness.world.state import AircraftState

OFF_ROUTE_HORIZONTAL_M = 100.0  # [m] the deviation's horizontal scale
OFF_ROUTE_VERTICAL_M = 30.0  # [m] its vertical scale


@dataclass(frozen=True)
class RewardWeights:
    """The weights of the reward's terms (see the module docstring).

    Attributes
    ----------
    lowc : float
        Per second of loss of DO-365 well clear [1/s].
    nmac : float
        Per NMAC.
    deviation : float
        Per second at one scale unit off the route [1/s].
    effort : float
        Per unit of decision effort.
    """

    lowc: float = 1.0
    nmac: float = 100.0
    deviation: float = 0.01
    effort: float = 0.1


@dataclass
class RewardMeter:
    """Accumulates the reward's terms over the sense ticks between decisions."""

    weights: RewardWeights
    route: Route
    ownship: str
    terms: dict[str, float] = field(default_factory=dict)
    _in_nmac: set[str] = field(default_factory=set)
    _last_t: float | None = None

    def start_step(self, effort: float) -> None:
        """Begin a step with its decision's effort."""
        self.terms = {"lowc": 0.0, "nmac": 0.0, "deviation": 0.0,
                      "effort": -self.weights.effort * effort}  # fmt: skip

    def tick(self, t_s: float, states: dict[str, AircraftState]) -> dict[str, float | bool | str]:
        """Add one sense tick's terms; returns the DO-365 quantities of the intruder nearest
        horizontally (``info``)."""
        dt = 0.0 if self._last_t is None else max(0.0, t_s - self._last_t)
        self._last_t = t_s
        own = states[self.ownship]
        others = [(aid, s) for aid, s in states.items() if aid != self.ownship]
        x = self.route.cross_track_m(own)
        dz = own.alt_msl_m - self.route.altitude_m
        off = abs(x) / OFF_ROUTE_HORIZONTAL_M + abs(dz) / OFF_ROUTE_VERTICAL_M
        self.terms["deviation"] -= self.weights.deviation * dt * off
        info: dict[str, float | bool | str] = {"cross_track_m": x, "altitude_offset_m": dz}
        if not others:
            return info
        p_own = np.asarray(own.pos_enu_m, dtype=float)
        v_own = np.asarray(own.vel_enu_mps, dtype=float)
        rel_p = np.array([s.pos_enu_m for _, s in others], dtype=float) - p_own
        rel_v = np.array([s.vel_enu_mps for _, s in others], dtype=float) - v_own
        wc = assess(rel_p, rel_v)
        if bool(wc.loss.any()):
            self.terms["lowc"] -= self.weights.lowc * dt
        for i, (aid, _) in enumerate(others):
            nmac = wc.horizontal_m[i] < NMAC_HORIZONTAL_M and wc.vertical_m[i] < NMAC_VERTICAL_M
            if nmac and aid not in self._in_nmac:
                self.terms["nmac"] -= self.weights.nmac
                self._in_nmac.add(aid)
            elif not nmac:
                self._in_nmac.discard(aid)
        k = int(np.argmin(wc.horizontal_m))
        info.update(
            {
                "lowc": bool(wc.loss.any()),
                "nmac": bool(self._in_nmac),
                "nearest": others[k][0],
                "horizontal_m": float(wc.horizontal_m[k]),
                "vertical_m": float(wc.vertical_m[k]),
                "tau_mod_s": float(wc.tau_mod_s[k]),
                "hmd_m": float(wc.hmd_m[k]),
                "t_cpa_s": float(wc.t_cpa_s[k]),
            }
        )
        return info

    @property
    def total(self) -> float:
        """The step's reward so far."""
        return float(sum(self.terms.values()))
