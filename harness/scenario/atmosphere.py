"""The ``atmosphere:`` scenario section: steady wind (optionally varying with altitude),
discrete 1 − cos gusts and JSBSim's Dryden turbulence (MIL-F-8785C). Default: calm.

Directions follow the weather report: a wind ``from_deg`` 270 blows from the west towards the
east. Speeds are in m/s; the JSBSim edge (``harness.world.atmosphere``) converts them.
"""

import itertools
from enum import IntEnum, StrEnum
from typing import Annotated

from pydantic import Field, model_validator

from harness.scenario.base import StrictModel as _Strict


class WindLayer(_Strict):
    """The wind at one altitude of a profile (linear in between, constant beyond the ends)."""

    altitude_m: Annotated[float, Field(ge=-500.0, le=30000.0)]
    from_deg: Annotated[float, Field(ge=0.0, lt=360.0)]
    speed_mps: Annotated[float, Field(ge=0.0, le=100.0)]


class WindSpec(_Strict):
    """Steady horizontal wind: one ``from_deg``/``speed_mps``, or a ``profile`` by altitude."""

    from_deg: Annotated[float, Field(ge=0.0, lt=360.0)] | None = None
    speed_mps: Annotated[float, Field(ge=0.0, le=100.0)] | None = None
    profile: list[WindLayer] = Field(default=[])

    @model_validator(mode="after")
    def _one_form(self) -> "WindSpec":
        steady = self.from_deg is not None or self.speed_mps is not None
        if steady and self.profile:
            raise ValueError("give either from_deg and speed_mps, or a profile, not both")
        if not steady and not self.profile:
            raise ValueError("give from_deg and speed_mps, or a profile of layers")
        if steady and (self.from_deg is None or self.speed_mps is None):
            raise ValueError("give both from_deg and speed_mps")
        heights = [layer.altitude_m for layer in self.profile]
        if any(b <= a for a, b in itertools.pairwise(heights)):
            raise ValueError(
                f"profile altitudes must increase, got {', '.join(f'{h:g}' for h in heights)}"
            )
        return self


class GustAxis(StrEnum):
    """Which way a discrete gust blows."""

    VERTICAL = "vertical"  # upwards for a positive amplitude
    HORIZONTAL = "horizontal"  # from ``from_deg``


class GustSpec(_Strict):
    """A discrete 1 − cos gust (CS-25.341): u(s) = (U/2)(1 − cos(π s / H)) over 0 ≤ s ≤ 2H of
    flight, H the gradient length ``length_m``, U the amplitude, starting at ``start_s``."""

    start_s: Annotated[float, Field(ge=0.0)]
    amplitude_mps: Annotated[float, Field(ge=-50.0, le=50.0)]
    length_m: Annotated[float, Field(gt=0.0, le=10000.0)]
    axis: GustAxis = GustAxis.VERTICAL
    from_deg: Annotated[float, Field(ge=0.0, lt=360.0)] = 0.0


class TurbulenceModel(StrEnum):
    """JSBSim's Dryden forms (``atmosphere/turb-type``)."""

    MILSPEC = "milspec"
    TUSTIN = "tustin"


class Severity(StrEnum):
    """MIL-F-8785C's named intensities (medium/high altitude exceedance 10⁻², 10⁻³, 10⁻⁵)."""

    LIGHT = "light"
    MODERATE = "moderate"
    SEVERE = "severe"


class TurbType(IntEnum):
    """JSBSim's ``atmosphere/turb-type`` values."""

    NONE = 0
    MILSPEC = 3
    TUSTIN = 4


SEVERITY_INDEX = {Severity.LIGHT: 3, Severity.MODERATE: 4, Severity.SEVERE: 6}
"""JSBSim's ``turbulence/milspec/severity`` index (1…7: exceedance 2·10⁻¹, 10⁻¹, 10⁻², …, 10⁻⁶)."""
WIND_AT_20FT_MPS = {Severity.LIGHT: 7.7, Severity.MODERATE: 15.4, Severity.SEVERE: 23.2}
"""MIL-F-8785C's low-altitude wind at 20 ft for each intensity: 15, 30 and 45 kt [m/s]."""


class TurbulenceSpec(_Strict):
    """Continuous turbulence by JSBSim's Dryden model, seeded from the run's seed.

    ``severity`` is a name or JSBSim's index 1…7; ``wind_at_20ft_mps`` (the low-altitude
    intensity, below 1000 ft AGL) defaults to MIL-F-8785C's value for a named severity.
    """

    model: TurbulenceModel = TurbulenceModel.MILSPEC
    severity: Severity | Annotated[int, Field(ge=1, le=7)] = Severity.LIGHT
    wind_at_20ft_mps: Annotated[float, Field(ge=0.0, le=60.0)] | None = None

    @property
    def severity_index(self) -> int:
        """JSBSim's severity index (1…7)."""
        s = self.severity
        return SEVERITY_INDEX[s] if isinstance(s, Severity) else int(s)

    @property
    def low_altitude_wind_mps(self) -> float:
        """The wind at 20 ft AGL that scales the low-altitude intensity [m/s]."""
        if self.wind_at_20ft_mps is not None:
            return self.wind_at_20ft_mps
        s = self.severity
        if isinstance(s, Severity):
            return WIND_AT_20FT_MPS[s]
        return WIND_AT_20FT_MPS[Severity.LIGHT if s <= 3 else Severity.MODERATE if s <= 5
                                else Severity.SEVERE]  # fmt: skip


class AtmosphereSpec(_Strict):
    """Wind, gusts and turbulence; all absent is calm air."""

    wind: WindSpec | None = None
    gusts: list[GustSpec] = Field(default=[])
    turbulence: TurbulenceSpec | None = None

    @property
    def calm(self) -> bool:
        """No wind, gust or turbulence."""
        return self.wind is None and not self.gusts and self.turbulence is None
