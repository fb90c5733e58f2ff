"""Finding and chasing the ball: head tracking, a scan, and the seed's scaled turn.

``ChaseBall`` walks at the ball turning by ``heading * TURN_ADJUSTMENT`` (the seed's
Elliptical-walk turn formula, turnCCW = alpha * TA, 2.3), slows linearly inside
``SLOWDOWN_DISTANCE`` and stands in front of the ball inside ``STOP_DISTANCE``.
``FindBall`` sweeps the head and, after a while, turns the body toward where the ball
was last seen; after a whole turn without it, walks toward the field centre (a ball at
the far corner is beyond the camera's range) and turns again.
"""

from __future__ import annotations

import math
from typing import Optional

from actionkit import Action

from .contract import FRAME_RATE, Command, Percept, RobotLimits
from .skill import Skill

__all__ = [
    "SLOWDOWN_DISTANCE",
    "STOP_DISTANCE",
    "TURN_ADJUSTMENT",
    "ChaseBall",
    "FindBall",
    "LookAtBall",
    "head_at",
    "look_at_ball",
    "walk_to_ball",
]

BALL_RADIUS = 0.042  # m
TURN_ADJUSTMENT = 2.0  # 1/s: turn rate per radian of ball heading (seed 2.3, TA)
SLOWDOWN_DISTANCE = 0.60  # m from the body centre: start slowing down
STOP_DISTANCE = 0.24  # m from the body centre: ball ~5 cm from the chest, stand
SCAN_PERIOD = 2.0  # s per head sweep
SCAN_PAN = 1.3  # rad either side
SCAN_TILT = -0.35  # rad: look at the carpet 0.5 - 3 m ahead
TURN_AFTER = 30  # frames of scanning before the body turns too
SEARCH_TURN = 1.2  # rad/s
ROAM_AFTER = TURN_AFTER + 180  # frames: after a full turn without the ball, walk to the centre
ROAM_FRAMES = 90  # frames of walking before turning on the spot again
_SLOWDOWN_SPAN = SLOWDOWN_DISTANCE - STOP_DISTANCE


def head_at(x: float, y: float, limits: RobotLimits) -> tuple[float, float]:
    """(pan, tilt) that point the camera at a ball at (x, y) in the robot's frame."""
    ahead = x - limits.camera_forward
    if ahead < 0.02:  # max(ahead, 0.02) without the call (a NaN stays NaN, as with max)
        ahead = 0.02
    return math.atan2(y, ahead), -math.atan2(limits.camera_height - BALL_RADIUS, math.hypot(ahead, y))


def look_at_ball(command: Command, percept: Percept) -> None:
    """Point the head at the world model's ball."""
    ball = percept.ball
    pan, tilt = head_at(ball.x, ball.y, command.limits)
    command.head(pan, tilt)


def walk_to_ball(heading: float, distance: float, max_forward: float) -> tuple[float, float, float]:
    """The walk (forward, left, turn) toward a ball at ``heading``, ``distance``: turn to it
    (``TURN_ADJUSTMENT``), slow down inside ``SLOWDOWN_DISTANCE``, stand inside ``STOP_DISTANCE``."""
    turn = heading * TURN_ADJUSTMENT
    if distance < STOP_DISTANCE:
        return 0.0, 0.0, turn if abs(heading) > 0.2 else 0.0
    # max(0.15, min(1.0, scale)) and max(0.0, cos) as comparisons: the same values (NaN
    # included: min(1.0, nan) is 1.0), without three builtin calls per frame.
    scale = (distance - STOP_DISTANCE) / _SLOWDOWN_SPAN
    scale = 1.0 if not scale < 1.0 else scale if scale > 0.15 else 0.15
    ahead = math.cos(heading)
    ahead = ahead if ahead > 0.0 else 0.0
    return max_forward * scale * ahead ** 2, 0.0, turn


class LookAtBall(Skill):
    """Keep the head on the world model's ball (the legs are left to others)."""

    def decideNextAction(self) -> None:
        look_at_ball(self.frame.command, self.frame.percept)


class ChaseBall(Skill):
    """Walk to the ball and stand in front of it, head on the ball."""

    def decideNextAction(self) -> Optional[Action]:
        frame = self.frame
        percept, command = frame.percept, frame.command
        look_at_ball(command, percept)
        ball = percept.ball
        command.walk(*walk_to_ball(ball.heading, ball.distance, command.limits.max_forward))
        return None


class FindBall(Skill):
    """Sweep the head for the ball; after ``TURN_AFTER`` frames also turn on the spot.

    With ``move_body=False`` only the head searches, and the legs are left to others.
    """

    def __init__(self, move_body: bool = True, name: Optional[str] = None) -> None:
        super().__init__(name)
        self.direction = 1.0
        self.move_body = move_body

    def beginAction(self) -> None:
        ball = self.frame.percept.ball
        self.direction = 1.0 if ball.heading >= 0 else -1.0

    def decideNextAction(self) -> Optional[Action]:
        command = self.frame.command
        t = self.counter / FRAME_RATE
        command.head(self.direction * SCAN_PAN * math.sin(2 * math.pi * t / SCAN_PERIOD), SCAN_TILT)
        if not self.move_body:
            return None
        k = self.counter
        if k > ROAM_AFTER and (k - ROAM_AFTER) % (ROAM_FRAMES + 180) < ROAM_FRAMES:
            pose = self.frame.percept.pose
            bearing = math.atan2(-pose.y, -pose.x) - pose.theta
            bearing = (bearing + math.pi) % (2 * math.pi) - math.pi
            forward = command.limits.max_forward * max(0.0, math.cos(bearing))
            command.walk(forward if math.hypot(pose.x, pose.y) > 0.5 else 0.0, 0.0, 2.0 * bearing)
        elif k > TURN_AFTER:
            command.walk(0.0, 0.0, self.direction * SEARCH_TURN)
        else:
            command.walk(0.0, 0.0, 0.0)
        return None
