"""Ownship telemetry over MAVLink 2: HEARTBEAT, GLOBAL_POSITION_INT, ATTITUDE, COLLISION and the
traffic forwarded as ADSB_VEHICLE.

These let a ground station (QGroundControl, MAVProxy; UDP 14550 by default) show the
ownship and its threats. Conversions, all rounded to the wire's step:

* GLOBAL_POSITION_INT: ``lat``/``lon`` degE7; ``alt`` MSL [mm]; ``relative_alt`` above the
  home altitude [mm]; ``vx, vy, vz`` NED [cm/s] (north, east, −up); ``hdg`` heading [cdeg]
  in 0…35999; ``time_boot_ms`` simulation time [ms].
* ATTITUDE: roll, pitch [rad]; yaw = heading wrapped to [−π, π) [rad]; body rates [rad/s].
* COLLISION (one per ``Conflict``): ``src`` MAV_COLLISION_SRC_ADSB, ``id`` the ICAO address,
  ``action`` a ``CollisionAction``, ``threat_level`` the conflict's ``ThreatLevel``,
  ``time_to_minimum_delta`` τ [s], ``altitude_minimum_delta`` the vertical miss |D_m,up| [m]
  and ``horizontal_minimum_delta`` the horizontal miss [m] (both ≥ 0, as at the CPA); when
  a threat ends, one more with ``threat_level`` NONE and ``action`` NONE.
* ADSB_VEHICLE: a received report forwarded, its fields and flags as received.

Interface: ``OwnshipEncoder(system_id, component_id, home_alt_m)``; each method returns
the packed datagram.
"""

import enum
import math
from typing import Protocol

from pymavlink.dialects.v20 import common as mavlink

from harness.geometry import wrap_2pi, wrap_pi
from harness.link.adsb import AdsbReport
from harness.link.packing import pack_fields
from harness.units import CDEG_PER_DEG, CM_PER_M, DEGE7_PER_DEG, MM_PER_M, MS_PER_S
from harness.world.state import AircraftState

MODE_AUTO = 10  # ArduPlane's AUTO: flying the plan
MODE_AVOID_ADSB = 14  # ArduPlane's AVOID_ADSB: a threat reported

_UINT32_MAX = 2**32 - 1


class CollisionReport(Protocol):
    """What COLLISION carries of a predicted conflict (``harness.detect.Conflict`` is one).

    The link sits below detection, so it names the fields it encodes rather than the type.
    """

    @property
    def icao(self) -> int:
        """The intruder's ICAO address."""

    @property
    def threat_level(self) -> int:
        """``MAV_COLLISION_THREAT_LEVEL`` value."""

    @property
    def tau_s(self) -> float:
        """Time to the closest approach [s]."""

    @property
    def vertical_miss_m(self) -> float:
        """|up component of the miss vector| [m]."""

    @property
    def horizontal_miss_m(self) -> float:
        """East–north norm of the miss vector [m]."""


class CollisionAction(enum.IntEnum):
    """``MAV_COLLISION_ACTION``: what the aircraft is doing about a threat."""

    NONE = mavlink.MAV_COLLISION_ACTION_NONE
    REPORT = mavlink.MAV_COLLISION_ACTION_REPORT
    ASCEND_OR_DESCEND = mavlink.MAV_COLLISION_ACTION_ASCEND_OR_DESCEND
    MOVE_HORIZONTALLY = mavlink.MAV_COLLISION_ACTION_MOVE_HORIZONTALLY
    MOVE_PERPENDICULAR = mavlink.MAV_COLLISION_ACTION_MOVE_PERPENDICULAR
    RTL = mavlink.MAV_COLLISION_ACTION_RTL
    HOVER = mavlink.MAV_COLLISION_ACTION_HOVER


def _boot_ms(t_s: float) -> int:
    return int(min(max(round(t_s * MS_PER_S), 0), _UINT32_MAX))


class OwnshipEncoder:
    """Packs the ownship's MAVLink telemetry as one sender.

    Parameters
    ----------
    system_id, component_id : int
        MAVLink source system and component.
    home_alt_m : float
        Altitude MSL of home [m], the datum of ``relative_alt``.
    """

    def __init__(
        self,
        system_id: int = 1,
        component_id: int = mavlink.MAV_COMP_ID_AUTOPILOT1,
        home_alt_m: float = 0.0,
    ) -> None:
        self._mav = mavlink.MAVLink(None, srcSystem=system_id, srcComponent=component_id)
        self.home_alt_m = home_alt_m

    def heartbeat(self, avoiding: bool = False) -> bytes:
        """HEARTBEAT of an armed, active fixed-wing aircraft with a generic autopilot.

        Its custom mode uses ArduPlane's numbers, the ones ground stations name for a fixed
        wing: AUTO (10) on the plan, AVOID_ADSB (14) while the station reports a threat.
        """
        return pack_fields(
            self._mav,
            mavlink.MAVLink_heartbeat_message,
            type=mavlink.MAV_TYPE_FIXED_WING,
            autopilot=mavlink.MAV_AUTOPILOT_GENERIC,
            base_mode=mavlink.MAV_MODE_FLAG_SAFETY_ARMED
            | mavlink.MAV_MODE_FLAG_AUTO_ENABLED
            | mavlink.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED,
            custom_mode=MODE_AVOID_ADSB if avoiding else MODE_AUTO,
            system_status=mavlink.MAV_STATE_ACTIVE,
            mavlink_version=3,
        )

    def global_position_int(self, state: AircraftState) -> bytes:
        """GLOBAL_POSITION_INT of a state (degE7, mm, NED cm/s, cdeg)."""
        v = state.vel_enu_mps
        return pack_fields(
            self._mav,
            mavlink.MAVLink_global_position_int_message,
            time_boot_ms=_boot_ms(state.t_s),
            lat=round(state.lat_deg * DEGE7_PER_DEG),
            lon=round(state.lon_deg * DEGE7_PER_DEG),
            alt=round(state.alt_msl_m * MM_PER_M),
            relative_alt=round((state.alt_msl_m - self.home_alt_m) * MM_PER_M),
            vx=round(float(v[1]) * CM_PER_M),
            vy=round(float(v[0]) * CM_PER_M),
            vz=round(-state.vertical_speed_mps * CM_PER_M),
            hdg=round(math.degrees(wrap_2pi(state.heading_rad)) * CDEG_PER_DEG) % 36000,
        )

    def attitude(self, state: AircraftState) -> bytes:
        """ATTITUDE of a state (rad, rad/s; yaw in [−π, π))."""
        p, q, r = (float(x) for x in state.rates_radps)
        return pack_fields(
            self._mav,
            mavlink.MAVLink_attitude_message,
            time_boot_ms=_boot_ms(state.t_s),
            roll=state.roll_rad,
            pitch=state.pitch_rad,
            yaw=wrap_pi(state.heading_rad),
            rollspeed=p,
            pitchspeed=q,
            yawspeed=r,
        )

    @property
    def mav(self) -> mavlink.MAVLink:
        """The sender (its ids and sequence numbers), shared with the station's answers."""
        return self._mav

    def collision_cleared(self, icao: int) -> bytes:
        """COLLISION saying a threat is over: threat level NONE, action NONE."""
        return pack_fields(
            self._mav,
            mavlink.MAVLink_collision_message,
            src=mavlink.MAV_COLLISION_SRC_ADSB,
            id=icao,
            action=int(CollisionAction.NONE),
            threat_level=mavlink.MAV_COLLISION_THREAT_LEVEL_NONE,
            time_to_minimum_delta=0.0,
            altitude_minimum_delta=0.0,
            horizontal_minimum_delta=0.0,
        )

    def adsb_vehicle(self, report: AdsbReport) -> bytes:
        """ADSB_VEHICLE forwarding a received report to the ground station, as an autopilot
        forwards its ADS-B receiver's traffic: the report's fields as received (its flags
        say which are valid; an invalid one is sent as 0)."""

        def whole(x: float, scale: float, lo: int, hi: int) -> int:
            return int(min(max(round(x * scale), lo), hi)) if math.isfinite(x) else 0

        course = report.course_rad
        return pack_fields(
            self._mav,
            mavlink.MAVLink_adsb_vehicle_message,
            ICAO_address=report.icao,
            lat=whole(report.lat_deg, DEGE7_PER_DEG, -900_000_000, 900_000_000),
            lon=whole(report.lon_deg, DEGE7_PER_DEG, -1_800_000_000, 1_800_000_000),
            altitude_type=mavlink.ADSB_ALTITUDE_TYPE_GEOMETRIC,
            altitude=whole(report.alt_m, MM_PER_M, -(2**31), 2**31 - 1),
            heading=whole(math.degrees(course), CDEG_PER_DEG, 0, 35999),
            hor_velocity=whole(report.ground_speed_mps, CM_PER_M, 0, 65535),
            ver_velocity=whole(report.vertical_speed_mps, CM_PER_M, -32768, 32767),
            callsign=report.callsign.upper().encode("ascii", errors="replace"),
            emitter_type=int(report.emitter_type),
            tslc=int(min(max(report.tslc_s, 0.0), 255.0)),
            flags=int(report.flags),
            squawk=report.squawk if report.squawk is not None else 0,
        )

    def collision(
        self, conflict: CollisionReport, action: CollisionAction = CollisionAction.REPORT
    ) -> bytes:
        """COLLISION for one conflict (src ADSB, id = ICAO)."""
        return pack_fields(
            self._mav,
            mavlink.MAVLink_collision_message,
            src=mavlink.MAV_COLLISION_SRC_ADSB,
            id=conflict.icao,
            action=int(action),
            threat_level=int(conflict.threat_level),
            time_to_minimum_delta=conflict.tau_s,
            altitude_minimum_delta=conflict.vertical_miss_m,
            horizontal_minimum_delta=conflict.horizontal_miss_m,
        )
