"""Fast seeded noise for the simulators: numpy draws in blocks, handed out one at a time.

``random.Random.gauss`` costs about a microsecond a call; taking the next pre-drawn float
costs a tenth of that, which matters when every robot draws a dozen numbers a frame.
``normal()`` and ``uniform()`` are C-level iterator steps (no Python frame per draw); hot
loops call them directly and scale the normal draw themselves.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from itertools import chain

import numpy as np

__all__ = ["Noise"]

_BLOCK = 2048


class Noise:
    """Standard-normal and uniform draws from a numpy Generator seeded with ``seed``.

    Each stream is drawn in blocks of ``_BLOCK`` and handed out last value first (the
    order a list's ``pop`` gives), a new block being drawn when the previous one is used up.
    """

    __slots__ = ("_gen", "normal", "uniform")

    normal: Callable[[], float]
    """The next standard-normal draw."""
    uniform: Callable[[], float]
    """The next uniform draw in [0, 1)."""

    def __init__(self, seed: int) -> None:
        gen = self._gen = np.random.default_rng(seed)
        self.normal = _stream(lambda: gen.standard_normal(_BLOCK)).__next__
        self.uniform = _stream(lambda: gen.random(_BLOCK)).__next__

    def gauss(self, sd: float) -> float:
        """A normal draw with mean 0 and standard deviation ``sd``."""
        return self.normal() * sd

    def random(self) -> float:
        """A uniform draw in [0, 1)."""
        return self.uniform()

    def integers(self, low: int, high: int) -> int:
        """A uniform integer in [low, high]."""
        return low + int(self.uniform() * (high - low + 1))


def _stream(block: Callable[[], np.ndarray]) -> Iterator[float]:
    """Endless floats: each new ``block()`` (drawn only when needed), last value first."""
    return chain.from_iterable(iter(lambda: block()[::-1].tolist(), None))
