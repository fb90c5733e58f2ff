"""ApproachingBall (seed 001, 4.3.1.1): walk at the ball, slowing down linearly near it.

Forward speed falls linearly from ``max_forward`` at ``slowdown_distance`` to
``min_forward`` at ``stop_distance``::

    forward = (max - min) * (d - stop) / (slowdown - stop) + min

It breaks out (fails) when the ball is lost or farther than ``slowdown_distance``, and
hands over to ``outState`` once the ball is nearer than ``stop_distance`` (for
``confirm_frames`` frames running: the seed's guard against bad vision, 4.3.1.3). Distances are
measured from the camera, as the seed's vision measured them (``head_distance``).
"""

from __future__ import annotations

import math
from typing import Optional

from actionkit import Decision, fail

from .chase import look_at_ball
from .contract import BallPercept, RobotLimits
from .skill import Skill

__all__ = [
    "BALL_LOST_CONFIDENCE",
    "ApproachingBall",
    "head_distance",
    "turn_to",
]

SLOWDOWN_DISTANCE = 0.60  # m from the camera, where slowing starts
STOP_DISTANCE = 0.135  # m from the camera: the seed's grab distance, 13.5 cm (4.3.1.3)
MIN_FORWARD = 0.06  # m/s: "the dog can still move, but as slow as it does not hit the ball too much"
BALL_LOST_CONFIDENCE = 0.3  # below this the ball counts as lost
TURN_GAIN = 2.0  # 1/s, the seed's TA (2.3): turn = heading * TA


def head_distance(ball: BallPercept, limits: RobotLimits) -> float:
    """Horizontal distance from the camera to the ball (the seed's "ball distance")."""
    return math.hypot(ball.x - limits.camera_forward, ball.y)


def turn_to(heading: float, limits: RobotLimits, gain: float = TURN_GAIN) -> float:
    """The seed's scaled turn toward a heading: heading * TA, clamped to the robot."""
    return max(-limits.max_turn, min(limits.max_turn, heading * gain))


class ApproachingBall(Skill):
    """Slow down toward the ball; hand over when nearer than ``stop_distance``."""

    def __init__(
        self,
        slowdown_distance: float = SLOWDOWN_DISTANCE,
        stop_distance: float = STOP_DISTANCE,
        max_forward: Optional[float] = None,
        min_forward: float = MIN_FORWARD,
        confirm_frames: int = 1,
        name: Optional[str] = None,
    ) -> None:
        super().__init__(name)
        if not 0 < stop_distance < slowdown_distance:
            raise ValueError(
                f"ApproachingBall: need 0 < stop_distance ({stop_distance}) < slowdown_distance "
                f"({slowdown_distance})"
            )
        self.slowdown_distance = slowdown_distance
        self.stop_distance = stop_distance
        self.max_forward = max_forward
        self.min_forward = min_forward
        self.confirm_frames = confirm_frames
        self._near = 0

    def beginAction(self) -> None:
        self._near = 0

    def decideNextAction(self) -> Decision:
        ball = self.frame.percept.ball
        command = self.frame.command
        limits = command.limits
        if ball.confidence < BALL_LOST_CONFIDENCE:
            return fail("ball lost")
        d = head_distance(ball, limits)
        if d > self.slowdown_distance:
            return fail("ball beyond the slow-down distance")
        self._near = self._near + 1 if d < self.stop_distance else 0
        if self._near >= self.confirm_frames:
            return self.outState
        look_at_ball(command, self.frame.percept)
        top = self.max_forward if self.max_forward is not None else limits.max_forward
        share = (d - self.stop_distance) / (self.slowdown_distance - self.stop_distance)
        forward = (top - self.min_forward) * share + self.min_forward
        command.walk(forward * max(0.0, math.cos(ball.heading)), 0.0, turn_to(ball.heading, limits))
        return None
