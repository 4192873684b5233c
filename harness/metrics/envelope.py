"""An aircraft's operating limits held against a run's control summary.

The limits are the model's own (``aircraft/<model>/limits.yaml``: surfaces and throttle, and
the state bounds on pitch, pitch rate, roll and roll rate; the RCAM's from GARTEUR/TP-088-3
and the thesis's Table 6.1). A run keeps them when no command was clipped at a stop and every
state bound held; the tracking bounds of a scenario's ``expect:`` block are its own, tighter
matter.
"""

import math
from collections.abc import Mapping
from typing import Any

from harness.world.limits import AircraftLimits

_DEG = 180.0 / math.pi


def envelope_breaches(control: Mapping[str, Any], limits: AircraftLimits) -> tuple[str, ...]:
    """What a run's control summary shows past the aircraft's limits (empty: none).

    Parameters
    ----------
    control : Mapping[str, Any]
        One aircraft's ``ControlSummary`` in its JSON form (``RunSummary.to_json()["control"]``).
    limits : AircraftLimits
        The aircraft's limits (:func:`harness.world.limits.load_limits`).

    Returns
    -------
    tuple[str, ...]
        One line per bound passed, naming the quantity, its value and the bound.
    """
    out = []

    def over(name: str, value: Any, bound: float, unit: str, sign: int = 1) -> None:
        if value is not None and math.isfinite(value) and sign * value > sign * bound:
            out.append(f"{name} {value:.3g}{unit} (limit {bound:.3g}{unit})")

    sat = control.get("saturated_fraction")
    if sat is not None and math.isfinite(sat) and sat > 0.0:
        out.append(f"a command at its stop in {100 * sat:.2g} % of the ticks (limit 0)")
    over("pitch", control.get("pitch_max_deg"), limits.pitch_max_rad * _DEG, "°")
    over("pitch", control.get("pitch_min_deg"), limits.pitch_min_rad * _DEG, "°", -1)
    over("pitch rate", control.get("pitch_rate_max_dps"), limits.pitch_rate_max_rps * _DEG, "°/s")
    over("roll", control.get("roll_max_deg"), limits.roll_max_rad * _DEG, "°")
    over("roll rate", control.get("roll_rate_max_dps"), limits.roll_rate_max_rps * _DEG, "°/s")
    return tuple(out)
