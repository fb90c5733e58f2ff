"""Fast seeded noise for the simulators: numpy draws in blocks, handed out one at a time.

``random.Random.gauss`` costs about a microsecond a call; popping a pre-drawn float costs
a tenth of that, which matters when every robot draws a dozen numbers a frame.
"""

from __future__ import annotations

import numpy as np

__all__ = ["Noise"]

_BLOCK = 2048


class Noise:
    """Standard-normal and uniform draws from a numpy Generator seeded with ``seed``."""

    __slots__ = ("_gen", "_normal", "_uniform")

    def __init__(self, seed: int) -> None:
        self._gen = np.random.default_rng(seed)
        self._normal: list[float] = []
        self._uniform: list[float] = []

    def gauss(self, sd: float) -> float:
        """A normal draw with mean 0 and standard deviation ``sd``."""
        normal = self._normal
        if not normal:
            self._normal = normal = self._gen.standard_normal(_BLOCK).tolist()
        return normal.pop() * sd

    def random(self) -> float:
        """A uniform draw in [0, 1)."""
        uniform = self._uniform
        if not uniform:
            self._uniform = uniform = self._gen.random(_BLOCK).tolist()
        return uniform.pop()

    def integers(self, low: int, high: int) -> int:
        """A uniform integer in [low, high]."""
        return low + int(self.random() * (high - low + 1))
