"""The flare figures docs/flight-control.md and docs/planning-bbo.md quote, from the flare law
and the approach's defaults: the RCAM at 80 m/s on a 3° glide path, flaring from 15 m to
0.5 m/s, aimed at the default aim point 300 m beyond the threshold."""

import math
from pathlib import Path

from harness.pilots.approach import flare_float_m
from harness.scenario.energy import ApproachSpec
from harness.scenario.runway import RunwaySpec

DOCS = Path(__file__).resolve().parents[2] / "docs"
V = 80.0  # [m/s] the RCAM's approach speed in chapters 5 and 6


def _flare() -> dict[str, float]:
    spec = ApproachSpec(runway="09")
    aim = RunwaySpec.model_fields["aim_point_m"].default
    tan_gs = math.tan(math.radians(spec.glide_slope_deg))
    h_f, sink_td = spec.flare_height_m, spec.touchdown_sink_rate_mps
    tau = h_f / (V * tan_gs - sink_td)
    h0 = sink_td * tau
    duration = tau * math.log((h_f + h0) / h0)
    float_m = flare_float_m(V, tan_gs, h_f, sink_td)
    meets = aim - float_m  # where the glide path meets the runway's plane, from the threshold
    start = meets - h_f / tan_gs  # where the flare begins
    t_threshold = -start / V
    return {
        "tau_s": tau,
        "duration_s": duration,
        "float_m": float_m,
        "meets_before_threshold_m": -meets,
        "height_at_threshold_m": (h_f + h0) * math.exp(-t_threshold / tau) - h0,
    }


def test_the_flare_figures_the_pages_quote() -> None:
    f = _flare()
    assert round(f["tau_s"], 2) == 4.06
    assert round(f["duration_s"], 1) == 8.6
    assert abs(f["float_m"] - 400.0) < 15.0  # "about 400 m"
    assert abs(f["meets_before_threshold_m"] - 100.0) < 15.0  # "about 100 m before"
    assert abs(f["height_at_threshold_m"] - 3.0) < 0.5  # "about 3 m up"
    control = (DOCS / "flight-control.md").read_text(encoding="utf-8")
    assert "τ = 4.06 s, 8.6 s, about 400 m" in control
    assert (
        "100 m before the threshold at 80 m/s, and the wheels cross the threshold about 3 m up"
        in (" ".join(control.split()))
    )
    bbo = " ".join((DOCS / "planning-bbo.md").read_text(encoding="utf-8").split())
    assert "τ = 4.06 s, to 0.5 m/s) lasts ≈ 8.6 s and by its own law floats ≈ 400 m" in bbo
