"""Team radio with delay, loss and a payload limit (the seed's lossy wireless, 4.4.1).

A message sent in frame f reaches each teammate (never the sender, never the other team)
in frame ``f + delay`` (plus up to ``jitter`` frames), or is lost with probability
``loss``, independently per receiver. Payloads over ``payload_limit`` bytes of JSON are
refused with RadioError; the robot's Command checks the same limit first.
"""

from __future__ import annotations

import json
import random
from collections import defaultdict
from dataclasses import dataclass
from typing import Any, Optional

from skills.contract import RadioMessage

__all__ = ["Radio", "RadioConfig", "RadioError"]


# The payload's size as sent: compact JSON. One encoder for all (json.dumps with separators
# builds a new one per call); it writes the same bytes as json.dumps(payload, separators=...).
_encode_json = json.JSONEncoder(separators=(",", ":")).encode
# RadioMessage(*fields) without namedtuple's Python-level __new__ (all fields given).
_new = tuple.__new__


class RadioError(ValueError):
    """A payload the radio cannot carry."""


@dataclass(frozen=True)
class RadioConfig:
    """Delay and jitter in frames, loss probability, payload limit in bytes."""

    delay: int = 2
    jitter: int = 1
    loss: float = 0.05
    payload_limit: int = 256

    def __post_init__(self) -> None:
        if self.delay < 0 or self.jitter < 0:
            raise ValueError(f"RadioConfig: delay={self.delay} and jitter={self.jitter} must be >= 0")
        if not 0.0 <= self.loss <= 1.0:
            raise ValueError(f"RadioConfig: loss={self.loss} must be a probability in [0, 1]")
        if self.payload_limit <= 0:
            raise ValueError(f"RadioConfig: payload_limit={self.payload_limit} must be positive")


class Radio:
    """Carries messages between robots of the same team; deterministic for a seed."""

    def __init__(self, config: RadioConfig = RadioConfig(), seed: int = 0) -> None:
        self.config = config
        self._rng = random.Random(seed)
        self._queue: dict[int, list[tuple[int, RadioMessage]]] = defaultdict(list)
        self._teams: dict[int, int] = {}
        self._members: dict[int, list[int]] = {}  # team -> its robots (from _teams, for send)
        self.sent = 0
        self.delivered = 0
        self.lost = 0

    def join(self, number: int, team: int) -> None:
        """Register robot ``number`` as a member of ``team``."""
        self._teams[number] = team
        # each team's receivers, in the order of self._teams (a robot joining again keeps its place)
        self._members = {t: [n for n, their in self._teams.items() if their == t]
                         for t in set(self._teams.values())}

    def send(self, sender: int, payload: Any, frame: int, size: Optional[int] = None) -> None:
        """Broadcast ``payload`` from ``sender`` to its teammates.

        ``size`` is the payload's JSON size in bytes if the caller already knows it (a
        Command measured it when it was said); otherwise it is measured here.
        """
        team = self._teams.get(sender)
        if team is None:
            raise RadioError(f"radio: robot {sender} has not joined; call join(number, team) first")
        cfg = self.config
        if size is None:
            size = len(_encode_json(payload).encode())
        if size > cfg.payload_limit:
            raise RadioError(
                f"radio: robot {sender}'s message at frame {frame} is {size} bytes, over the "
                f"{cfg.payload_limit}-byte payload limit"
            )
        rng, loss, jitter = self._rng, cfg.loss, cfg.jitter
        due = frame + cfg.delay
        message = _new(RadioMessage, (sender, payload, frame))
        self.sent += 1
        spread = jitter + 1
        bits = spread.bit_length()
        for receiver in self._members[team]:
            if receiver == sender:
                continue
            if loss and rng.random() < loss:
                self.lost += 1
                continue
            arrival = due
            if jitter:
                # rng.randrange(spread), drawn as CPython's Random._randbelow draws it (the same
                # numbers for a seed), without randrange's Python-level calls
                r = rng.getrandbits(bits)
                while r >= spread:
                    r = rng.getrandbits(bits)
                arrival += r
            self._queue[receiver].append((arrival, message))

    def receive(self, receiver: int, frame: int) -> tuple[RadioMessage, ...]:
        """Messages arriving at ``receiver`` by ``frame``, in send order."""
        queue = self._queue.get(receiver)
        if not queue:
            return ()
        for t, _ in queue:
            if t <= frame:
                break
        else:
            return ()  # nothing due yet (the usual case between sends)
        due = [m for t, m in queue if t <= frame]
        self._queue[receiver] = [(t, m) for t, m in queue if t > frame]
        self.delivered += len(due)
        return tuple(due)
