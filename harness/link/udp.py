"""Thin non-blocking UDP endpoints on the loopback interface.

An endpoint binds to port 0 by default, so the kernel picks a free port and parallel runs
never collide; ``UdpEndpoint.port`` reports it. ``send`` writes one datagram; ``drain``
returns every datagram already waiting, without blocking.
"""

import socket
from types import TracebackType

LOOPBACK = "127.0.0.1"
MAX_DATAGRAM_BYTES = 65535  # largest UDP payload that can arrive
RECV_BUFFER_BYTES = 1 << 20  # [B] requested kernel receive buffer, room for bursts


class UdpEndpoint:
    """A bound, non-blocking UDP socket.

    Parameters
    ----------
    host : str
        Address to bind, loopback by default.
    port : int
        Port to bind; 0 lets the kernel choose.
    peer : tuple[str, int] | None
        Default destination of ``send``.
    shared : bool
        Let a second endpoint bind the same address (``SO_REUSEADDR``), as a socket
        :meth:`connect`-ed to one sender does beside the one that listens to everyone.
    """

    synchronous = False  # datagrams take the kernel's time: the station may wait for them

    def __init__(
        self,
        host: str = LOOPBACK,
        port: int = 0,
        peer: tuple[str, int] | None = None,
        shared: bool = False,
    ) -> None:
        self._sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            if shared:
                self._sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
            self._sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, RECV_BUFFER_BYTES)
            self._sock.bind((host, port))
            self._sock.setblocking(False)
        except OSError:
            self._sock.close()
            raise
        self.peer = peer
        # One receive buffer for every datagram: ``recvfrom(65535)`` allocates 64 KiB per call
        # and shrinks it, which leaves the heap growing by about 64 KiB for each datagram held
        # until the drain returns (tens of MB in a flood).
        self._buffer = bytearray(MAX_DATAGRAM_BYTES)
        self._view = memoryview(self._buffer)

    @property
    def address(self) -> tuple[str, int]:
        """The bound (host, port)."""
        host, port = self._sock.getsockname()[:2]
        return str(host), int(port)

    @property
    def port(self) -> int:
        """The bound port."""
        return self.address[1]

    def connect(self, sender: tuple[str, int]) -> None:
        """Accept datagrams from ``sender`` only.

        The kernel then queues that sender's datagrams on this socket alone, ahead of any
        unconnected socket bound to the same address (which gets everyone else's): a flood
        from elsewhere can neither fill this socket's buffer nor delay its datagrams.
        """
        self._sock.connect(sender)

    def send(self, data: bytes, addr: tuple[str, int] | None = None) -> None:
        """Send one datagram to ``addr`` (or the default peer).

        Raises
        ------
        ValueError
            If neither ``addr`` nor a default peer is given.
        """
        target = addr if addr is not None else self.peer
        if target is None:
            raise ValueError("no destination: pass addr or construct the endpoint with peer")
        self._sock.sendto(data, target)

    def drain_with_source(self, max_datagrams: int | None = None) -> list[tuple[bytes, tuple]]:
        """Every pending datagram with its source address, oldest first, without blocking."""
        out: list[tuple[bytes, tuple]] = []
        view = self._view
        while max_datagrams is None or len(out) < max_datagrams:
            try:
                n, src = self._sock.recvfrom_into(self._buffer)
            except BlockingIOError:
                break
            except ConnectionRefusedError:
                # An ICMP port-unreachable from an earlier send; not a datagram, keep reading.
                continue
            out.append((bytes(view[:n]), src))
        return out

    def drain(self, max_datagrams: int | None = None) -> list[bytes]:
        """Every pending datagram's payload, oldest first, without blocking."""
        return [data for data, _ in self.drain_with_source(max_datagrams)]

    def fileno(self) -> int:
        """The socket's file descriptor (for ``select``)."""
        return self._sock.fileno()

    def close(self) -> None:
        """Close the socket."""
        self._sock.close()

    def __enter__(self) -> "UdpEndpoint":
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.close()
