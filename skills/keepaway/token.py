"""Token-passing role switching (seed 001, 4.4.1), made safe on a lossy, delayed, reordering radio.

Only the holder of the token is the attacker. The token carries a sequence number that
grows by one at every hand-over, so stale copies are recognised:

- a supporter may ``request`` the token; the attacker decides (``give``) whether to hand it
  over and to whom;
- on giving, the attacker becomes supporter *at once* and re-sends ``TOKEN(seq, to)``
  every frame until the receiver acknowledges that sequence number (the seed re-sent it
  N times; re-sending until acknowledged means a dropped message can never lose the
  token);
- a robot that receives a token newer than any it has seen becomes attacker and
  acknowledges; duplicates are acknowledged again and otherwise ignored;
- the attacker announces ``HOLDER(seq)`` every ``heartbeat_frames``; a robot that believes it
  is attacker and hears a holder with a higher sequence number yields (cannot happen
  unless a robot restarts, but it bounds any double-attacker state to one message).

While a token is in flight there are two supporters for a moment (seed: "usually very
short"); there are never two attackers. Messages are small JSON values keyed by
``skills.radio_keys``: ``{TOKEN: [seq, to]}``, ``{ACK: seq}``, ``{REQUEST: seq}``,
``{HOLDER: seq}``. The logic is plain code, testable without a simulator
(``tests/skills/keepaway/test_token.py``).

The tuned values are :data:`TOKEN_PROTOCOL` (:class:`TokenProtocolParams`), read when used,
so a hot reload of an edited value takes effect at once.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any, Optional

from ..radio_keys import ACK, HOLDER, REQUEST, TOKEN, TOKEN_KEYS

__all__ = ["TOKEN_PROTOCOL", "TokenAgent", "TokenProtocolParams", "token_messages"]


@dataclass(frozen=True)
class TokenProtocolParams:
    """How often the protocol repeats itself (:class:`TokenAgent`)."""

    heartbeat_frames: int = 5  # frames between the attacker's HOLDER announcements
    request_every: int = 5  # frames between repeated token requests from one supporter


TOKEN_PROTOCOL = TokenProtocolParams()


@dataclass
class TokenAgent:
    """One robot's side of the protocol. Feed it the radio each frame, send what it returns."""

    number: int
    holder: bool = False
    seq: int = 0  # highest token sequence number seen anywhere
    held: int = 0  # highest sequence number this robot has held (a token is taken once)
    pending: Optional[tuple[int, int]] = None  # (seq, receiver) of a token being handed over
    requests: set[int] = field(default_factory=set)  # who asked for the token (attacker side)
    _outbox: list[Any] = field(default_factory=list)
    _frame: int = 0
    _last_request: int = field(default_factory=lambda: -TOKEN_PROTOCOL.request_every)

    @classmethod
    def starting(cls, number: int, first_holder: int) -> TokenAgent:
        """The agent of robot ``number`` when ``first_holder`` starts with the token (seq 1)."""
        holder = number == first_holder
        return cls(number, holder=holder, seq=1, held=1 if holder else 0)

    @property
    def attacker(self) -> bool:
        """True while this robot holds the token."""
        return self.holder

    def receive(self, sender: int, payload: Any) -> None:
        """Handle one radio payload from teammate ``sender`` (anything else is ignored)."""
        if not isinstance(payload, dict):
            return
        if TOKEN in payload:
            try:
                seq, to = (int(v) for v in payload[TOKEN])
            except (TypeError, ValueError):
                return
            self._seen(seq)
            if to == self.number:
                if seq > self.held:  # each token is taken once, however often it arrives
                    self.holder, self.held = True, seq
                    self.requests.clear()
                self._outbox.append({ACK: seq})  # always: the giver may have missed an ack
        elif ACK in payload:
            acked = _int(payload[ACK])
            if acked is not None:
                self._seen(acked)
        elif HOLDER in payload:
            announced = _int(payload[HOLDER])
            if announced is not None:
                if self.holder and announced > self.held:
                    self.holder = False  # a newer holder exists: yield
                self._seen(announced)
        elif REQUEST in payload and self.holder:
            self.requests.add(sender)

    def _seen(self, seq: int) -> None:
        """A message carried ``seq``: remember it; a hand-over it confirms has completed."""
        if seq > self.seq:
            self.seq = seq
        if self.pending is not None and seq >= self.pending[0]:
            self.pending = None  # acked, announced by its holder, or already passed on

    def request(self) -> None:
        """As a supporter, ask the attacker for the token (rate-limited)."""
        if not self.holder and self._frame - self._last_request >= TOKEN_PROTOCOL.request_every:
            self._outbox.append({REQUEST: self.seq})
            self._last_request = self._frame

    def give(self, to: int) -> None:
        """As the attacker, hand the token to ``to``; this robot is a supporter from now on."""
        if not self.holder or to == self.number:
            return
        self.holder = False
        self.seq += 1
        self.pending = (self.seq, to)
        self.requests.clear()

    def tick(self) -> list[Any]:
        """End of this robot's frame: the payloads to broadcast now."""
        self._frame += 1
        out = self._outbox
        self._outbox = []
        if self.pending is not None:
            out.append({TOKEN: list(self.pending)})
        if self.holder and self._frame % TOKEN_PROTOCOL.heartbeat_frames == 0:
            out.append({HOLDER: self.held})
        return out


def _int(value: Any) -> Optional[int]:
    try:
        return int(value)
    except (TypeError, ValueError):
        return None


def token_messages(radio: Iterable[Any]) -> list[tuple[int, Any]]:
    """(sender, payload) for the token protocol's messages among a Percept's radio messages."""
    return [(m.sender, m.payload) for m in radio
            if isinstance(m.payload, dict) and any(k in m.payload for k in TOKEN_KEYS)]
