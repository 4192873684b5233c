"""Number formats shared by the results tables (harness.reproduce.document and its
chapter modules)."""

import statistics


def metres(v: float | None, digits: int = 0) -> str:
    return "—" if v is None else f"{v:.{digits}f}"


def pct(v: float) -> str:
    return f"{100 * v:.1f} %"


def span(lo: float | None, hi: float | None, digits: int) -> str:
    return "—" if lo is None or hi is None else f"{lo:.{digits}f} … {hi:.{digits}f}"


def spread(values: list[float], digits: int = 0) -> str:
    """min / median / max."""
    if not values:
        return "—"
    return " / ".join(
        f"{v:.{digits}f}" for v in (min(values), statistics.median(values), max(values))
    )
