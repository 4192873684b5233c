"""One pass criterion of a run: what was checked, its bound, what was measured."""

from dataclasses import dataclass


@dataclass(frozen=True)
class Check:
    """One criterion, its bound and what was measured.

    Attributes
    ----------
    name : str
        What is checked, e.g. ``min_separation_3d_m[own-intr1]``.
    measured : str
        The measured value, formatted with its unit.
    bound : str
        The bound, formatted with its comparison and unit.
    passed : bool
        Whether the measurement meets the bound.
    """

    name: str
    measured: str
    bound: str
    passed: bool
