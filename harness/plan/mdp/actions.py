"""Chapter 6's action sets and slip kernels: 8 compass moves (2-D), a 9-move forward fan (3-D).

An action is an intended one-cell move; the UAV makes it with probability 0.9 and slips to a
nearby move otherwise (eq. (63), Fig 6.2 and L1471). ``kernel[a, b]`` is the probability of
moving by ``offsets[b]`` when ``a`` is chosen, so outcomes are always moves of the set itself.

2-D (Fig 6.1, Fig 6.2)
----------------------
Grid axes (x east, y north). The eight moves in compass order N, NE, E, SE, S, SW, W, NW form a
ring; Fig 6.2's kernel for N (N 0.9; NE, NW 0.04; E, W 0.01; S, SE, SW 0) is rotated to every
action: the intended move 0.9, its two ring neighbours (45° off) 0.04 each, the two moves 90°
off 0.01 each, nothing backwards.

3-D (Fig 6.8, L1470–L1471)
--------------------------
Grid axes (x east, y north, z up). The thesis lists nine moves, North, North-East, North-West,
Up, Up-East, Up-West, Down, Down-East, Down-West, and no South, East or West: read as a
forward fan, every move goes one cell north, with a lateral step l ∈ {−1 (W), 0, +1 (E)} and a
vertical step v ∈ {−1 (Down), 0, +1 (Up)}: "Up" is north and up one cell (a 5.7° climb with
100 m × 10 m cells), "Up-East" north, east and up. L1471 gives the kernel of North only: N 0.9;
NE, NW 0.04; Up, Down 0.01. For every action (l, v) the same pattern is used on the 3 × 3 fan:
the two lateral neighbours (l ± 1, v) 0.04 each, the two vertical neighbours (l, v ± 1) 0.01
each. At the edge of the fan a neighbour outside it is reflected back inside (l = +1's
neighbour l + 1 = 2 becomes l = 0), so the intended move keeps its 0.9 for every action and a
lateral slip is still a lateral slip: NE → N 0.08, Up-NE 0.01, Down-NE 0.01; Up-E → Up 0.08,
NE 0.02 (reflected twice). The thesis does not say what happens at the fan's edge.
"""

from dataclasses import dataclass

import numpy as np

__all__ = ["ActionSet", "actions_2d", "actions_3d"]

P_INTENDED = 0.9  # eq. (63), Fig 6.2
P_NEIGHBOUR = 0.04  # Fig 6.2: 45° off (2-D); lateral neighbour (3-D, L1471)
P_SIDE = 0.01  # Fig 6.2: 90° off (2-D); vertical neighbour (3-D, L1471)


@dataclass(frozen=True, eq=False)
class ActionSet:
    """Named one-cell moves and their slip kernel.

    Attributes
    ----------
    names : tuple of str
        Action names, length A.
    offsets : numpy.ndarray
        Cell offsets of the moves, shape (A, ndim), int, axis order = grid axes.
    kernel : numpy.ndarray
        ``kernel[a, b]`` = P(move by ``offsets[b]`` | action ``a``), shape (A, A); rows sum to 1.
    """

    names: tuple[str, ...]
    offsets: np.ndarray
    kernel: np.ndarray

    def __post_init__(self) -> None:
        a = len(self.names)
        if self.offsets.ndim != 2 or self.offsets.shape[0] != a:
            raise ValueError(f"offsets: expected shape ({a}, ndim), got {self.offsets.shape}")
        if self.kernel.shape != (a, a):
            raise ValueError(f"kernel: expected shape ({a}, {a}), got {self.kernel.shape}")
        if np.any(self.kernel < 0.0) or not np.allclose(self.kernel.sum(axis=1), 1.0):
            raise ValueError("kernel: rows must be probabilities summing to 1")

    @property
    def n_actions(self) -> int:
        """A, the number of actions."""
        return len(self.names)

    @property
    def ndim(self) -> int:
        """Number of grid axes the moves act on (2 or 3)."""
        return int(self.offsets.shape[1])


def actions_2d() -> ActionSet:
    """The eight compass moves of Fig 6.1 with Fig 6.2's kernel rotated to each action.

    Returns
    -------
    ActionSet
        Names N, NE, E, SE, S, SW, W, NW; offsets (dx east, dy north) in cells, shape (8, 2).
    """
    names = ("N", "NE", "E", "SE", "S", "SW", "W", "NW")
    offsets = np.array(
        [(0, 1), (1, 1), (1, 0), (1, -1), (0, -1), (-1, -1), (-1, 0), (-1, 1)], dtype=np.int64
    )
    kernel = np.zeros((8, 8))
    for a in range(8):  # eq. (63), Fig 6.2, rotated by 45° per action
        kernel[a, a] = P_INTENDED
        kernel[a, (a + 1) % 8] = kernel[a, (a - 1) % 8] = P_NEIGHBOUR
        kernel[a, (a + 2) % 8] = kernel[a, (a - 2) % 8] = P_SIDE
    return ActionSet(names, offsets, kernel)


def _reflect(k: int) -> int:
    """A fan index −2..2 reflected into −1..1 at the fan's edge."""
    return 2 - k if k > 1 else (-2 - k if k < -1 else k)


def actions_3d() -> ActionSet:
    """The nine forward-fan moves of Fig 6.8 with L1471's kernel (see the module docstring).

    Returns
    -------
    ActionSet
        Names N, NE, NW, Up, Up-E, Up-W, Down, Down-E, Down-W; offsets (dx east, dy north,
        dz up) in cells, every dy = +1, shape (9, 3).
    """
    names = ("N", "NE", "NW", "Up", "Up-E", "Up-W", "Down", "Down-E", "Down-W")
    fan = [(0, 0), (1, 0), (-1, 0), (0, 1), (1, 1), (-1, 1), (0, -1), (1, -1), (-1, -1)]
    offsets = np.array([(lat, 1, v) for lat, v in fan], dtype=np.int64)
    index = {lv: i for i, lv in enumerate(fan)}
    kernel = np.zeros((9, 9))
    for a, (lat, v) in enumerate(fan):  # L1471's kernel of North, moved over the fan
        kernel[a, a] += P_INTENDED
        for dl in (-1, 1):
            kernel[a, index[(_reflect(lat + dl), v)]] += P_NEIGHBOUR
        for dv in (-1, 1):
            kernel[a, index[(lat, _reflect(v + dv))]] += P_SIDE
    return ActionSet(names, offsets, kernel)
