"""One JSBSim aircraft: load, trim at its initial condition, read state in SI/ENU, set controls.

This module is the edge between JSBSim's units (feet, knots, slugs) and the harness's SI units:
every property is read and converted here, once.
"""

import math
from array import array
from dataclasses import dataclass
from types import ModuleType

import jsbsim
import numpy as np

from harness.compiled import extension
from harness.errors import ModelError, TrimError
from harness.geometry import wrap_2pi
from harness.units import FT_TO_M, IN_TO_M, M_TO_FT, MPS_TO_KT, SLUG_FT3_TO_KG_M3
from harness.values import compiled_layout, fast_init
from harness.world.frames import EnuFrame
from harness.world.models import ModelLocation, new_fdm, quiet_native_output
from harness.world.state import AircraftState, Controls

STATE_READ = "harness.world._state_read"  # the compiled state read (harness.compiled)


@dataclass(frozen=True)
class InitialCondition:
    """Where and how an aircraft starts: wings level, on a straight flight path.

    Attributes
    ----------
    lat_deg, lon_deg : float
        Geodetic position [deg].
    alt_msl_m : float
        Altitude above mean sea level [m].
    heading_rad : float
        True heading [rad].
    airspeed_mps : float
        True airspeed [m/s].
    flight_path_rad : float
        Flight-path angle γ [rad], positive climbing (−3° is a glide path).
    terrain_elevation_m : float
        Elevation of the (flat) terrain above mean sea level [m].
    """

    lat_deg: float
    lon_deg: float
    alt_msl_m: float
    heading_rad: float
    airspeed_mps: float
    flight_path_rad: float = 0.0
    terrain_elevation_m: float = 0.0


@dataclass(frozen=True)
class GroundContact:
    """Which of the model's contact points touch the ground now.

    Attributes
    ----------
    gear : bool
        A landing-gear (BOGEY) contact has weight on it.
    structure : bool
        A structural contact (nose, tail, wing tip) touches the ground.
    """

    gear: bool
    structure: bool


@fast_init
@dataclass(frozen=True)
class ControlCommand:
    """Normalised control inputs, JSBSim conventions.

    Attributes
    ----------
    aileron_norm : float
        −1…1, positive rolls right.
    elevator_norm : float
        −1…1, positive trailing edge down (nose down); added to the trim.
    rudder_norm : float
        −1…1, positive yaws… as the model's ``fcs/rudder-cmd-norm``.
    throttle_norm : float
        0…1, all engines.
    """

    aileron_norm: float
    elevator_norm: float
    rudder_norm: float
    throttle_norm: float


@dataclass(frozen=True)
class TrimResult:
    """The trimmed controls an aircraft started with.

    Attributes
    ----------
    pitch_trim_norm : float
        ``fcs/pitch-trim-cmd-norm`` after trim.
    throttle_norm : float
        Throttle command after trim, 0…1.
    pitch_rad : float
        Trimmed pitch angle [rad].
    alpha_rad : float
        Trimmed angle of attack [rad].
    """

    pitch_trim_norm: float
    throttle_norm: float
    pitch_rad: float
    alpha_rad: float


_STATE_PROPS = (
    "simulation/sim-time-sec",
    "position/lat-geod-deg",
    "position/long-gc-deg",
    "position/h-sl-ft",
    "velocities/v-north-fps",
    "velocities/v-east-fps",
    "velocities/v-down-fps",
    "attitude/phi-rad",
    "attitude/theta-rad",
    "attitude/psi-rad",
    "velocities/p-rad_sec",
    "velocities/q-rad_sec",
    "velocities/r-rad_sec",
    "velocities/vt-fps",
    "aero/alpha-rad",
    "aero/beta-rad",
    "fcs/right-aileron-pos-rad",
    "fcs/elevator-pos-rad",
    "fcs/rudder-pos-rad",
    "atmosphere/rho-slugs_ft3",
    "atmosphere/total-wind-north-fps",
    "atmosphere/total-wind-east-fps",
    "atmosphere/total-wind-down-fps",
    "position/h-agl-ft",
)


class Aircraft:
    """A JSBSim aircraft in the scenario's ENU frame.

    Parameters
    ----------
    aircraft_id : str
        The scenario's name for this aircraft.
    location : ModelLocation
        The JSBSim model.
    dt_s : float
        FDM time step [s].
    frame : EnuFrame
        The scenario's local frame.
    initial : InitialCondition
        Initial condition; the aircraft is trimmed straight and level there.

    Raises
    ------
    TrimError
        When JSBSim cannot trim the aircraft at its initial condition.
    """

    def __init__(
        self,
        aircraft_id: str,
        location: ModelLocation,
        dt_s: float,
        frame: EnuFrame,
        initial: InitialCondition,
    ) -> None:
        self.id = aircraft_id
        self.model = location.name
        self.frame = frame
        self.fdm = new_fdm(location, dt_s)
        self.n_engines = max(1, int(self.fdm.get_propulsion().get_num_engines()))
        self.trim = self._trim(initial)
        manager = self.fdm.get_property_manager()
        self._nodes = [_node(manager, p) for p in _STATE_PROPS]
        self._getters = [n.get_double_value for n in self._nodes]
        self._throttle_nodes = [
            _node(manager, f"fcs/throttle-pos-norm[{i}]") for i in range(self.n_engines)
        ]
        self._throttle_getters = [n.get_double_value for n in self._throttle_nodes]
        # The compiled state read, where its extension is built (the reference otherwise).
        compiled = extension(STATE_READ)
        self._read = compiled.state if compiled is not None else None
        self._layout = state_layout(compiled) if compiled is not None else ()
        self._frame_values = array("d", state_read_frame(frame))
        self._cmd_nodes = [
            _node(manager, p)
            for p in (
                "fcs/aileron-cmd-norm",
                "fcs/elevator-cmd-norm",
                "fcs/rudder-cmd-norm",
            )
        ]
        self._throttle_cmd_nodes = [
            _node(manager, f"fcs/throttle-cmd-norm[{i}]") for i in range(self.n_engines)
        ]
        self._cmd_setters = [n.set_double_value for n in self._cmd_nodes]
        self._throttle_setters = [n.set_double_value for n in self._throttle_cmd_nodes]
        self._wow = _node(manager, "gear/wow") if manager.hasNode("gear/wow") else None
        self._gear_wow, self._structure_wow, self.gear_height_m = _contacts(self.fdm)

    def _trim(self, ic: InitialCondition) -> TrimResult:
        fdm = self.fdm
        fdm["ic/lat-geod-deg"] = ic.lat_deg
        fdm["ic/long-gc-deg"] = ic.lon_deg
        fdm["ic/h-sl-ft"] = ic.alt_msl_m * M_TO_FT
        fdm["ic/psi-true-deg"] = math.degrees(ic.heading_rad)
        fdm["ic/vt-kts"] = ic.airspeed_mps * MPS_TO_KT
        fdm["ic/gamma-deg"] = math.degrees(ic.flight_path_rad)
        fdm["ic/phi-deg"] = 0.0
        fdm["ic/terrain-elevation-ft"] = ic.terrain_elevation_m * M_TO_FT
        what = (
            f"aircraft {self.id!r} (model {self.model!r}) cannot be trimmed wings level at "
            f"{ic.alt_msl_m:.0f} m MSL, {ic.airspeed_mps:.1f} m/s true airspeed and a flight "
            f"path of {math.degrees(ic.flight_path_rad):+.1f}°"
        )
        if not fdm.run_ic():
            raise TrimError(f"{what}: JSBSim rejected the initial condition", self.id)
        if fdm["position/h-agl-ft"] <= 0.0:
            raise TrimError(f"{what}: the initial position is at or below the ground", self.id)
        fdm["propulsion/set-running"] = -1
        try:
            with quiet_native_output():
                fdm["simulation/do_simple_trim"] = 1
        except jsbsim.TrimFailureError as exc:
            raise TrimError(
                f"{what}: {str(exc).strip() or 'trim did not converge'}", self.id
            ) from None
        return TrimResult(
            pitch_trim_norm=float(fdm["fcs/pitch-trim-cmd-norm"]),
            throttle_norm=float(fdm["fcs/throttle-cmd-norm[0]"]),
            pitch_rad=float(fdm["attitude/theta-rad"]),
            alpha_rad=float(fdm["aero/alpha-rad"]),
        )

    def step(self) -> None:
        """Advance the FDM by one time step."""
        self.fdm.run()

    def command(self, cmd: ControlCommand) -> None:
        """Set the normalised control inputs (clipped to their ranges)."""
        set_a, set_e, set_r = self._cmd_setters
        set_a(_clip(cmd.aileron_norm, -1.0))
        set_e(_clip(cmd.elevator_norm, -1.0))
        set_r(_clip(cmd.rudder_norm, -1.0))
        thr = _clip(cmd.throttle_norm, 0.0)
        for set_throttle in self._throttle_setters:
            set_throttle(thr)

    def state(self) -> AircraftState:
        """The aircraft's true state now, SI units, scenario ENU frame (the compiled read of
        :meth:`state_reference`'s arithmetic where it is built, which makes the
        :class:`AircraftState` itself)."""
        read = self._read
        if read is None:
            return self.state_reference()
        state: AircraftState = read(
            self._getters, self._throttle_getters, self._frame_values, self._layout
        )
        return state

    def state_reference(self) -> AircraftState:
        """:meth:`state` in Python: the property reads, the units and the frame
        (:meth:`~harness.world.frames.EnuFrame.position_and_vectors`)."""
        (
            t,
            lat,
            lon,
            h_ft,
            vn,
            ve,
            vd,
            phi,
            theta,
            psi,
            p,
            q,
            r,
            vt,
            alpha,
            beta,
            ail,
            elev,
            rud,
            rho,
            wn,
            we,
            wd,
            _agl,
        ) = [get() for get in self._getters]
        alt = h_ft * FT_TO_M
        pos, vel, wind = self.frame.position_and_vectors(
            lat,
            lon,
            alt,
            (
                (ve * FT_TO_M, vn * FT_TO_M, -vd * FT_TO_M),
                (we * FT_TO_M, wn * FT_TO_M, -wd * FT_TO_M),
            ),
        )
        return AircraftState(
            t_s=t,
            pos_enu_m=np.array(pos),
            vel_enu_mps=np.array(vel),
            lat_deg=lat,
            lon_deg=lon,
            alt_msl_m=alt,
            roll_rad=phi,
            pitch_rad=theta,
            heading_rad=wrap_2pi(psi),
            rates_radps=np.array((p, q, r)),
            airspeed_mps=vt * FT_TO_M,
            alpha_rad=alpha,
            beta_rad=beta,
            controls=Controls(ail, elev, rud, tuple([get() for get in self._throttle_getters])),
            climb_mps=-vd * FT_TO_M,
            density_kgm3=rho * SLUG_FT3_TO_KG_M3,
            wind_enu_mps=np.array(wind),
        )

    def height_agl_m(self) -> float:
        """Height of the centre of gravity above the ground [m]."""
        return float(self._nodes[-1].get_double_value()) * FT_TO_M

    def on_ground(self) -> bool:
        """True when any landing gear or contact point touches the ground, or the CG is below it."""
        if self._wow is not None and self._wow.get_double_value() > 0.0:
            return True
        return self.height_agl_m() <= 0.0

    def contact(self) -> GroundContact:
        """Which contact points touch the ground now (gear or structure)."""
        return GroundContact(
            gear=any(n.get_double_value() > 0.0 for n in self._gear_wow),
            structure=any(n.get_double_value() > 0.0 for n in self._structure_wow),
        )

    def sim_time_s(self) -> float:
        """The FDM's simulation time [s]."""
        return float(self._nodes[0].get_double_value())


def state_read_frame(frame: EnuFrame) -> tuple[float, ...]:
    """The compiled state read's constants (its ``FRAME_NAMES``): the frame's ECEF origin
    and rotation rows, WGS-84's a and e², and the unit factors."""
    from harness.geodesy import WGS84_A_M, WGS84_E2

    rows = frame._rows
    return (*frame._origin, *rows[0], *rows[1], *rows[2], WGS84_A_M, WGS84_E2, FT_TO_M,
            SLUG_FT3_TO_KG_M3)  # fmt: skip


def state_layout(module: ModuleType) -> tuple[object, ...]:
    """What the compiled read needs to make an :class:`AircraftState` itself (its
    ``state()``'s ``layout``): the two classes, their fields' slot descriptors in the
    extension's order (:func:`~harness.values.compiled_layout`), and the array whose copies
    hold the vectors.

    Raises
    ------
    RuntimeError
        The extension's field lists are not the classes' fields.
    """
    state_cls, state_fields = compiled_layout(AircraftState, module.STATE_FIELDS)
    controls_cls, controls_fields = compiled_layout(Controls, module.CONTROLS_FIELDS)
    return (state_cls, controls_cls, state_fields, controls_fields, np.zeros(3))


def _clip(x: float, low: float) -> float:
    """``min(1.0, max(low, x))`` in plain comparisons, NaN included (it gives ``low``, as
    the builtins do): four of these per aircraft at every pilot tick."""
    x = x if x > low else low
    return x if x < 1.0 else 1.0


def _contacts(
    fdm: "jsbsim.FGFDMExec",
) -> tuple[list["jsbsim.FGPropertyNode"], list["jsbsim.FGPropertyNode"], float]:
    """The WOW nodes of the gear and of the structural contacts, and the gear height.

    JSBSim names a BOGEY's properties ``gear/unit[i]/...`` and a STRUCTURE's
    ``contact/unit[i]/...``. The gear height is the CG's height above the lowest gear contact
    with the legs unloaded [m], in the structural frame (0 for a model without gear).
    """
    manager = fdm.get_property_manager()
    gear, structure, lowest_in = [], [], []
    for i in range(fdm.get_ground_reactions().get_num_gear_units()):
        if manager.hasNode(f"gear/unit[{i}]/WOW"):
            gear.append(_node(manager, f"gear/unit[{i}]/WOW"))
            lowest_in.append(float(fdm[f"gear/unit[{i}]/z-position"]))
        elif manager.hasNode(f"contact/unit[{i}]/WOW"):
            structure.append(_node(manager, f"contact/unit[{i}]/WOW"))
    if not lowest_in:
        return gear, structure, 0.0
    height_in = float(fdm["inertia/cg-z-in"]) - min(lowest_in)
    return gear, structure, height_in * IN_TO_M


def _node(manager: "jsbsim.FGPropertyManager", path: str) -> "jsbsim.FGPropertyNode":
    """A property node the harness needs; a model without it is an error naming it."""
    node = manager.get_node(path, False)
    if node is None:
        raise ModelError(f"the aircraft model has no property {path!r}, which the harness reads")
    return node
