"""GrabBall (seed 001, 4.3.1.2): take the ball under the chin, and know whether it worked.

Timeline of one run, by the action's counter (seed 3.3.4):

- frames 1-``HEAD_DOWN_FRAMES`` (5): head down, mouth closed, creep forward;
- from frame 6: mouth open to ``GRABBING_MOUTH_OPEN`` and head further down;
- from frame ``CHECK_FRAME`` (18, the time the mouth needs to open fully): the ball is
  under the chin if the chin sensor touches *or* the mouth sensor reads short of the
  command by more than ``STUCK_THRESHOLD`` (the mouth is stuck on the ball).

It fails at once, with a reason, if the ball is too far when it starts, or if the camera
still sees the ball once the head is down and the mouth opening (a ball under the chin
cannot be seen). Success hands over to ``outState`` with the head still down; any other
end (failure, pre-emption, a late finish) closes the mouth and lifts the head in
``finishAction``.
"""

from __future__ import annotations

from typing import Optional

from actionkit import Decision, FinishReason, fail

from .approach import head_distance, turn_to
from .contract import Percept
from .skill import Skill

__all__ = [
    "CHECK_FRAME",
    "GRABBING_MOUTH_OPEN",
    "GRAB_TILT",
    "HEAD_DOWN_FRAMES",
    "GrabBall",
    "ball_under_chin",
]

HEAD_DOWN_FRAMES = 5  # seed 4.3.1.2: "For the first 5 frames, it pushes the head down"
CHECK_FRAME = 18  # seed 4.3.1.2: "After the first 18 frames ... fully open the mouth"
HEAD_DOWN_TILT = -0.8  # rad: first push, mouth still closed
GRAB_TILT = -1.2  # rad: "pushes the head further"
GRABBING_MOUTH_OPEN = 0.7  # rad commanded while grabbing
STUCK_THRESHOLD = 0.15  # rad: a mouth this far short of its command is stuck on the ball
GRAB_MAX_DISTANCE = 0.25  # m from the camera: farther than this, grabbing is impossible
SEEN_CHECK_FRAME = 9  # from this frame the head is down far enough to lose a ball under it
GRAB_FORWARD = 0.20  # m/s: creep onto the ball while the head comes down


def ball_under_chin(percept: Percept, commanded_mouth: float = GRABBING_MOUTH_OPEN) -> bool:
    """The seed's two checks: chin touch, or the mouth stuck short of its command."""
    return percept.chin or commanded_mouth - percept.mouth > STUCK_THRESHOLD


class GrabBall(Skill):
    """Head down, mouth open, check; success hands over, failure says why (``outcome``)."""

    def __init__(self, name: Optional[str] = None) -> None:
        super().__init__(name)
        self.held = False

    def beginAction(self) -> None:
        self.held = False

    def decideNextAction(self) -> Decision:
        percept = self.frame.percept
        command = self.frame.command
        ball = percept.ball
        k = self.counter
        if k == 1 and head_distance(ball, command.limits) > GRAB_MAX_DISTANCE:
            return fail("ball too far to grab")
        if k <= HEAD_DOWN_FRAMES:
            command.head(0.0, HEAD_DOWN_TILT)
            command.mouth(0.0)
            command.walk(GRAB_FORWARD, 0.0, turn_to(ball.heading, command.limits))
            return None
        command.head(0.0, GRAB_TILT)
        command.mouth(GRABBING_MOUTH_OPEN)
        command.walk(GRAB_FORWARD if k < CHECK_FRAME else 0.0, 0.0, 0.0)
        if k >= SEEN_CHECK_FRAME and ball.seen:
            return fail("ball still seen while the mouth opens: it is not under the chin")
        if k >= CHECK_FRAME:
            if ball_under_chin(percept):
                self.held = True
                return self.outState
            return fail("ball not under the chin: neither chin nor mouth sensor")
        return None

    def finishAction(self) -> None:
        if self.finishReason is FinishReason.HANDOVER or (
            self.finishReason is FinishReason.DONE and self.held
        ):
            return  # holding: the next action keeps the head down
        command = self.frame.command
        if command is not None:
            command.mouth(0.0)
            command.head(0.0, 0.0)
