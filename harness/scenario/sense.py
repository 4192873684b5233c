"""Scenario sections of the sensing side: the MAVLink traffic link and conflict detection."""

import ipaddress
import socket
from typing import Annotated, Literal

from pydantic import Field, field_validator

from harness.scenario.base import StrictModel as _Strict


class Endpoint(_Strict):
    """A UDP address. Port 0 lets the kernel pick a free port, so parallel runs never collide."""

    host: str = "127.0.0.1"
    port: Annotated[int, Field(ge=0, le=65535)] = 0

    @field_validator("host")
    @classmethod
    def _resolvable(cls, value: str) -> str:
        # Resolved now, so an unknown name is a located error before anything runs.
        try:
            ipaddress.IPv4Address(value)
            return value
        except ValueError:
            pass
        try:
            socket.getaddrinfo(value, None, socket.AF_INET, socket.SOCK_DGRAM)
        except (OSError, UnicodeError):
            raise ValueError(
                f"host {value!r} does not resolve to an IPv4 address, expected an address"
                " such as 127.0.0.1 or a name this machine resolves"
            ) from None
        return value


class SensorSpec(_Strict):
    """The ADS-B sensor model applied to each intruder's truth before it is sent.

    Defaults: noise-free reports at 5 Hz with no latency and no loss. Chapter 5 of the thesis
    uses 1.5 m/s on velocity and 0.01 rad on angles.
    """

    rate_hz: Annotated[float, Field(gt=0.0, le=100.0)] = 5.0
    pos_sigma_m: Annotated[float, Field(ge=0.0, le=10_000.0)] = 0.0  # ADS-B NACp 0 is 18.5 km
    vel_sigma_mps: Annotated[float, Field(ge=0.0, le=100.0)] = 0.0
    att_sigma_rad: Annotated[float, Field(ge=0.0, le=3.2)] = 0.0
    latency_s: Annotated[float, Field(ge=0.0, le=10.0)] = 0.0
    drop_prob: Annotated[float, Field(ge=0.0, lt=1.0)] = 0.0


class LinkSpec(_Strict):
    """The MAVLink-over-UDP link standing in for the thesis's LAN.

    ``traffic`` is the socket the intruders' ADS-B reports leave from (the flight simulator's
    side); ``receiver`` is the sense-and-avoid side's socket; ``ground_station`` receives the
    ownship's HEARTBEAT, GLOBAL_POSITION_INT, ATTITUDE and a COLLISION per threat (null: none),
    from MAVLink system ``system_id``. The default, 127.0.0.1:14550 as system 1, is where
    QGroundControl and MAVProxy listen; two runs at once, or another user's ground station on
    the machine, then see each other's vehicles — give each run its own port or system id
    (``harness run --gcs HOST:PORT --system-id N``). ``transport: memory`` carries the same
    bytes through a network in memory instead of sockets (no wall-clock waits, no ports: for
    campaigns, ``harness.link.transport``); a ground station is then never reached.
    """

    transport: Literal["udp", "memory"] = "udp"
    traffic: Endpoint = Endpoint()
    receiver: Endpoint = Endpoint()
    ground_station: Endpoint | None = Endpoint(port=14550)
    system_id: Annotated[int, Field(ge=1, le=254)] = 1  # 255 is the ground stations' own
    telemetry_hz: Annotated[float, Field(gt=0.0, le=50.0)] = 5.0
    sensor: SensorSpec = SensorSpec()
    stale_after_s: Annotated[float, Field(gt=0.0, le=3600.0)] = 5.0
    receive_timeout_s: Annotated[float, Field(gt=0.0, le=10.0)] = 1.0

    @field_validator("ground_station", mode="before")
    @classmethod
    def _null_ground_station(cls, value: object) -> object:
        return None if value in ("none", "off", False) else value


class DetectSpec(_Strict):
    """Conflict detection (thesis chapter 3): CPA and the probability of conflict, eqs. 11–17.

    A tracked intruder is in conflict when 0 < τ ≤ ``lookahead_s`` and P > ``p_na``.
    """

    rate_hz: Annotated[float, Field(gt=0.0, le=120.0)] = 10.0
    d_safe_m: Annotated[float, Field(gt=0.0, le=100_000.0)] = 1852.0
    p_na: Annotated[float, Field(ge=0.0, lt=1.0)] = 0.1
    lookahead_s: Annotated[float, Field(gt=0.0, le=3600.0)] = 120.0
    high_threat_tau_s: Annotated[float, Field(gt=0.0, le=3600.0)] = 35.0
