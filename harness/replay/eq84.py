"""Chapter 6.2's e_tra (eq. 84) read every way: the time RMS, the equation exactly as printed at
10, 100 and 1000 Hz, the thesis's values, and the axis ratios of each.

Eq. (84) prints e_tra = √(Σₖ eₖ² / (t₂ − t₁)): a sum over samples divided by a duration. For
an error that is smooth at the sampling rate f that is √f × the time RMS, so

- the rate at which the equation as printed gives the thesis's value of an axis is
  f* = (thesis / RMS)² — one rate reproduces the thesis's three values only if the three
  axes' f* agree;
- the ratios between the axes do not depend on f at all: as printed at any rate they are the
  RMS ratios. If ours differ from the thesis's, no sampling rate reproduces them.

:func:`eq84_figures` computes these from a log's control channels
(:mod:`harness.replay.control_metrics`); :func:`eq84_block` renders them for
``docs/planning-mdp3d.md`` (``harness reproduce`` flies the scenario and writes both).
"""

from typing import Any

from harness.replay.control_metrics import PRINTED_RATES_HZ, ControlMetrics

AXES = ("pitch", "roll", "heading")
"""The three axes of eq. (84), in the thesis's order (pitch, roll, yaw)."""

AGREE_FACTOR = 1.25
"""Two figures agree when neither exceeds the other by more than this factor [-]."""


def _agree(a: float, b: float) -> bool:
    return a > 0.0 and b > 0.0 and max(a, b) / min(a, b) <= AGREE_FACTOR


def _ratios(values: list[float]) -> list[float]:
    """Each axis over pitch."""
    return [v / values[0] for v in values]


def eq84_figures(metrics: ControlMetrics, thesis_deg: dict[str, float]) -> dict[str, Any]:
    """Every reading of eq. (84) for one aircraft, JSON-able (module docstring): per axis
    [pitch, roll, yaw] in degrees, the rates at which the printed form matches the thesis,
    the ratios, and which rate (if any) reproduces the thesis's values and its ratios."""
    axes = {a.axis: a for a in metrics.axes}
    rms = [axes[a].e_tra for a in AXES]
    printed = {f"{f:g}": [dict(axes[a].as_printed)[f] for a in AXES] for f in PRINTED_RATES_HZ}
    thesis = [thesis_deg[a] for a in AXES]
    matching_hz = [(t / r) ** 2 for t, r in zip(thesis, rms, strict=True)]
    values_at = [
        rate
        for rate, vals in printed.items()
        if all(_agree(v, t) for v, t in zip(vals, thesis, strict=True))
    ]
    ratios = {"rms": _ratios(rms), "thesis": _ratios(thesis)}
    ratios.update({f"as_printed_{rate}hz": _ratios(v) for rate, v in printed.items()})
    return {
        "aircraft": metrics.aircraft,
        "duration_s": metrics.duration_s,
        "axes": list(AXES),
        "rms": rms,
        "as_printed_hz": printed,
        "as_printed_100hz": printed["100"],
        "thesis": thesis,
        "matching_rate_hz": matching_hz,
        "one_rate_matches_every_axis": _agree(min(matching_hz), max(matching_hz)),
        "rates_reproducing_the_values": values_at,
        "ratios": ratios,
        "ratios_reproduced": all(
            _agree(a, b) for a, b in zip(ratios["rms"][1:], ratios["thesis"][1:], strict=True)
        ),
        "agree_factor": AGREE_FACTOR,
    }


def eq84_block(data: dict[str, Any]) -> str:
    """The Markdown table and verdict of :func:`eq84_figures`'s figures."""
    rates = list(data["as_printed_hz"])

    def row(name: str, values: list[float], unit: str = "°") -> str:
        return f"| {name} | " + " | ".join(f"{v:.2f}{unit}" for v in values) + " |"

    lines = [
        "| reading of eq. (84) | pitch | roll | yaw |",
        "|---|---|---|---|",
        row("time RMS, √(∫e²dt / T)", data["rms"]),
        *(row(f"as printed, sampled at {r} Hz", data["as_printed_hz"][r]) for r in rates),
        row("the thesis (L1604)", data["thesis"]),
        "| rate at which the printed form gives the thesis's value | "
        + " | ".join(f"{f:,.0f} Hz" for f in data["matching_rate_hz"])
        + " |",
        "",
        "| axis ratios (pitch = 1) | roll | yaw |",
        "|---|---|---|",
        *(
            f"| {name} | {r[1]:.2f} | {r[2]:.2f} |"
            for name, r in (
                ("time RMS", data["ratios"]["rms"]),
                *((f"as printed at {k} Hz", data["ratios"][f"as_printed_{k}hz"]) for k in rates),
                ("the thesis", data["ratios"]["thesis"]),
            )
        ),
        "",
    ]
    k = data["agree_factor"]
    if data["rates_reproducing_the_values"]:
        at = ", ".join(f"{r} Hz" for r in data["rates_reproducing_the_values"])
        values = f"Sampled at {at}, the printed form gives the thesis's three values within ×{k:g}."
    else:
        values = (
            f"No sampling rate of {', '.join(f'{r} Hz' for r in rates)} gives the thesis's three "
            f"values within ×{k:g}"
            + (
                "; one rate would"
                if data["one_rate_matches_every_axis"]
                else ", and no single rate could: the rates that match each axis differ"
            )
            + "."
        )
    ratios = (
        "The axis ratios agree with the thesis's"
        if data["ratios_reproduced"]
        else "The axis ratios do not agree with the thesis's"
    ) + (
        f" (within ×{k:g}); as printed they are the RMS ratios at every rate, so the sampling "
        "rate cannot change them."
    )
    lines.append(f"{values} {ratios}")
    return "\n".join(lines) + "\n"


__all__ = ["AGREE_FACTOR", "AXES", "eq84_block", "eq84_figures"]
