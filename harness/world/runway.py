"""Runway geometry: positions in a runway's frame (along its centreline, across it, above it)."""

import math
from dataclasses import dataclass

import numpy as np

from harness.scenario.position import EnuPosition
from harness.scenario.runway import RunwaySpec
from harness.world.frames import EnuFrame


@dataclass(frozen=True)
class RunwayPosition:
    """A point in a runway's frame.

    Attributes
    ----------
    along_m : float
        Distance along the centreline from the threshold, positive in the landing direction [m].
    cross_m : float
        Distance from the centreline, positive to the right looking along the runway [m].
    height_m : float
        Height above the runway surface [m].
    """

    along_m: float
    cross_m: float
    height_m: float


@dataclass(frozen=True)
class Runway:
    """A runway in the scenario's ENU frame: a flat rectangle from its threshold.

    Attributes
    ----------
    id : str
        The scenario's name for it.
    threshold_enu_m : tuple[float, float]
        Threshold centre, east and north [m].
    heading_rad : float
        Landing direction, true [rad].
    elevation_m : float
        Surface height above mean sea level [m].
    length_m, width_m : float
        Size [m].
    aim_point_m : float
        Aim point of the glide path, from the threshold along the centreline [m].
    """

    id: str
    threshold_enu_m: tuple[float, float]
    heading_rad: float
    elevation_m: float
    length_m: float
    width_m: float
    aim_point_m: float

    @classmethod
    def from_spec(cls, spec: RunwaySpec, frame: EnuFrame) -> "Runway":
        """The runway of a scenario entry, its threshold in ``frame``."""
        t = spec.threshold
        if isinstance(t, EnuPosition):
            east, north = t.enu_m[0], t.enu_m[1]
        else:
            enu = frame.to_enu(t.lat_deg, t.lon_deg, spec.elevation_m)
            east, north = float(enu[0]), float(enu[1])
        return cls(
            id=spec.id,
            threshold_enu_m=(east, north),
            heading_rad=math.radians(spec.heading_deg),
            elevation_m=spec.elevation_m,
            length_m=spec.length_m,
            width_m=spec.width_m,
            aim_point_m=spec.aim_point_m,
        )

    def locate(self, pos_enu_m: np.ndarray, alt_msl_m: float) -> RunwayPosition:
        """A position (ENU [m], shape (3,), and its altitude MSL [m]) in the runway's frame.

        The height is above the surface by the altitude MSL, as JSBSim's terrain is flat at the
        runway's elevation.
        """
        de = float(pos_enu_m[0]) - self.threshold_enu_m[0]
        dn = float(pos_enu_m[1]) - self.threshold_enu_m[1]
        s, c = math.sin(self.heading_rad), math.cos(self.heading_rad)
        return RunwayPosition(de * s + dn * c, de * c - dn * s, alt_msl_m - self.elevation_m)

    def to_enu(self, along_m: float, cross_m: float) -> tuple[float, float]:
        """East and north [m] of a point given along and across the runway [m]."""
        s, c = math.sin(self.heading_rad), math.cos(self.heading_rad)
        e0, n0 = self.threshold_enu_m
        return e0 + along_m * s + cross_m * c, n0 + along_m * c - cross_m * s

    def contains(self, p: RunwayPosition) -> bool:
        """True when the point lies over the runway's rectangle."""
        return 0.0 <= p.along_m <= self.length_m and abs(p.cross_m) <= 0.5 * self.width_m


def runways_of(specs: list[RunwaySpec], frame: EnuFrame) -> list[Runway]:
    """Every runway of the scenario, in its order."""
    return [Runway.from_spec(s, frame) for s in specs]


def terrain_elevation_m(specs: list[RunwaySpec]) -> float:
    """The simulated terrain's elevation MSL [m]: the runways' (validated to be one), else 0."""
    return specs[0].elevation_m if specs else 0.0
