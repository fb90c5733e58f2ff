"""Going to a place on the field by the robot's own pose estimate."""

from __future__ import annotations

import math
from typing import Optional

from actionkit import Action

from .skill import Skill

__all__ = ["GoToPose", "wrap_angle"]

ARRIVE_DISTANCE = 0.08  # m: close enough to the target point
ARRIVE_ANGLE = 0.15  # rad


def wrap_angle(a: float) -> float:
    """``a`` wrapped into [-pi, pi)."""
    return (a + math.pi) % (2 * math.pi) - math.pi


class GoToPose(Skill):
    """Walk to (x, y) on the field and turn to ``theta``; goes on standing once there."""

    def __init__(self, x: float, y: float, theta: float, name: Optional[str] = None) -> None:
        super().__init__(name)
        self.target = (x, y, theta)

    def decideNextAction(self) -> Optional[Action]:
        percept = self.frame.percept
        command = self.frame.command
        pose = percept.pose
        tx, ty, tth = self.target
        dx, dy = tx - pose.x, ty - pose.y
        c, s = math.cos(pose.theta), math.sin(pose.theta)
        lx, ly = c * dx + s * dy, -s * dx + c * dy
        distance = math.hypot(lx, ly)
        if distance < ARRIVE_DISTANCE:
            err = wrap_angle(tth - pose.theta)
            command.walk(0.0, 0.0, 2.0 * err if abs(err) > ARRIVE_ANGLE else 0.0)
            return None
        limits = command.limits
        bearing = math.atan2(ly, lx)
        if distance > 0.5:  # far: face the target and walk
            command.walk(limits.max_forward * max(0.0, math.cos(bearing)), 0.0, 2.0 * bearing)
        else:  # near: side-step in, turning to the final heading
            speed = min(1.0, distance / 0.3)
            command.walk(limits.max_forward * speed * lx / distance,
                         limits.max_left * speed * ly / distance,
                         2.0 * wrap_angle(tth - pose.theta))
        return None
