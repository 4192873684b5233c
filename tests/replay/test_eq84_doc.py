"""Chapter 6.2's e_tra read every way (harness.replay.eq84): the equation as printed is √f × the
time RMS, so one rate reproduces the thesis only if every axis asks for the same one, and the
axis ratios never depend on the rate (tests/reproduce/test_results_doc.py holds
docs/planning-mdp3d.md to the figures docs/results/results.json holds)."""

import math
from pathlib import Path

import numpy as np
import pytest

from harness.replay.control_metrics import (
    PRINTED_RATES_HZ,
    AxisMetrics,
    ControlMetrics,
    as_printed,
)
from harness.replay.eq84 import eq84_block, eq84_figures

DOCS = Path(__file__).resolve().parents[2] / "docs"


def _metrics(rms: dict[str, float]) -> ControlMetrics:
    """Metrics whose printed form is exactly √f × the RMS (a smooth error)."""
    axes = tuple(
        AxisMetrics(
            a, "deg", r, 3.0 * r, (), tuple((f, math.sqrt(f) * r) for f in PRINTED_RATES_HZ)
        )
        for a, r in rms.items()
    )
    return ControlMetrics("own", 600.0, axes, 1.0)


def test_the_printed_form_is_the_rms_times_the_root_of_the_rate() -> None:
    t = np.linspace(0.0, 100.0, 6001)  # a 60 Hz log
    e = 2.0 * np.sin(2.0 * math.pi * t / 7.0)  # RMS √2
    for f in PRINTED_RATES_HZ:
        assert as_printed(t, e, f) == pytest.approx(math.sqrt(f) * math.sqrt(2.0), rel=0.02)


def test_one_rate_reproduces_the_thesis_only_when_every_axis_asks_for_it() -> None:
    rms = {"pitch": 0.2, "roll": 0.3, "heading": 0.05}
    same = {a: 10.0 * r for a, r in rms.items()}  # √100 × the RMS on every axis
    data = eq84_figures(_metrics(rms), same)
    assert data["matching_rate_hz"] == pytest.approx([100.0, 100.0, 100.0])
    assert data["one_rate_matches_every_axis"] and data["rates_reproducing_the_values"] == ["100"]
    assert data["ratios_reproduced"]
    other = {"pitch": 2.0, "roll": 6.0, "heading": 0.5}  # roll asks for 400 Hz, pitch for 100 Hz
    data = eq84_figures(_metrics(rms), other)
    assert not data["one_rate_matches_every_axis"] and data["rates_reproducing_the_values"] == []
    assert not data["ratios_reproduced"]
    assert data["ratios"]["as_printed_1000hz"] == pytest.approx(data["ratios"]["rms"])
    assert "no single rate could" in eq84_block(data)
