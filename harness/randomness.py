"""The run's random streams: one seed, independent named streams for each component.

Every stream is derived from the scenario seed and the component's name alone, so adding a
component or an aircraft never changes another component's random numbers.
"""

import hashlib

import numpy as np


class RandomStreams:
    """Named ``numpy.random.Generator`` streams from one seed.

    Parameters
    ----------
    seed : int
        The run's seed.
    """

    def __init__(self, seed: int) -> None:
        self.seed = seed

    def stream(self, name: str) -> np.random.Generator:
        """The generator for a named component (the same name gives the same stream)."""
        digest = hashlib.sha256(name.encode()).digest()
        key = int.from_bytes(digest[:8], "little")
        return np.random.default_rng(np.random.SeedSequence([self.seed, key]))

    def pilot(self, aircraft_id: str) -> np.random.Generator:
        """The stream of an aircraft's pilot (its sensor noise)."""
        return self.stream(f"pilot/{aircraft_id}")
