"""RunToGrabBall (seed 001, 4.3.1.3): decide when and how to grab, and do it.

Composes HoverToBall (walk straight at the ball, fast), GetBehindBall (near a wall, first
go to the field side of the ball and face the wall, so the paws do not hit the wall),
ApproachingBall (slow down) and GrabBall. Hover and approach switch by parent-side
hysteresis on the ball distance. The grab starts only when the ball is nearer than
``GRAB_DISTANCE`` (13.5 cm from the camera) and its sideways offset is under
``GRAB_OFFSET`` (3 cm) for ``GRAB_FRAMES`` (3) consecutive frames. A :class:`StuckCheck`
(leg load high and no progress toward the ball for a while) ends the run with a reason.
"""

from __future__ import annotations

import math
from typing import Optional

from actionkit import DONE, Band, Decision, fail

from .approach import BALL_LOST_CONFIDENCE, ApproachingBall, head_distance, turn_to
from .chase import FindBall, look_at_ball
from .grab import GrabBall
from .positioning import wrap_angle
from .skill import Skill

__all__ = [
    "GRAB_DISTANCE",
    "GRAB_FRAMES",
    "GRAB_OFFSET",
    "WALL_MARGIN",
    "GetBehindBall",
    "HoverToBall",
    "RunToGrabBall",
    "StuckCheck",
]

GRAB_DISTANCE = 0.135  # m from the camera (seed 4.3.1.3: "say 13.5 cm")
GRAB_OFFSET = 0.03  # m sideways (seed 4.3.1.3: "for example: 3 cm")
GRAB_FRAMES = 3  # consecutive frames (seed 4.3.1.3: "say 3, consecutive frames")
APPROACH_UNDER = 0.55  # m from the camera: hover -> approach ...
HOVER_OVER = 0.70  # ... and back (hysteresis, seed 3.3.5)
WALL_MARGIN = 0.10  # m between ball and wall under which the robot gets behind it first
WALL_HYSTERESIS = 0.08  # m: the ball must be this much farther out before that is undone
BEHIND_DISTANCE = 0.40  # m: where GetBehindBall stands, on the field side of the ball
STUCK_LOAD = 0.8  # leg load (PWM duty share) that means pushing something
STUCK_FRAMES = 45  # frames (1.5 s) of high load without progress
STUCK_PROGRESS = 0.03  # m closer to the ball that counts as progress
MAX_GRAB_TRIES = 4


class StuckCheck:
    """Leg load high and the ball no nearer for ``frames`` frames: stuck (seed 4.3.1.3's edges)."""

    def __init__(self, frames: int = STUCK_FRAMES, load: float = STUCK_LOAD,
                 progress: float = STUCK_PROGRESS) -> None:
        self.frames, self.load, self.progress = frames, load, progress
        self.reset()

    def reset(self) -> None:
        self._count = 0
        self._best = math.inf

    def update(self, leg_load: float, distance: float) -> bool:
        """Feed one frame; True once stuck."""
        if distance < self._best - self.progress:
            self._best = distance
            self._count = 0
        elif leg_load > self.load:
            self._count += 1
        return self._count >= self.frames


class HoverToBall(Skill):
    """Walk straight at the ball, fast, head on it."""

    def decideNextAction(self) -> Decision:
        percept = self.frame.percept
        command = self.frame.command
        ball = percept.ball
        look_at_ball(command, percept)
        forward = command.limits.max_forward * max(0.0, math.cos(ball.heading)) ** 2
        command.walk(forward, 0.0, turn_to(ball.heading, command.limits))
        return None


def wall_gap(x: float, y: float, half_length: float, half_width: float) -> float:
    """Distance from a ball centred at (x, y) to the nearest wall, surface to wall (m)."""
    return min(half_length - abs(x), half_width - abs(y)) - 0.042


def wall_normal(x: float, y: float, half_length: float, half_width: float,
                margin: float) -> Optional[tuple[float, float]]:
    """Unit vector from the nearby wall(s) into the field, if (x, y) is within ``margin``."""
    nx = ny = 0.0
    if x > half_length - margin:
        nx -= 1.0
    elif x < -half_length + margin:
        nx += 1.0
    if y > half_width - margin:
        ny -= 1.0
    elif y < -half_width + margin:
        ny += 1.0
    if nx == 0.0 and ny == 0.0:
        return None
    n = math.hypot(nx, ny)
    return nx / n, ny / n


class GetBehindBall(Skill):
    """Go to the field side of a ball near a wall, facing the wall; DONE once there."""

    def __init__(self, half_length: float, half_width: float, name: Optional[str] = None) -> None:
        super().__init__(name)
        self.half_length, self.half_width = half_length, half_width

    def decideNextAction(self) -> Decision:
        percept = self.frame.percept
        command = self.frame.command
        ball, pose = percept.ball, percept.pose
        normal = wall_normal(ball.field_x, ball.field_y, self.half_length, self.half_width,
                             WALL_MARGIN + WALL_HYSTERESIS + 0.042)
        if normal is None:
            return DONE
        tx, ty = ball.field_x + normal[0] * BEHIND_DISTANCE, ball.field_y + normal[1] * BEHIND_DISTANCE
        facing = math.atan2(-normal[1], -normal[0])
        dx, dy = tx - pose.x, ty - pose.y
        c, s = math.cos(pose.theta), math.sin(pose.theta)
        lx, ly = c * dx + s * dy, -s * dx + c * dy
        distance = math.hypot(lx, ly)
        err = wrap_angle(facing - pose.theta)
        look_at_ball(command, percept)
        limits = command.limits
        if distance < 0.08 and abs(err) < 0.2:
            return DONE
        # Keep clear of the ball: sidestep around it when it lies between us and the target.
        if distance > 0.25 and abs(ball.y) < 0.2 and 0 < ball.x < distance:
            ly += 0.25 if ball.y <= 0 else -0.25
        scale = min(1.0, distance / 0.3)
        command.walk(limits.max_forward * scale * lx / max(distance, 1e-6),
                     limits.max_left * scale * ly / max(distance, 1e-6), turn_to(err, limits))
        return None


class RunToGrabBall(Skill):
    """Get the ball under the chin from anywhere; DONE (or outState) holding it."""

    def __init__(self, field_length: float = 5.4, field_width: float = 3.6,
                 name: Optional[str] = None) -> None:
        super().__init__(name)
        self.find = FindBall()
        self.hover = HoverToBall()
        self.behind = GetBehindBall(field_length / 2, field_width / 2)
        self.approach = ApproachingBall(slowdown_distance=HOVER_OVER + 0.05, stop_distance=0.07)
        self.grab = GrabBall()
        self.near = Band(self._distance, APPROACH_UNDER, HOVER_OVER)
        # Near-wall with hysteresis too, or a ball on the margin flips hover and get-behind.
        self.at_wall = Band(self._wall_gap, WALL_MARGIN, WALL_MARGIN + WALL_HYSTERESIS)
        self.stuck = StuckCheck()
        self.ready = 0
        self.tries = 0
        self.behind_done = False

    def _wall_gap(self) -> float:
        ball = self.frame.percept.ball
        return wall_gap(ball.field_x, ball.field_y, self.behind.half_length, self.behind.half_width)

    def _distance(self) -> float:
        return head_distance(self.frame.percept.ball, self.frame.command.limits)

    def beginAction(self) -> None:
        self.at_wall.active = False
        self.subState = self.find
        self.ready = 0
        self.tries = 0
        self.behind_done = False
        self.stuck.reset()

    def decideNextAction(self) -> Decision:
        percept = self.frame.percept
        ball = percept.ball
        if self.subState is self.grab and self.grab.inRun:
            end = self.runSubState()
            if end is None:
                return None
            if end.ok:
                return self.outState
            self.tries += 1
            if self.tries >= MAX_GRAB_TRIES:
                return fail(f"grab failed {self.tries} times: {end.reason}")
            self.ready = 0
            self.subState = self.approach
        if ball.confidence < BALL_LOST_CONFIDENCE:
            self.subState = self.find
            self.runSubState()
            return None
        d = self._distance()
        if self.stuck.update(percept.leg_load, d):
            return fail("stuck: legs pushing hard and no progress toward the ball")
        near_wall = self.at_wall()
        if near_wall and not self.behind_done and d > 0.2:
            self.subState = self.behind
            if self.runSubState() is not None:
                self.behind_done = True
            return None
        self.ready = self.ready + 1 if d < GRAB_DISTANCE and abs(ball.y) < GRAB_OFFSET else 0
        if self.ready >= GRAB_FRAMES:
            self.subState = self.grab
            self.runSubState()
            return None
        if self.subState not in (self.hover, self.approach):
            self.subState = self.hover if d > APPROACH_UNDER else self.approach
        self.doHysteresis(self.approach, self.near.leaving, self.hover, self.near.entering)
        end = self.runSubState()
        if end is not None and self.subState is self.approach and end.ok:
            # Too close without being aligned: back off a little and line up again.
            self.frame.command.walk(-0.1, 0.0, turn_to(ball.heading, self.frame.command.limits))
        return None
