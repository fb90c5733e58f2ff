"""NimbRo's reactive soccer behaviours (seed 002, VII) on the robot contract, for actionkit.reactive.

Two layers, as NimbRo's body-part and soccer layers (seed 002 VI, VII): the *soccer* layer
(every ``SOCCER_PERIOD`` frames) activates :class:`WalkToBall` (VII.2), :class:`AvoidObstacle`
and :class:`Sidestep` (VII.6) over a :class:`Stand` they all inhibit; they blend the abstract
actuator ``gait_target`` (forward m/s,
left m/s, turn rad/s); the *body* layer (every frame) turns it into the walk command through
:class:`Gait`. :func:`percept_sensors` and :func:`apply_actuators` are the adapters a
:class:`~actionkit.reactive.ReactiveAction` needs between a Brain's Percept / Command and the
layers' sensors / actuators. :func:`walker_stack` builds the stack.

The seed gives the structure but no numbers for these behaviours; the distances, angles and
times below are ours, chosen for an ERS-7-sized robot on field2d, and named so.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from actionkit import Behaviour, Frame, Layer, Stack

from .chase import TURN_ADJUSTMENT, walk_to_ball
from .contract import FRAME_RATE, Command, Percept, RobotLimits

__all__ = [
    "AVOID_FULL",
    "AVOID_RANGE",
    "SOCCER_PERIOD",
    "AvoidObstacle",
    "Gait",
    "Sidestep",
    "Stand",
    "WalkToBall",
    "apply_actuators",
    "percept_sensors",
    "walker_stack",
]

SOCCER_PERIOD = 2  # base frames per soccer-layer step: NimbRo's 41.7 Hz soccer layer under its
# 83.3 Hz body layer (seed 002 VI, VII), the same ratio on our 30 Hz frame
BALL_SURE = 0.5  # ball confidence at which walking to the ball is fully active (ours)
BALL_UNSURE = 0.1  # and below which it is off (ours)
OBSTACLE_CONFIDENCE = 0.3  # a remembered robot this sure counts as an obstacle (ours)
AVOID_RANGE = 0.75  # m, centre to centre: obstacle avoidance starts (VII.6 "closely in front"; ours)
AVOID_FULL = 0.45  # m: and is fully active (two 0.30 x 0.18 m bodies touch at 0.24-0.34 m)
AVOID_FRONT = 1.0  # rad either side of the nose: "in front", fully active (ours)
AVOID_BESIDE = 1.7  # rad: fading out to here, so it still acts while the robot passes (ours)
AVOID_CONSTANT = 0.10  # m/s: the constant part of the push away from the obstacle (VII.6)
AVOID_GAIN = 0.60  # 1/s: the variable part, per metre inside AVOID_RANGE (VII.6)
BALL_FIRST_WEAKEN = 0.3  # the variable part's factor when the ball lies between obstacle and robot (VII.6)
STUCK_SPEED = 0.10  # m/s: a blended gait target this short means stuck (VII.6; ours: 30 % of top speed)
STUCK_TIME = 0.8  # s stuck before sidestepping (VII.6 "for a longer time"; ours)
SIDESTEP_TIME = 2.0  # s: a sidestep is cancelled after this long (VII.6)
SIDESTEP_SIDE = 0.15  # rad: the ball must be this far to one side of the obstacle to sidestep (VII.6)
_NO_OBSTACLE = (math.inf, 0.0)


def percept_sensors(frame: Frame) -> dict[str, Any]:
    """The body layer's sensors from a robot's Percept: the ball and the nearest obstacle.

    ``ball_confidence``, ``ball_distance`` (m), ``ball_heading`` (rad), and
    ``obstacle_distance`` / ``obstacle_heading``: the nearest robot the world model has (team
    mates and opponents) at least ``OBSTACLE_CONFIDENCE`` sure, ``inf`` / 0 when there is none.
    """
    percept: Percept = frame.percept
    ball = percept.ball
    nearest = _NO_OBSTACLE
    for group in (percept.opponents, percept.teammates):
        for r in group:
            if r.confidence >= OBSTACLE_CONFIDENCE and r.distance < nearest[0]:
                nearest = (r.distance, r.heading)
    return {
        "ball_confidence": ball.confidence, "ball_distance": ball.distance, "ball_heading": ball.heading,
        "obstacle_distance": nearest[0], "obstacle_heading": nearest[1],
    }


def apply_actuators(frame: Frame, output: Mapping[str, Any]) -> None:
    """Write the body layer's output into the Command: ``walk`` = (forward, left, turn)."""
    command: Command = frame.command
    walk = output.get("walk")
    if walk is not None:
        command.walk(*walk)


def _ramp(x: float, zero: float, one: float) -> float:
    """0 at ``zero``, 1 at ``one``, linear between (either order), clamped."""
    t = (x - zero) / (one - zero)
    return 0.0 if t <= 0.0 else 1.0 if t >= 1.0 else t


class Gait(Behaviour):
    """Body layer: walk at the soccer layer's ``gait_target`` (standing until it sets one)."""

    def execute(self) -> None:
        self.write("walk", self.sensors.get("gait_target", (0.0, 0.0, 0.0)))


class Stand(Behaviour):
    """Soccer layer's fallback: a zero gait target, inhibited by every other soccer behaviour,
    so it takes the share they leave (seed 002 V) and the robot slows as they fade and stands
    when none is active (an abstract actuator keeps its last value otherwise, rule R8)."""

    def execute(self) -> None:
        self.write("gait_target", (0.0, 0.0, 0.0))


class WalkToBall(Behaviour):
    """VII.2, walking towards the ball: active with the ball's confidence; turn to the ball and
    walk up to it, slowing down near it (skills.chase.walk_to_ball, as ChaseBall does)."""

    def __init__(self, limits: RobotLimits) -> None:
        super().__init__()
        self.max_forward = limits.max_forward

    def activation(self) -> float:
        return _ramp(self.sensors["ball_confidence"], BALL_UNSURE, BALL_SURE)

    def execute(self) -> None:
        s = self.sensors
        self.write("gait_target", walk_to_ball(s["ball_heading"], s["ball_distance"], self.max_forward))


def _ball_first(s: Mapping[str, Any]) -> bool:
    """The ball lies between the obstacle and the robot (VII.6): nearer, and in its direction."""
    return bool(s["ball_confidence"] >= BALL_UNSURE and s["ball_distance"] < s["obstacle_distance"]
                and abs(s["ball_heading"] - s["obstacle_heading"]) < 0.5)


class AvoidObstacle(Behaviour):
    """VII.6, avoiding obstacles: active when a robot is close in front; pushes the gait target
    away from it, a constant part plus a part growing as it comes closer, the latter weakened
    when the ball lies between the obstacle and the robot. ``reach`` and ``full``: the
    distances (m, centre to centre) at which it starts and is fully active."""

    def __init__(self, reach: float = AVOID_RANGE, full: float = AVOID_FULL) -> None:
        super().__init__()
        if not reach > full > 0:
            raise ValueError(f"AvoidObstacle: reach={reach} m, full={full} m; give reach > full > 0")
        self.reach, self.full = reach, full

    def activation(self) -> float:
        s = self.sensors
        near = _ramp(s["obstacle_distance"], self.reach, self.full)
        return near * _ramp(abs(s["obstacle_heading"]), AVOID_BESIDE, AVOID_FRONT)

    def execute(self) -> None:
        s = self.sensors
        d, h = s["obstacle_distance"], s["obstacle_heading"]
        variable = AVOID_GAIN * max(0.0, self.reach - d)
        if _ball_first(s):
            variable *= BALL_FIRST_WEAKEN
        push = AVOID_CONSTANT + variable
        self.write("gait_target", (-math.cos(h) * push, -math.sin(h) * push, 0.0))


class Sidestep(Behaviour):
    """VII.6, the stuck case: when the soccer layer's blended gait target has stayed shorter
    than ``STUCK_SPEED`` for ``STUCK_TIME`` with an obstacle in front and the ball not between,
    step sideways toward the side the ball is seen on (away from the obstacle's side when the
    ball is straight behind it, where the seed would not sidestep: ours), for at most
    ``SIDESTEP_TIME``; it inhibits the other soccer behaviours (see :func:`walker_stack`)."""

    def __init__(self, limits: RobotLimits) -> None:
        super().__init__()
        self.max_left = limits.max_left
        self.stuck_steps = 0
        self.side = 0.0
        self.left_steps = 0

    def activation(self) -> float:
        s = self.sensors
        layer = self.layer
        steps = FRAME_RATE / (layer.period if layer is not None else 1)  # steps per second
        close = s["obstacle_distance"] < AVOID_RANGE and abs(s["obstacle_heading"]) < AVOID_FRONT
        allowed = close and not _ball_first(s)
        if self.left_steps > 0:  # sidestepping: go on while allowed and not timed out
            self.left_steps -= 1
            if allowed:
                return 1.0
            self.left_steps = 0
        target = layer.actuators.get("gait_target") if layer is not None else None
        short = target is not None and math.hypot(target[0], target[1]) < STUCK_SPEED
        self.stuck_steps = self.stuck_steps + 1 if close and short else 0
        if allowed and self.stuck_steps >= STUCK_TIME * steps:
            apart = s["ball_heading"] - s["obstacle_heading"]
            if abs(apart) > SIDESTEP_SIDE:  # the ball is seen on this side of the obstacle
                self.side = 1.0 if apart > 0 else -1.0
            else:  # straight behind it: step away from the obstacle's side (ours)
                self.side = -1.0 if s["obstacle_heading"] > 0 else 1.0
            self.left_steps = round(SIDESTEP_TIME * steps)
            self.stuck_steps = 0
            return 1.0
        return 0.0

    def execute(self) -> None:
        turn = self.sensors["ball_heading"] * TURN_ADJUSTMENT
        self.write("gait_target", (0.0, self.side * self.max_left, turn))


def walker_stack(limits: RobotLimits, *, walk: bool = True, avoid: bool = True) -> Stack:
    """The body and soccer layers: walk to the ball blended with obstacle avoidance (VII.2, VII.6).

    ``walk=False`` or ``avoid=False`` leaves those behaviours out (the sidestep goes with the
    avoidance), to compare either alone with the blend.
    """
    stand = Stand()
    soccer: list[Behaviour] = [stand]
    inhibits: dict[Behaviour, list[Behaviour]] = {}
    if walk:
        soccer.append(WalkToBall(limits))
    if avoid:
        avoider, sidestep = AvoidObstacle(), Sidestep(limits)
        soccer += [avoider, sidestep]
        inhibits[sidestep] = [b for b in soccer if b is not sidestep]
    for b in soccer[1:]:
        inhibits.setdefault(b, []).append(stand)
    body = Layer([Gait()], name="body")
    return Stack([body, Layer(soccer, inhibits=inhibits, period=SOCCER_PERIOD, name="soccer")],
                 name="walker")
