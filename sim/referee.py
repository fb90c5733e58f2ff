"""Referees: the rules of a task, applied after every frame, on any simulator.

- :class:`GameReferee`: a plain game. A goal when the ball crosses a goal line between
  the posts (then a kick-off reset); with ``walls=False`` a ball leaving the field is
  put back in 0.2 m inside where it left.
- :class:`KeepawayReferee`: keepers keep the ball inside a square region from takers.
  An episode ends when the ball leaves the region or a taker controls it (holds it, or
  has it within ``CONTROL_DISTANCE`` of its chest) for ``CONTROL_FRAMES`` frames running;
  then everyone goes back to the start positions. A keeper may hold the ball under its
  chin for ``HOLD_LIMIT`` seconds per grab (the legged league's rule); then the referee
  takes it away and that robot cannot grab for ``REGRAB_BAN`` frames, so holding alone
  cannot win.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any, Optional, Protocol

from skills.contract import FRAME_RATE, HOLD_LIMIT

from .ers7 import BODY_LENGTH
from .field import BALL_RADIUS, FieldSpec

__all__ = [
    "CONTROL_DISTANCE", "CONTROL_FRAMES", "HOLD_LIMIT", "GameReferee", "KeepawayReferee", "RefereedRobot",
    "RefereedWorld",
]

CONTROL_FRAMES = 4  # a taker controlling the ball this many frames running ends an episode (issue 3)
CONTROL_DISTANCE = BODY_LENGTH / 2 + BALL_RADIUS + 0.03  # m from the body centre
REGRAB_BAN = 30  # frames after the referee took the ball before that robot may grab again


class RefereedRobot(Protocol):
    """What a referee reads and does to a robot, on any simulator."""

    @property
    def number(self) -> int: ...
    @property
    def hold_joint(self) -> Optional[object]: ...  # not None while the ball is under the chin
    @property
    def hold_seconds(self) -> float: ...
    @property
    def pose(self) -> tuple[float, float, float]: ...
    def take_ball(self, ball: Any, ban_frames: int) -> None: ...


class RefereedWorld(Protocol):
    """What a referee reads and does to a world: field2d's ``Field2D`` and MuJoCo's world.

    A Protocol, not ``Field2D``: this module is compiled (``setup.py``), and compiled code
    checks a class-typed argument's class at run time, where a protocol is not checked.
    """

    @property
    def spec(self) -> FieldSpec: ...
    @property
    def frame(self) -> int: ...
    @property
    def events(self) -> list[str]: ...
    @property
    def ball(self) -> Any: ...
    @property
    def robots(self) -> Sequence[RefereedRobot]: ...
    @property
    def ball_state(self) -> tuple[float, float, float, float]: ...
    def place_ball(self, x: float, y: float, vx: float = 0.0, vy: float = 0.0) -> None: ...
    def reset_positions(self) -> None: ...


class GameReferee:
    """Goals and ball-out for a plain game; team 0 attacks +x, team 1 attacks -x."""

    def __init__(self) -> None:
        self.score = [0, 0]
        self.goal_frames: list[tuple[int, int]] = []

    def attach(self, world: RefereedWorld) -> None:
        self.world = world

    def after_frame(self, world: RefereedWorld) -> None:
        x, y, _, _ = world.ball_state
        spec = world.spec
        half_l, half_w = spec.length / 2, spec.width / 2
        if abs(x) > half_l + BALL_RADIUS and abs(y) < spec.goal_width / 2:
            team = 0 if x > 0 else 1
            self.score[team] += 1
            self.goal_frames.append((world.frame, team))
            world.events.append(f"goal team {team}")
            world.reset_positions()
        elif abs(y) > half_w or (abs(x) > half_l and abs(y) >= spec.goal_width / 2):
            world.events.append("ball out")
            world.place_ball(max(-half_l + 0.2, min(half_l - 0.2, x)),
                             max(-half_w + 0.2, min(half_w - 0.2, y)))


@dataclass
class KeepawayReferee:
    """Keepaway in a square of side ``size`` centred on the field; ``takers`` are robot numbers."""

    size: float
    takers: tuple[int, ...]
    episodes: list[float] = field(default_factory=list)
    end_reasons: list[str] = field(default_factory=list)

    def __post_init__(self) -> None:
        if not self.size > 0:
            raise ValueError(f"KeepawayReferee: size={self.size} must be positive")
        self._start_frame = 0
        self._control = 0

    def attach(self, world: RefereedWorld) -> None:
        half = self.size / 2
        if half > world.spec.length / 2 or half > world.spec.width / 2:
            raise ValueError(f"KeepawayReferee: a {self.size} m region does not fit the field")
        self.world = world

    def after_frame(self, world: RefereedWorld) -> None:
        x, y, _, _ = world.ball_state
        half = self.size / 2
        if abs(x) > half or abs(y) > half:
            self._end(world, "ball left the region")
            return
        controlled = False
        for robot in world.robots:
            if robot.hold_joint is not None and robot.number not in self.takers:
                if robot.hold_seconds >= HOLD_LIMIT:
                    robot.take_ball(world.ball, REGRAB_BAN)
                    world.events.append(f"robot {robot.number} held the ball {HOLD_LIMIT:.0f} s: released")
            if robot.number in self.takers:
                px, py, _ = robot.pose
                if robot.hold_joint is not None or math.hypot(x - px, y - py) < CONTROL_DISTANCE:
                    controlled = True
                    break
        self._control = self._control + 1 if controlled else 0
        if self._control >= CONTROL_FRAMES:
            self._end(world, "taker controlled the ball")

    def _end(self, world: RefereedWorld, reason: str) -> None:
        self.episodes.append((world.frame - self._start_frame) / FRAME_RATE)
        self.end_reasons.append(reason)
        world.events.append(f"episode end: {reason}")
        self._start_frame = world.frame
        self._control = 0
        world.reset_positions()
