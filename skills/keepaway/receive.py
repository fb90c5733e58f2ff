"""Receiving a pass: meet a rolling ball on its path and take it under the chin on arrival.

RunToGrabBall (4.3.1.3) is made for a ball at rest: it walks to where the ball *is*,
slows down, lines up for three frames and then grabs. A pass is still rolling, so it
walks after a moving target and takes the ball only once it has stopped (about 3 s after
the kick, by the traces). :class:`TrapBall` instead

- predicts the ball's roll on the carpet and walks to the first point of its path that it
  can reach before the ball does, facing the ball;
- with the ball close, puts the head down and the mouth open (GrabBall's grabbing pose,
  4.3.1.2) and steps into the ball's line, so the ball rolls under the chin;
- takes a ball at rest the same way: walk onto it with the mouth open, lined up.

It goes on until the caller sees the ball held (HoldSense) or decides otherwise.
"""

from __future__ import annotations

import math
from typing import Optional

from actionkit import Decision

from ..approach import head_distance, turn_to
from ..chase import look_at_ball
from ..contract import FRAME_TIME, Percept
from ..grab import GRABBING_MOUTH_OPEN
from ..positioning import wrap_angle
from ..skill import Skill

__all__ = ["ROLLING", "TRAP_TILT", "TrapBall", "ball_velocity", "intercept", "reach_frames", "roll_path"]

ROLL_DECEL = 0.4  # m/s^2: the carpet's rolling resistance, as measured for field2d's ball
ROLL_KEEP = 0.85  # share of the ball's speed kept per second (drag)
ROLLING = 0.15  # m/s: a ball faster than this is met on its path, not walked to
WALK_SPEED = 0.28  # m/s: what a keeper makes good toward a point, turning included
CHEST = 0.20  # m: the ball's place ahead of the body centre when held
TRAP_RANGE = 0.55  # m from the camera: a ball coming this near, take the grabbing pose
SCOOP_RANGE = 0.25  # m: a ball at rest this near (the pose takes ~5 frames: head and mouth)
TRAP_TILT = -1.0  # rad: below the grab tilt (-0.9), yet sees a ball 0.3 m ahead
TRAP_FORWARD = 0.30  # m/s: the step onto a ball at rest
LATERAL_GAIN = 4.0  # sideways speed per metre of predicted miss
HORIZON = 75  # frames (2.5 s) of roll predicted
_KEEP_PER_FRAME = ROLL_KEEP ** FRAME_TIME  # share of the speed a rolling ball keeps in one frame


def roll_path(x: float, y: float, vx: float, vy: float, frames: int = HORIZON) -> list[tuple[float, float]]:
    """Where a ball at (x, y) rolling at (vx, vy) will be after 1, 2, ... frames (until it stops)."""
    speed = math.hypot(vx, vy)
    if speed < 1e-6:
        return []
    ux, uy = vx / speed, vy / speed
    keep = _KEEP_PER_FRAME
    path = []
    for _ in range(frames):
        speed = max(0.0, speed - ROLL_DECEL * FRAME_TIME) * keep
        if speed <= 0.0:
            break
        x, y = x + ux * speed * FRAME_TIME, y + uy * speed * FRAME_TIME
        path.append((x, y))
    return path


def intercept(me: tuple[float, float], path: list[tuple[float, float]],
              speed: float = WALK_SPEED) -> Optional[tuple[float, float]]:
    """The first point of ``path`` (one per frame) this robot can reach in time, or its end."""
    for k, (px, py) in enumerate(path, start=1):
        if math.hypot(px - me[0], py - me[1]) - CHEST <= speed * k * FRAME_TIME:
            return px, py
    return path[-1] if path else None


def ball_velocity(percept: Percept) -> tuple[float, float]:
    """The world model's ball velocity on the field (m/s)."""
    ball, theta = percept.ball, percept.pose.theta
    c, s = math.cos(theta), math.sin(theta)
    return c * ball.vx - s * ball.vy, s * ball.vx + c * ball.vy


class TrapBall(Skill):
    """Meet the ball on its path and take it under the chin (see the module docstring)."""

    def decideNextAction(self) -> Decision:
        percept = self.frame.percept
        command = self.frame.command
        ball, pose = percept.ball, percept.pose
        limits = command.limits
        c, s = math.cos(pose.theta), math.sin(pose.theta)
        fvx, fvy = ball_velocity(percept)
        rolling = math.hypot(fvx, fvy) > ROLLING
        coming = rolling and ball.vx < 0.0  # rolling toward this robot's front
        near = head_distance(ball, limits) < (TRAP_RANGE if coming else SCOOP_RANGE)
        if near and (coming or not rolling):
            # Grabbing pose; step into the line the ball will cross the chest on.
            t = max(0.0, (ball.x - CHEST) / -ball.vx) if coming and ball.vx < -0.05 else 0.0
            miss = ball.y + ball.vy * min(t, 1.0)
            forward = 0.0 if coming else TRAP_FORWARD * max(0.0, math.cos(ball.heading))
            left = max(-limits.max_left, min(limits.max_left, LATERAL_GAIN * miss))
            command.walk(forward, left, turn_to(ball.heading, limits))
            command.head(0.0, TRAP_TILT)
            command.mouth(GRABBING_MOUTH_OPEN)
            return None
        target: tuple[float, float] = (ball.field_x, ball.field_y)
        if rolling:
            meet = intercept((pose.x, pose.y), roll_path(ball.field_x, ball.field_y, fvx, fvy))
            if meet is not None:
                speed = math.hypot(fvx, fvy)
                target = (meet[0] + CHEST * fvx / speed, meet[1] + CHEST * fvy / speed)
        dx, dy = target[0] - pose.x, target[1] - pose.y
        lx, ly = c * dx + s * dy, -s * dx + c * dy
        if rolling:  # stand on the path a chest-length short of the meeting point, facing the ball
            distance = math.hypot(lx, ly)
            scale = min(1.0, distance / 0.25)
            heading = wrap_angle(ball.heading)
            if distance < 0.05:
                command.walk(0.0, 0.0, turn_to(heading, limits))
            else:
                command.walk(limits.max_forward * scale * lx / distance,
                             limits.max_left * scale * ly / distance, turn_to(heading, limits))
        else:  # walk at the ball, straight, turning onto it
            bearing = math.atan2(ly, lx)
            forward = limits.max_forward * max(0.0, math.cos(bearing)) ** 2
            command.walk(forward, 0.0, turn_to(bearing, limits))
        command.mouth(0.0)
        look_at_ball(command, percept)
        return None


def reach_frames(me: tuple[float, float], ball: tuple[float, float],
                 velocity: tuple[float, float], speed: float = WALK_SPEED) -> float:
    """Frames a robot at ``me`` needs to get the ball, meeting it on its roll if it moves.

    Used to decide who should have the ball: the keeper that reaches it first, not the one
    nearest it now (a passer is nearest its own pass for a moment after the kick).
    """
    path = roll_path(ball[0], ball[1], velocity[0], velocity[1])
    for k, (px, py) in enumerate(path, start=1):
        if math.hypot(px - me[0], py - me[1]) - CHEST <= speed * k * FRAME_TIME:
            return float(k)
    end = path[-1] if path else ball
    walk = max(0.0, math.hypot(end[0] - me[0], end[1] - me[1]) - CHEST) / (speed * FRAME_TIME)
    return max(float(len(path)), walk)
