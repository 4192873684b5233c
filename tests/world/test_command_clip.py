"""The control commands' clip (plain comparisons on the per-tick path) is the builtins'
``min(1, max(low, x))``: the same value and sign for every input, NaN and infinities too."""

import math

import numpy as np

from harness.world.aircraft import _clip


def test_the_clip_is_min_of_max_for_every_input() -> None:
    rng = np.random.default_rng(3)
    values = [math.nan, -0.0, 0.0, -1.0, 1.0, 2.0, -2.0, math.inf, -math.inf]
    values += rng.uniform(-3.0, 3.0, 5000).tolist()
    for low in (-1.0, 0.0):
        for x in values:
            want, got = min(1.0, max(low, x)), _clip(x, low)
            assert want == got and math.copysign(1.0, want) == math.copysign(1.0, got), (x, low)
