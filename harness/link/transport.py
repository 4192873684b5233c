"""The link's transports: real UDP sockets, or an in-memory network for campaigns.

Both carry the same MAVLink bytes between the same endpoints (the traffic feed, the sense
station, the ground station), through the same sensor model and receiver. UDP (the default,
``link.transport: udp``) is the real link of a single run. The in-memory network
(``link.transport: memory``) delivers a datagram into the destination's queue at ``send``:
nothing waits on the wall clock, no port is taken, and many runs on one machine never share
a socket — what a campaign of thousands of runs needs. A datagram to an address nobody
listens on is dropped, as UDP drops it.
"""

from collections import deque
from typing import Protocol

from harness.link.udp import UdpEndpoint

TRANSPORTS = ("udp", "memory")
_FIRST_PORT = 40000  # the in-memory network's first kernel-chosen port stand-in


class Endpoint(Protocol):
    """What the feed and the station need of a datagram endpoint (:class:`UdpEndpoint`)."""

    synchronous: bool
    """True when every datagram sent is already in its destination's queue (no wait helps)."""

    @property
    def address(self) -> tuple[str, int]: ...
    def connect(self, sender: tuple[str, int]) -> None: ...
    def send(self, data: bytes, addr: tuple[str, int] | None = None) -> None: ...
    def drain_with_source(self, max_datagrams: int | None = None) -> list[tuple[bytes, tuple]]: ...
    def drain(self, max_datagrams: int | None = None) -> list[bytes]: ...
    def fileno(self) -> int: ...
    def close(self) -> None: ...


class EndpointFactory(Protocol):
    """Opens an endpoint: the signature of :class:`UdpEndpoint`'s constructor."""

    def __call__(
        self,
        host: str = ...,
        port: int = ...,
        peer: tuple[str, int] | None = ...,
        shared: bool = ...,
    ) -> Endpoint: ...


class MemoryEndpoint:
    """An endpoint of a :class:`MemoryNetwork`; the interface of :class:`UdpEndpoint`."""

    synchronous = True

    def __init__(
        self, network: "MemoryNetwork", address: tuple[str, int], peer: tuple[str, int] | None
    ) -> None:
        self._network = network
        self._address = address
        self._queue: deque[tuple[bytes, tuple[str, int]]] = deque()
        self._connected: tuple[str, int] | None = None
        self.peer = peer
        self.closed = False

    @property
    def address(self) -> tuple[str, int]:
        """The bound (host, port)."""
        return self._address

    @property
    def port(self) -> int:
        """The bound port."""
        return self._address[1]

    def connect(self, sender: tuple[str, int]) -> None:
        """Receive ``sender``'s datagrams to this address on this endpoint alone."""
        self._connected = sender
        self._network.attach_connected(self, sender)

    def send(self, data: bytes, addr: tuple[str, int] | None = None) -> None:
        """Deliver one datagram to ``addr`` (or the default peer).

        Raises
        ------
        ValueError
            If neither ``addr`` nor a default peer is given.
        """
        target = addr if addr is not None else self.peer
        if target is None:
            raise ValueError("no destination: pass addr or construct the endpoint with peer")
        self._network.deliver(self._address, target, bytes(data))

    def put(self, data: bytes, source: tuple[str, int]) -> None:
        """Queue a datagram that arrived (called by the network)."""
        self._queue.append((data, source))

    def drain_with_source(self, max_datagrams: int | None = None) -> list[tuple[bytes, tuple]]:
        """Every queued datagram with its source address, oldest first."""
        out: list[tuple[bytes, tuple]] = []
        while self._queue and (max_datagrams is None or len(out) < max_datagrams):
            out.append(self._queue.popleft())
        return out

    def drain(self, max_datagrams: int | None = None) -> list[bytes]:
        """Every queued datagram's payload, oldest first."""
        return [data for data, _ in self.drain_with_source(max_datagrams)]

    def fileno(self) -> int:
        """No file descriptor: an in-memory endpoint is never waited on."""
        raise OSError("an in-memory endpoint has no file descriptor")

    def close(self) -> None:
        """Leave the network."""
        self.closed = True
        self._network.detach(self)


class MemoryNetwork:
    """The datagram network of one run, in memory: addresses to endpoints."""

    def __init__(self) -> None:
        self._bound: dict[tuple[str, int], MemoryEndpoint] = {}
        self._connected: dict[tuple[tuple[str, int], tuple[str, int]], MemoryEndpoint] = {}
        self._next_port = _FIRST_PORT

    def endpoint(
        self,
        host: str = "127.0.0.1",
        port: int = 0,
        peer: tuple[str, int] | None = None,
        shared: bool = False,
    ) -> MemoryEndpoint:
        """Bind an endpoint (port 0: the next free one).

        Raises
        ------
        OSError
            The address is taken and ``shared`` is False, as ``bind`` raises.
        """
        if port == 0:
            while (host, self._next_port) in self._bound:
                self._next_port += 1
            port = self._next_port
            self._next_port += 1
        address = (host, port)
        if address in self._bound and not shared:
            raise OSError(98, "Address already in use")
        ep = MemoryEndpoint(self, address, peer)
        self._bound.setdefault(address, ep)
        return ep

    def attach_connected(self, ep: MemoryEndpoint, sender: tuple[str, int]) -> None:
        """``ep`` takes the datagrams from ``sender`` to its address."""
        if self._bound.get(ep.address) is ep:
            del self._bound[ep.address]
        self._connected[(ep.address, sender)] = ep

    def deliver(self, source: tuple[str, int], target: tuple[str, int], data: bytes) -> None:
        """Queue ``data`` at the endpoint that receives ``source``'s datagrams to ``target``."""
        ep = self._connected.get((target, source)) or self._bound.get(target)
        if ep is not None:
            ep.put(data, source)

    def detach(self, ep: MemoryEndpoint) -> None:
        """Forget a closed endpoint."""
        self._bound = {a: e for a, e in self._bound.items() if e is not ep}
        self._connected = {k: e for k, e in self._connected.items() if e is not ep}


def endpoint_factory(transport: str) -> EndpointFactory:
    """The endpoint constructor of a transport: UDP sockets, or a fresh in-memory network.

    Raises
    ------
    ValueError
        An unknown transport.
    """
    if transport == "udp":
        return UdpEndpoint
    if transport == "memory":
        return MemoryNetwork().endpoint
    raise ValueError(f"unknown link transport {transport!r}; expected one of {TRANSPORTS}")


__all__ = [
    "TRANSPORTS",
    "Endpoint",
    "EndpointFactory",
    "MemoryEndpoint",
    "MemoryNetwork",
    "endpoint_factory",
]
