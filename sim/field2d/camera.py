"""What a robot's head camera and infrared sensor report, with noise, misses and blur.

The ball is seen only inside the camera's horizontal and vertical field of view (the
vertical one follows the head tilt and the camera height, so a head pushed down sees
only the carpet right in front), within range, and not while held under the chin. A
sighting misses more often, and is noisier, far away and while the camera turns fast
(motion blur). Distance noise grows with distance (``DIST_SD``).
"""

from __future__ import annotations

import math
import random
from typing import Optional

import pymunk

from skills.worldmodel import BallSighting, RobotSighting

from . import params as P
from .body import SimRobot

__all__ = ["camera_blur", "infrared", "see_ball", "see_robots"]

_TWO_PI = 2 * math.pi
_HALF_HFOV = P.HFOV / 2
_HALF_VFOV = P.VFOV / 2


def _wrap(a: float) -> float:
    return (a + math.pi) % _TWO_PI - math.pi


def camera_blur(robot: SimRobot) -> float:
    """Rad/s of camera rotation beyond the blur onset (0 when steady)."""
    rate = abs(robot.body.angular_velocity + robot.pan_rate)
    return rate - P.BLUR_ONSET if rate > P.BLUR_ONSET else 0.0


def _in_view(robot: SimRobot, cx: float, cy: float, x: float, y: float, height: float,
             max_range: float) -> Optional[float]:
    """Horizontal camera distance to (x, y) if it lies in the field of view, else None."""
    dx, dy = x - cx, y - cy
    d = math.hypot(dx, dy)
    if d > max_range or d < 1e-6:
        return None
    if abs(_wrap(math.atan2(dy, dx) - robot.body.angle - robot.pan)) > _HALF_HFOV:
        return None
    # The target's centre seen from the camera: below the axis by its depression angle.
    elevation = -math.atan2(P.CAMERA_HEIGHT - height, d)
    if abs(elevation - robot.tilt) > _HALF_VFOV:
        return None
    return d


def _camera(robot: SimRobot) -> tuple[float, float]:
    p = robot.body.position
    a = robot.body.angle
    return p.x + P.CAMERA_FORWARD * math.cos(a), p.y + P.CAMERA_FORWARD * math.sin(a)


def see_ball(robot: SimRobot, bx: float, by: float, rng: random.Random) -> Optional[BallSighting]:
    """A noisy sighting of the ball at (bx, by), or None if it is not seen this frame."""
    if robot.hold_joint is not None:
        return None  # under the chin, out of the camera's sight
    cx, cy = _camera(robot)
    d_cam = _in_view(robot, cx, cy, bx, by, P.BALL_RADIUS, P.BALL_RANGE)
    if d_cam is None:
        return None
    blur = camera_blur(robot)
    miss = P.MISS_BASE + P.MISS_PER_METRE * d_cam + min(0.8, P.BLUR_MISS * blur)
    if rng.random() < miss:
        return None
    p = robot.body.position
    dx, dy = bx - p.x, by - p.y
    d = math.hypot(dx, dy)
    heading = _wrap(math.atan2(dy, dx) - robot.body.angle)
    a, b, c = P.DIST_SD
    sd_d = a + b * d + c * d * d
    sd_h = P.HEADING_SD[0] + P.HEADING_SD[1] * d + 0.05 * blur
    return BallSighting(max(0.0, d + rng.gauss(0.0, sd_d)), heading + rng.gauss(0.0, sd_h), sd_d, sd_h)


def see_robots(robot: SimRobot, others: list[SimRobot], rng: random.Random) -> tuple[RobotSighting, ...]:
    """Noisy sightings of the other robots inside the field of view."""
    cx, cy = _camera(robot)
    p = robot.body.position
    out = []
    for other in others:
        q = other.body.position
        d_cam = _in_view(robot, cx, cy, q.x, q.y, 0.15, P.ROBOT_RANGE)
        if d_cam is None or rng.random() < P.MISS_BASE + P.MISS_PER_METRE * d_cam:
            continue
        dx, dy = q.x - p.x, q.y - p.y
        d = math.hypot(dx, dy)
        sd = 0.03 + 0.05 * d
        out.append(RobotSighting(-1, other.team == robot.team, max(0.0, d + rng.gauss(0.0, sd)),
                                 _wrap(math.atan2(dy, dx) - robot.body.angle) + rng.gauss(0.0, 0.03)))
    return tuple(out)


def infrared(robot: SimRobot, space: pymunk.Space, rng: random.Random) -> float:
    """Distance along the head's pointing direction to the first obstacle or the carpet."""
    cx, cy = _camera(robot)
    direction = robot.body.angle + robot.pan
    reach = P.IR_RANGE
    if robot.tilt < -0.05:  # pointing down: the beam meets the carpet
        reach = min(reach, P.CAMERA_HEIGHT / math.tan(-robot.tilt))
    end = (cx + reach * math.cos(direction), cy + reach * math.sin(direction))
    hit = space.segment_query_first((cx, cy), end, 0.0, pymunk.ShapeFilter(group=robot.group))
    d = reach * hit.alpha if hit is not None else reach
    return min(P.IR_RANGE, max(0.0, d + rng.gauss(0.0, P.IR_SD)))
