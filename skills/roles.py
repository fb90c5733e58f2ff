"""Role negotiation by ball-control claims (NimbRo 2007, section VIII), over a lossy radio.

The paper: "the field players negotiate roles by claiming ball control. While no player is
in control of the ball, all players attack. If one of the players takes control, the other
player switches to the defensive role. A player may claim ball control, if it is not
already claimed, relative ball position and angle are within a certain threshold, and the
player is positioned better behind the ball than the other field player. As soon as the
relative ball position and angle exceed a larger threshold or the player detects a fall or
performed a kick, it abandons ball control." A positioning utility, sent over the radio,
says who is positioned better; and "the goalkeeper switches its role to field player, if
the ball gets closer than a certain distance".

:class:`BallControl` is one player's side of it, fed once a frame (``step``), its
messages said on the radio (``messages``). Exactly:

- A teammate's claim, as heard: ``[start frame or -1, utility]``, with the frame the message
  was sent; a teammate not heard from for ``CLAIM_TIMEOUT`` is forgotten (a lost robot
  claims nothing).
- This player claims ball control when it does not claim, no teammate's claim is known,
  the ball is nearer than ``CLAIM_DISTANCE`` and within ``CLAIM_ANGLE`` of its heading,
  its utility beats every known teammate's by ``UTILITY_MARGIN``, and it has neither fallen
  nor kicked this frame (the paper's reasons to abandon a claim are no frame to begin one).
- It abandons the claim on a fall, after its own kick, when the ball is beyond
  ``RELEASE_DISTANCE`` or ``RELEASE_ANGLE`` (the larger thresholds), or when it hears a
  teammate's claim that began earlier (the same frame: the lower robot number keeps it).
  Two claims made within a radio delay of each other so resolve once either hears the
  other, and both agree which stands: a claim's start frame does not change.
- Its role: ``offensive`` while it claims or no claim is known, ``defensive`` while a
  teammate claims. A goalie takes part only while the ball is nearer than
  ``GOALIE_CLEARANCE`` and is ``goalie`` otherwise (it never claims from its line).
- Its message, ``{CLAIM_KEY: [start or -1, utility]}``, is said ``COPIES`` times a frame:
  a lossy radio must then lose ``COPIES`` messages in a row for each frame it hides.

The paper gives no numbers; the thresholds here are ours, named so.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from typing import Any, Optional

from .contract import FRAME_RATE, RadioMessage

__all__ = [
    "CLAIM_ANGLE", "CLAIM_DISTANCE", "CLAIM_KEY", "CLAIM_TIMEOUT", "COPIES", "GOALIE_CLEARANCE",
    "RELEASE_ANGLE", "RELEASE_DISTANCE", "UTILITY_MARGIN", "BallControl", "positioning_utility",
]

CLAIM_KEY = "bc"  # the radio payload's key
CLAIM_DISTANCE = 0.5  # m from the body centre: near enough to claim the ball (ours)
CLAIM_ANGLE = 0.6  # rad off the heading (ours)
RELEASE_DISTANCE = 0.9  # m: the larger threshold beyond which a claim is abandoned (ours)
RELEASE_ANGLE = 1.2  # rad (ours)
UTILITY_MARGIN = 0.05  # a claimant's utility beats every teammate's by this much (ours)
CLAIM_TIMEOUT = 1.0  # s without a teammate's message: forget what it said (ours)
GOALIE_CLEARANCE = 0.8  # m: a ball this near makes the goalie a field player (ours)
COPIES = 2  # messages a frame


class BallControl:
    """One player's ball-control claim and role (see the module); ``step`` once a frame."""

    def __init__(self, number: int, goalie: bool = False) -> None:
        self.number = number
        self.goalie = goalie
        self.start: Optional[int] = None  # the frame this player's claim began, None if none
        self.utility = 0.0
        self.role = "goalie" if goalie else "offensive"
        self._heard: dict[int, tuple[int, float, int]] = {}  # teammate -> (start or -1, utility, sent)

    @property
    def claiming(self) -> bool:
        return self.start is not None

    def hear(self, messages: Iterable[RadioMessage]) -> None:
        """Take in teammates' claim messages (any other message is ignored)."""
        for sender, payload, sent in messages:
            if sender == self.number or not isinstance(payload, dict):
                continue
            claim = payload.get(CLAIM_KEY)
            if not (isinstance(claim, list) and len(claim) == 2):
                continue
            known = self._heard.get(sender)
            if known is None or sent >= known[2]:  # delayed copies arrive out of order
                try:
                    self._heard[sender] = (int(claim[0]), float(claim[1]), int(sent))
                except (TypeError, ValueError):
                    continue

    def known_claim(self, frame: int) -> Optional[tuple[int, int]]:
        """The earliest teammate claim heard and not stale: (start frame, robot number), or None."""
        stale = frame - CLAIM_TIMEOUT * FRAME_RATE
        claims = [(start, n) for n, (start, _, sent) in self._heard.items() if start >= 0 and sent >= stale]
        return min(claims) if claims else None

    def step(self, frame: int, ball_distance: float, ball_angle: float, utility: float,
             radio: Iterable[RadioMessage] = (), fallen: bool = False, kicked: bool = False) -> str:
        """One frame: hear the radio, claim or abandon, and return this player's role."""
        self.hear(radio)
        self.utility = utility
        other = self.known_claim(frame)
        if self.goalie and not ball_distance < GOALIE_CLEARANCE:
            self.start = None
            self.role = "goalie"
            return self.role
        angle = abs(ball_angle)
        if self.start is not None:
            beaten = other is not None and other < (self.start, self.number)
            near = ball_distance <= RELEASE_DISTANCE and angle <= RELEASE_ANGLE
            if fallen or kicked or beaten or not near:
                self.start = None
        elif (other is None and not fallen and not kicked and ball_distance < CLAIM_DISTANCE
              and angle < CLAIM_ANGLE):
            stale = frame - CLAIM_TIMEOUT * FRAME_RATE
            rivals = [u for _, u, sent in self._heard.values() if sent >= stale]
            if all(utility > u + UTILITY_MARGIN for u in rivals):
                self.start = frame
        self.role = "offensive" if self.start is not None or other is None else "defensive"
        return self.role

    def messages(self) -> list[dict[str, Any]]:
        """What to say this frame: the claim (or -1) and the utility, ``COPIES`` times."""
        payload = {CLAIM_KEY: [self.start if self.start is not None else -1, round(self.utility, 3)]}
        return [payload] * COPIES


def positioning_utility(deviation: float, scale: float = 0.5) -> float:
    """NimbRo's positioning utility from the deviation (m) from the target behind the ball:
    1 on the spot, falling off with ``scale`` (ours)."""
    return math.exp(-max(0.0, deviation) / scale)
