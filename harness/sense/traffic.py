"""The traffic feed: each intruder's state, through the sensor model, as ADS-B over UDP.

This stands in for the flight simulator's LAN output of the thesis (chapter 4.3.1). It is the
only part of the sensing path that reads intruder truth.
"""

from collections import Counter
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from harness.link.adsb import AdsbEncoder, AdsbIdentity, EmitterType
from harness.link.sensor import AdsbSensor, SensorConfig
from harness.link.transport import Endpoint, EndpointFactory
from harness.link.udp import UdpEndpoint
from harness.scenario.model import AircraftSpec, Role
from harness.scenario.sense import LinkSpec, SensorSpec
from harness.world.state import AircraftState


def intruder_icaos(aircraft: list[AircraftSpec]) -> dict[str, int]:
    """ICAO address of every intruder by aircraft id, as the validated scenario gives it.

    Raises
    ------
    RuntimeError
        When an intruder has no address or two share one: the scenario validator assigns
        every intruder a distinct address (``harness.scenario.rules.assign_icaos``), so this
        is an internal error, never a user's.
    """
    out: dict[str, int] = {}
    for a in aircraft:
        if a.role != Role.INTRUDER:
            continue
        if a.icao is None:
            raise RuntimeError(
                f"internal error: intruder {a.id!r} has no ICAO address; the scenario "
                "validator should have assigned one"
            )
        out[a.id] = a.icao
    counts = Counter(out.values())
    shared = [f"{aid}={icao:#08x}" for aid, icao in out.items() if counts[icao] > 1]
    if shared:
        raise RuntimeError(
            f"internal error: the traffic feed's ICAO addresses are not one-to-one "
            f"({', '.join(shared)}); one aircraft would hide another on the link"
        )
    return out


def sensor_config(spec: SensorSpec) -> SensorConfig:
    """The sensor model's configuration from the scenario's ``link.sensor`` section.

    Field for field: the two types have the same fields (tests/scenario/test_spec_configs.py).
    """
    return SensorConfig(**spec.model_dump())


def _emitter(speed_mps: float) -> EmitterType:
    """A plausible ADS-B emitter category from the cruise speed."""
    if speed_mps > 120.0:
        return EmitterType.LARGE
    if speed_mps > 40.0:
        return EmitterType.LIGHT
    return EmitterType.UAV


@dataclass(frozen=True)
class SentDatagram:
    """One datagram the feed sent.

    Attributes
    ----------
    t_s : float
        Simulation time of sending [s].
    icao : int
        The intruder it reports.
    t_sampled_s : float
        When the reported state was sampled [s] (earlier than ``t_s`` by the latency).
    data : bytes
        The MAVLink 2 bytes.
    """

    t_s: float
    icao: int
    t_sampled_s: float
    data: bytes


class TrafficFeed:
    """Publishes ADS-B_VEHICLE datagrams for every intruder.

    Parameters
    ----------
    spec : LinkSpec
        The scenario's link section.
    aircraft : list[AircraftSpec]
        The scenario's aircraft (intruders are fed).
    destination : tuple[str, int]
        The receiving socket's address.
    rng : numpy.random.Generator
        The sensor model's random stream.
    open_endpoint : EndpointFactory
        Opens the feed's endpoint (:mod:`harness.link.transport`; a UDP socket by default).
    """

    def __init__(
        self,
        spec: LinkSpec,
        aircraft: list[AircraftSpec],
        destination: tuple[str, int],
        rng: np.random.Generator,
        open_endpoint: EndpointFactory = UdpEndpoint,
    ) -> None:
        self.config = sensor_config(spec.sensor)
        self._sensor = AdsbSensor(self.config, rng)
        self._encoder = AdsbEncoder()
        self.icaos = intruder_icaos(aircraft)
        speeds = {a.id: a.initial.airspeed_mps for a in aircraft}
        self._identities = {
            icao: AdsbIdentity(
                icao=icao, callsign=aid.upper()[:8], emitter_type=_emitter(speeds[aid])
            )
            for aid, icao in self.icaos.items()
        }
        self.endpoint: Endpoint = open_endpoint(
            spec.traffic.host, spec.traffic.port, peer=destination
        )

    def publish(self, t_s: float, truths: Mapping[str, AircraftState]) -> list[SentDatagram]:
        """Sample, corrupt and send what is due at ``t_s``; returns what was sent."""
        return self.send(self.prepare(t_s, truths))

    def prepare(self, t_s: float, truths: Mapping[str, AircraftState]) -> list[SentDatagram]:
        """Sample, corrupt and encode what is due at ``t_s``, without sending it."""
        by_icao = {icao: truths[aid] for aid, icao in self.icaos.items()}
        return [
            SentDatagram(
                t_s,
                sample.icao,
                sample.t_sampled_s,
                self._encoder.encode(sample.state, self._identities[sample.icao]),
            )
            for sample in self._sensor.step(t_s, by_icao)
        ]

    def send(self, due: list[SentDatagram]) -> list[SentDatagram]:
        """Send prepared datagrams, back to back; returns them."""
        for d in due:
            self.endpoint.send(d.data)
        return due

    def close(self) -> None:
        """Close the socket."""
        self.endpoint.close()
