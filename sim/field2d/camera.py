"""What a robot's head camera and infrared sensor report, with noise, misses and blur.

The ball is seen only inside the camera's horizontal and vertical field of view (the
vertical one follows the head tilt and the camera height, so a head pushed down sees
only the carpet right in front), within range, and not while held under the chin. A
sighting misses more often, and is noisier, far away and while the camera turns fast
(motion blur). Distance noise grows with distance (``DIST_SD``).
"""

from __future__ import annotations

import math
from typing import Optional

from skills.worldmodel import BallSighting, RobotSighting

from ..noise import Noise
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
    rate = abs(robot.w + robot.pan_rate)
    return rate - P.BLUR_ONSET if rate > P.BLUR_ONSET else 0.0


def _in_view(robot: SimRobot, cx: float, cy: float, x: float, y: float, height: float,
             max_range: float) -> Optional[float]:
    """Horizontal camera distance to (x, y) if it lies in the field of view, else None."""
    dx, dy = x - cx, y - cy
    d = math.hypot(dx, dy)
    if d > max_range or d < 1e-6:
        return None
    if abs(_wrap(math.atan2(dy, dx) - robot.a - robot.pan)) > _HALF_HFOV:
        return None
    # The target's centre seen from the camera: below the axis by its depression angle.
    elevation = -math.atan2(P.CAMERA_HEIGHT - height, d)
    if abs(elevation - robot.tilt) > _HALF_VFOV:
        return None
    return d


def _camera(robot: SimRobot) -> tuple[float, float]:
    return robot.x + P.CAMERA_FORWARD * robot.c, robot.y + P.CAMERA_FORWARD * robot.s


def see_ball(robot: SimRobot, bx: float, by: float, rng: Noise) -> Optional[BallSighting]:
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
    dx, dy = bx - robot.x, by - robot.y
    d = math.hypot(dx, dy)
    heading = _wrap(math.atan2(dy, dx) - robot.a)
    a, b, c = P.DIST_SD
    sd_d = a + b * d + c * d * d
    sd_h = P.HEADING_SD[0] + P.HEADING_SD[1] * d + 0.05 * blur
    return BallSighting(max(0.0, d + rng.gauss(sd_d)), heading + rng.gauss(sd_h), sd_d, sd_h)


def see_robots(robot: SimRobot, others: list[SimRobot], rng: Noise) -> tuple[RobotSighting, ...]:
    """Noisy sightings of the other robots inside the field of view."""
    cx, cy = _camera(robot)
    out = []
    for other in others:
        d_cam = _in_view(robot, cx, cy, other.x, other.y, 0.15, P.ROBOT_RANGE)
        if d_cam is None or rng.random() < P.MISS_BASE + P.MISS_PER_METRE * d_cam:
            continue
        dx, dy = other.x - robot.x, other.y - robot.y
        d = math.hypot(dx, dy)
        sd = 0.03 + 0.05 * d
        out.append(RobotSighting(-1, other.team == robot.team, max(0.0, d + rng.gauss(sd)),
                                 _wrap(math.atan2(dy, dx) - robot.a) + rng.gauss(0.03)))
    return tuple(out)


def _ray_circle(ox: float, oy: float, dx: float, dy: float, cx: float, cy: float, r: float) -> float:
    """Distance along the unit ray (ox, oy) + t (dx, dy) to a circle, or inf."""
    fx, fy = ox - cx, oy - cy
    b = fx * dx + fy * dy
    c = fx * fx + fy * fy - r * r
    disc = b * b - c
    if disc < 0.0:
        return math.inf
    t = -b - math.sqrt(disc)
    return t if t >= 0.0 else math.inf


def infrared(robot: SimRobot, others: list[SimRobot], ball: tuple[float, float],
             spec: P.FieldSpec, rng: Noise) -> float:
    """Distance along the head's pointing direction to a wall, a robot, the ball or the carpet.

    Robots count as circles of ``ROBOT_IR_RADIUS``; the ray meets the field's walls (or,
    through a goal mouth, the goal's back).
    """
    ox, oy = _camera(robot)
    a = robot.a + robot.pan
    dx, dy = math.cos(a), math.sin(a)
    reach = P.IR_RANGE
    if robot.tilt < -0.05:  # pointing down: the beam meets the carpet
        reach = min(reach, P.CAMERA_HEIGHT / math.tan(-robot.tilt))
    half_l, half_w = spec.length / 2, spec.width / 2
    if dx > 1e-9:
        tx = (half_l - ox) / dx
    elif dx < -1e-9:
        tx = (-half_l - ox) / dx
    else:
        tx = math.inf
    if dy > 1e-9:
        ty = (half_w - oy) / dy
    elif dy < -1e-9:
        ty = (-half_w - oy) / dy
    else:
        ty = math.inf
    if tx < ty and abs(oy + tx * dy) < spec.goal_width / 2:
        tx += spec.goal_depth / abs(dx)  # through the goal mouth to the goal's back
    t = min(reach, tx, ty) if spec.walls else reach
    for other in others:
        hit = _ray_circle(ox, oy, dx, dy, other.x, other.y, ROBOT_IR_RADIUS)
        if hit < t:
            t = hit
    if robot.hold_joint is None:
        hit = _ray_circle(ox, oy, dx, dy, ball[0], ball[1], P.BALL_RADIUS)
        if hit < t:
            t = hit
    return min(P.IR_RANGE, max(0.0, t + rng.gauss(P.IR_SD)))


ROBOT_IR_RADIUS = 0.12  # m: a robot's body as the infrared beam sees it
