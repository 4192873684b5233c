"""A BBO plan as the JSON object logged on ``/planner`` (docs/log-format.md).

Landing plans (``kind: path``) and route-mode plans (``kind: route_path``,
:class:`RoutePlanRecord`).

:class:`harness.plan.bbo.planner.PlanRecord` holds the path problem in the longitudinal plane
local to the ownship when the plan was made; :class:`PlanFrame` holds that plane's place in
the scenario's ENU frame (the ownship's position, altitude and course then) and the predicted
conflict points it was built from. :func:`plan_message` turns the two into one JSON-able
object: the path in the plane and in ENU, the safety zones, J_t, the costs and the
per-generation best cost.
"""

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

import numpy as np

from harness.plan.base import PlanRecordMessage
from harness.plan.bbo.path import PathProblem
from harness.plan.bbo.placement import RouteProblem

if TYPE_CHECKING:
    from harness.plan.bbo.route_search import RouteSearch
from harness.world.state import AircraftState

HISTORY_DECIMALS = 3  # the cost history is logged to the millimetre (it is read, not replayed)


class _Record(Protocol):
    """The fields of a ``PlanRecord`` the message needs."""

    @property
    def t_s(self) -> float: ...
    @property
    def problem(self) -> PathProblem: ...
    @property
    def altitudes_m(self) -> np.ndarray: ...
    @property
    def cost(self) -> float: ...
    @property
    def history(self) -> np.ndarray: ...
    @property
    def dp_cost(self) -> float | None: ...
    @property
    def restart_costs(self) -> tuple[float, ...]: ...


@dataclass(frozen=True)
class PlanFrame:
    """Where a plan's longitudinal plane lies in ENU, and what it avoided.

    Attributes
    ----------
    origin_enu_m : tuple[float, float, float]
        The ownship's ENU position when the plan was made, x = 0 of the plane [m].
    alt_msl_m : float
        Its altitude MSL then [m] (the plane's z is MSL; ENU up differs by the origin's).
    course_rad : float
        Its course over ground then, clockwise from north: the plane's x axis [rad].
    conflicts : tuple[tuple[int, tuple[float, float, float], float], ...]
        Per conflict point, in the order of ``PathProblem.conflicts_m``: the intruder's
        ICAO address, its predicted position at the closest approach (ENU [m]) and the
        predicted time of that approach [s].
    """

    origin_enu_m: tuple[float, float, float]
    alt_msl_m: float
    course_rad: float
    conflicts: tuple[tuple[int, tuple[float, float, float], float], ...] = ()

    @classmethod
    def of(
        cls, own: AircraftState, points: dict[int, np.ndarray], t_cpa_s: dict[int, float]
    ) -> "PlanFrame":
        """The frame of a plan made now from the conflict points (ENU [m]) by ICAO."""
        return cls(
            (float(own.pos_enu_m[0]), float(own.pos_enu_m[1]), float(own.pos_enu_m[2])),
            float(own.alt_msl_m),
            float(own.course_rad),
            tuple(
                (icao, (float(p[0]), float(p[1]), float(p[2])), float(t_cpa_s[icao]))
                for icao, p in sorted(points.items())
            ),
        )

    def to_enu(self, x_m: np.ndarray, alt_msl_m: np.ndarray) -> np.ndarray:
        """ENU points [m], shape (K, 3), of plane points (along-track x, altitude MSL) [m]."""
        u = np.array([math.sin(self.course_rad), math.cos(self.course_rad)])
        o = np.asarray(self.origin_enu_m)
        east_north = o[None, :2] + np.asarray(x_m, dtype=float)[:, None] * u[None, :]
        up = o[2] + (np.asarray(alt_msl_m, dtype=float) - self.alt_msl_m)
        return np.column_stack([east_north, up])


def plan_message(record: _Record, frame: PlanFrame, index: int, moving: bool) -> PlanRecordMessage:
    """The ``/planner`` object of one BBO plan (without ``aircraft`` and ``planner``, which
    the pilot adds).

    Parameters
    ----------
    record : PlanRecord
        The plan.
    frame : PlanFrame
        Its plane in ENU.
    index : int
        Its number among the planner's plans, from 0.
    moving : bool
        Whether the zones move with the intruders' tracked velocities (``moving: true``).

    Returns
    -------
    dict
        JSON-able; the fields are listed in docs/log-format.md.
    """
    p = record.problem
    stations = np.asarray(p.stations_m, dtype=float)
    altitudes = np.asarray(record.altitudes_m, dtype=float)
    centres = np.asarray(p.conflicts_m, dtype=float).reshape(-1, 2)
    velocities = (
        np.zeros_like(centres)
        if p.intruder_vel_mps is None
        else np.asarray(p.intruder_vel_mps, dtype=float).reshape(-1, 2)
    )
    zones = []
    for k, (centre, vel) in enumerate(zip(centres, velocities, strict=True)):
        icao, point, t_cpa = frame.conflicts[k] if k < len(frame.conflicts) else (0, None, None)
        zones.append(
            {
                "icao": int(icao),
                "conflict_enu_m": None if point is None else list(point),
                "t_cpa_s": t_cpa,
                "centre_m": [float(centre[0]), float(centre[1])],
                "centre_enu_m": [float(v) for v in frame.to_enu(centre[:1], centre[1:])[0]],
                "velocity_mps": [float(vel[0]), float(vel[1])],
            }
        )
    return {
        "t_s": float(record.t_s),
        "index": int(index),
        "kind": "path",
        "origin_enu_m": list(frame.origin_enu_m),
        "origin_alt_msl_m": frame.alt_msl_m,
        "course_rad": frame.course_rad,
        "x_m": [float(x) for x in stations],
        "alt_msl_m": [float(z) for z in altitudes],
        "waypoints_enu_m": [[float(v) for v in w] for w in frame.to_enu(stations, altitudes)],
        "start_alt_m": float(p.start_alt_m),
        "goal_alt_m": float(p.goal_alt_m),
        "range_m": float(p.range_m),
        "floor_m": float(p.floor_m),
        "ceiling_m": float(p.ceiling_m),
        "ground_speed_mps": float(p.ground_speed_mps),
        "zone_radius_m": float(p.zone_radius_m),
        "threat_weight": float(p.threat_weight),
        "moving": bool(moving),
        "zones": zones,
        "cost_m": float(record.cost),
        "dp_cost_m": None if record.dp_cost is None else float(record.dp_cost),
        "restart_costs_m": [float(c) for c in record.restart_costs],
        "history_m": [round(float(c), HISTORY_DECIMALS) for c in record.history],
    }


@dataclass(frozen=True)
class RoutePlanRecord:
    """One route-mode BBO plan (:mod:`harness.plan.bbo.encounter`).

    Attributes
    ----------
    t_s : float
        When it was made [s].
    problem : RouteProblem
        The problem solved.
    offsets_m : numpy.ndarray
        Inner offsets of the path flown [m], shape (k − 2,).
    cost, length_m : float
        Its cost [m, weighted] and length [m].
    history : numpy.ndarray
        Best cost per generation of the run chosen [m, weighted].
    restart_costs : tuple[float, ...]
        Each restart's best cost [m, weighted].
    clean : bool
        No zone crossed and every segment flyable.
    generations : int
        Generations of each run.
    """

    t_s: float
    problem: RouteProblem
    offsets_m: np.ndarray
    cost: float
    length_m: float
    history: np.ndarray
    restart_costs: tuple[float, ...]
    clean: bool
    generations: int

    @classmethod
    def of(cls, t_s: float, problem: RouteProblem, found: "RouteSearch") -> "RoutePlanRecord":
        """The record of a search's result."""
        return cls(t_s, problem, found.offsets_m, found.cost, found.length_m, found.history,
                   found.restart_costs, found.clean, found.generations)  # fmt: skip

    @property
    def icaos(self) -> tuple[int, ...]:
        """The threats whose zones the problem holds."""
        return self.problem.icaos


def route_plan_message(record: RoutePlanRecord, index: int) -> PlanRecordMessage:
    """The ``/planner`` object of one route-mode plan (``kind: route_path``): the problem's
    frame and sizes, the path in the route frame and in ENU, the zones, the costs."""
    p = record.problem
    en, alt = p.waypoints_enu(record.offsets_m)
    return {
        "t_s": float(record.t_s),
        "index": int(index),
        "kind": "route_path",
        "plane": p.plane,
        "route_course_rad": float(p.route.course_rad),
        "route_origin_en_m": [float(v) for v in p.route.origin_en_m],
        "route_alt_msl_m": float(p.route.altitude_m),
        "start_along_m": float(p.start_along_m),
        "stations_m": [float(s) for s in p.stations_m],
        "offsets_m": [float(q) for q in p.offsets_m(record.offsets_m)],
        "waypoints_en_m": [[float(v) for v in w] for w in en],
        "alt_msl_m": None if alt is None else [float(z) for z in alt],
        "turn_radius_m": float(p.turn_radius_m),
        "max_turn_rad": float(p.max_turn_rad),
        "bounds_m": [float(p.lower_m), float(p.upper_m)],
        "ground_speed_mps": float(p.ground_speed_mps),
        "zone_radius_m": float(p.zone_radius_m),
        "threat_weight": float(p.threat_weight),
        "zones": [
            {"icao": int(i), "centre_m": list(map(float, c)), "velocity_mps": list(map(float, w))}
            for i, c, w in zip(p.icaos, p.centres_m, p.velocities_mps, strict=True)
        ],
        "cost_m": float(record.cost),
        "length_m": float(record.length_m),
        "clean": bool(record.clean),
        "generations": int(record.generations),
        "restart_costs_m": [float(c) for c in record.restart_costs],
        "history_m": [round(float(c), HISTORY_DECIMALS) for c in record.history],
    }
