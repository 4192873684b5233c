"""Holding a run to the wall clock (``harness run --realtime``)."""

import time
from collections.abc import Callable

ProgressFn = Callable[[float], None]


def wall_clock_pacer(factor: float) -> ProgressFn:
    """A ``pace`` callback that holds simulated time to ``factor`` × the wall clock."""
    start = time.monotonic()

    def pace(t_s: float) -> None:
        delay = start + t_s / factor - time.monotonic()
        if delay > 0.0:
            time.sleep(delay)

    return pace
