"""What a learned policy may command, and the plans that fly it.

Two action spaces (``action=``):

- ``"continuous"``: ``Box([-1, -1], [1, 1])``, ``[turn, climb]``. ``turn`` × the pilot's
  heading-rate bound × the decision period is the change of the heading target at this
  decision (right positive): −1 or +1 held turns at the bound, 0 holds the heading target.
  ``climb`` × ``max_vertical_speed_mps`` is the vertical speed flown from this decision on
  (up positive), until a decision changes it: 0 holds the present altitude.
- ``"acas_xu"``: ``Discrete(5)``, ACAS Xu's five horizontal advisories in its order —
  0 COC (clear of conflict: back to the route, its line at up to 30° of intercept and its
  altitude), 1 WL and 2 WR (weak left / right, 1.5°/s), 3 SL and 4 SR (strong left / right,
  3°/s); a turn's rate is capped at the pilot's heading-rate bound and the altitude held.

A decision that changes the heading and the vertical speed at once is flown as two plans,
the heading's at the decision and the altitude's at the next sense tick (a plan names one
target; the other axis keeps its reference). A decision that changes neither sends none.
"""

import math
from dataclasses import dataclass
from enum import IntEnum
from typing import Literal

import numpy as np

from harness.geometry import wrap_2pi, wrap_pi
from harness.plan.base import AltitudeProfile, HeadingTarget, PlanTarget
from harness.plan.route import Route
from harness.world.state import AircraftState

ActionKind = Literal["continuous", "acas_xu"]
WEAK_RATE_RADPS = math.radians(1.5)  # ACAS Xu's weak turn advisories [rad/s]
STRONG_RATE_RADPS = math.radians(3.0)  # ACAS Xu's strong turn advisories [rad/s]
_HEADING_EPS_RAD = math.radians(0.05)  # a smaller change of heading target sends no plan
_VS_EPS_MPS = 0.05  # a smaller change of vertical speed sends no plan
_COC_REAIM_RAD = math.radians(0.5)  # COC re-aims its intercept by more than this
PROFILE_S = 60.0  # [s] how far ahead a vertical-speed command's altitude profile runs


class Advisory(IntEnum):
    """ACAS Xu's horizontal advisories, in its order."""

    COC = 0
    WL = 1
    WR = 2
    SL = 3
    SR = 4


@dataclass(frozen=True)
class Command:
    """One decision in physical units.

    Attributes
    ----------
    turn_rad : float
        Change of the heading target at this decision, right positive [rad].
    vertical_speed_mps : float
        Vertical speed until the next decision, up positive [m/s].
    to_route : bool
        COC: steer back to the route instead (``turn_rad`` and ``vertical_speed_mps`` unused).
    effort : float
        The decision's control effort for the reward, in [0, 2]: the turn and the vertical
        speed as fractions of their bounds.
    """

    turn_rad: float
    vertical_speed_mps: float
    to_route: bool = False
    effort: float = 0.0


def decode(
    action: object,
    kind: ActionKind,
    period_s: float,
    max_rate_radps: float,
    max_vertical_speed_mps: float,
) -> Command:
    """The command of an action of space ``kind``.

    Raises
    ------
    ValueError
        An action outside its space (a Box action of the wrong shape, a non-finite value, an
        advisory outside 0–4).
    """
    if kind == "acas_xu":
        arr = np.asarray(action)
        a = int(arr.item()) if arr.size == 1 and np.issubdtype(arr.dtype, np.integer) else -1
        if not 0 <= a <= 4:
            raise ValueError(f"an ACAS Xu advisory is 0–4 (COC, WL, WR, SL, SR), got {action!r}")
        adv = Advisory(a)
        if adv == Advisory.COC:
            return Command(0.0, 0.0, to_route=True)
        rate = WEAK_RATE_RADPS if adv in (Advisory.WL, Advisory.WR) else STRONG_RATE_RADPS
        rate = min(rate, max_rate_radps)
        sign = -1.0 if adv in (Advisory.WL, Advisory.SL) else 1.0
        return Command(sign * rate * period_s, 0.0, effort=rate / STRONG_RATE_RADPS)
    x = np.asarray(action, dtype=float).reshape(-1)
    if x.shape != (2,) or not np.all(np.isfinite(x)):
        raise ValueError(f"a continuous action is [turn, climb] in [-1, 1], got {action!r}")
    turn, climb = (float(v) for v in np.clip(x, -1.0, 1.0))
    return Command(
        turn * max_rate_radps * period_s,
        climb * max_vertical_speed_mps,
        effort=abs(turn) + abs(climb),
    )


class CommandFlier:
    """Turns each decision's :class:`Command` into the plan targets that fly it, keeping
    the heading target and vertical speed in force."""

    def __init__(
        self, start: AircraftState, max_rate_radps: float, max_vertical_speed_mps: float
    ) -> None:
        self.route = Route.of(start)
        self.heading_rad = start.heading_rad
        self.vertical_speed_mps = 0.0
        self.max_rate_radps = max_rate_radps
        self.max_vertical_speed_mps = max_vertical_speed_mps
        self._to_route = False
        self._profile_s = -math.inf  # when the vertical-speed profile in force was sent

    def targets(self, own: AircraftState, cmd: Command) -> list[PlanTarget]:
        """The targets of this decision, in the order they should be sent."""
        out: list[PlanTarget] = []
        if cmd.to_route:
            course = self.route.intercept_course_rad(own)
            if not self._to_route or abs(wrap_pi(course - self.heading_rad)) > _COC_REAIM_RAD:
                self.heading_rad = course
                out.append(HeadingTarget(course, self.max_rate_radps))
            dz = self.route.altitude_m - own.alt_msl_m
            if not self._to_route and abs(dz) > 1.0:
                rate = 0.5 * self.max_vertical_speed_mps
                t, h = own.t_s, own.alt_msl_m
                out.append(AltitudeProfile(((t, h), (t + abs(dz) / rate, self.route.altitude_m))))
            self.vertical_speed_mps = 0.0
            self._to_route = True
            return out
        self._to_route = False
        if abs(cmd.turn_rad) > _HEADING_EPS_RAD:
            self.heading_rad = wrap_2pi(self.heading_rad + cmd.turn_rad)
            out.append(HeadingTarget(self.heading_rad, self.max_rate_radps))
        vs, t, h = cmd.vertical_speed_mps, own.t_s, own.alt_msl_m
        changed = abs(vs - self.vertical_speed_mps) > _VS_EPS_MPS
        # A climb or descent is sent for PROFILE_S ahead and renewed half way through.
        renew = abs(vs) > _VS_EPS_MPS and t - self._profile_s >= 0.5 * PROFILE_S
        if changed or renew:
            self.vertical_speed_mps = vs
            self._profile_s = t
            climbing = abs(vs) > _VS_EPS_MPS
            knots = ((t, h), (t + PROFILE_S, h + vs * PROFILE_S)) if climbing else ((t, h),)
            out.append(AltitudeProfile(knots))
        return out
