"""Expand a source's parameters — fixed values, grids, seeded distributions — into the
parameter sets of its encounters (the grids' product, each drawn ``samples`` times)."""

import itertools
from typing import Any

import numpy as np
from pydantic import BaseModel

from harness.campaign.spec import Choice, Grid, Linspace, Normal, Uniform

Params = dict[str, Any]  # dotted name → value (scalars, or a fixed section such as a pilot)


def flatten(values: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    """Nested parameter sections to dotted names (``ownship.speed_mps``); sub-models of the
    campaign spec are read through their fields."""
    out: dict[str, Any] = {}
    for key, value in values.items():
        name = f"{prefix}{key}"
        if isinstance(value, BaseModel) and not isinstance(
            value, Grid | Linspace | Uniform | Normal | Choice
        ):
            out.update(flatten(dict(value), f"{name}."))
        else:
            out[name] = value
    return out


def expand(values: dict[str, Any], samples: int, seed: int) -> list[Params]:
    """Every parameter set: the Cartesian product of the grids (in the names' sorted order),
    each combination drawn ``samples`` times from one ``numpy`` generator seeded ``seed``
    (fixed values and grids alone give each combination once).

    Parameters
    ----------
    values : dict
        Parameter name → fixed value, :class:`Grid`, :class:`Linspace`, or a distribution.
    samples : int
        Draws per grid combination (when any parameter is a distribution).
    seed : int
        The draws' seed.
    """
    names = sorted(values)
    grids: dict[str, list[float | str]] = {}
    for n in names:
        v = values[n]
        if isinstance(v, Grid):
            grids[n] = list(v.grid)
        elif isinstance(v, Linspace):
            start, stop, num = v.linspace
            grids[n] = [float(x) for x in np.linspace(start, stop, num)]
    drawn = [n for n in names if isinstance(values[n], Uniform | Normal | Choice)]
    draws = samples if drawn else 1
    rng = np.random.default_rng(seed)
    out: list[Params] = []
    for combo in itertools.product(*(grids[n] for n in grids)):
        fixed = dict(zip(grids, combo, strict=True))
        for _ in range(draws):
            p: Params = {}
            for n in names:
                v = values[n]
                if n in fixed:
                    p[n] = fixed[n]
                elif isinstance(v, Uniform):
                    p[n] = float(rng.uniform(*v.uniform))
                elif isinstance(v, Normal):
                    p[n] = float(rng.normal(*v.normal))
                elif isinstance(v, Choice):
                    p[n] = v.choice[int(rng.integers(len(v.choice)))]
                else:
                    p[n] = v
            out.append(p)
    return out
