"""Kicking: TurnKick (seed 001, 4.3.1.6 and 4.3.1.8), a forward kick, and StepBackward.

TurnKick starts from a held ball, turns (holding it) until the chosen kick points at the
target, and fires at a good walk step: the seed's table of good steps (80 per cycle) for
UPenn kicks out of a clockwise or counter-clockwise turn, about half a cycle apart
(4.3.1.8). It picks the kick that needs the least turning: the forward kick (straight
ahead) or an UPenn kick (to the side). It ends when the ball is more than
``KICKED_DISTANCE`` (20 cm, 4.3.1.6) away, and fails if the kick missed. When to start a
TurnKick is the caller's decision, as in the seed (DribbleTowardTeammate).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Optional, Union

from actionkit import Action, Decision, fail

from .approach import turn_to
from .contract import Percept
from .grab import ball_under_chin
from .holdturn import hold_ball
from .positioning import wrap_angle
from .skill import Skill

__all__ = [
    "GOOD_STEPS",
    "KICK_DIRECTIONS",
    "ForwardKick",
    "StepBackward",
    "TurnKick",
    "after_kick",
    "good_step",
]

STEPS_PER_CYCLE = 80  # seed 4.3.1.8: "one step cycle has 2*PG steps = 80 steps"
GOOD_STEPS = {  # seed 4.3.1.8's table: the steps at which each kick works best
    ("upenn_right", "cw"): (0, 41, 79),
    ("upenn_left", "cw"): (19, 66),
    ("upenn_right", "ccw"): (18, 60),
    ("upenn_left", "ccw"): (43, 80),
    ("forward_kick", "cw"): (0, 40),
    ("forward_kick", "ccw"): (0, 40),
    ("tap", "cw"): (0, 40),  # ours: a soft pass, timed like the forward kick
    ("tap", "ccw"): (0, 40),
}
KICK_DIRECTIONS = {"forward_kick": 0.0, "upenn_left": math.pi / 2, "upenn_right": -math.pi / 2,
                   "tap": 0.0}
SHOTS = ("forward_kick", "upenn_left", "upenn_right")  # the strong kicks TurnKick picks from
PASSES = ("tap",)  # a short pass
STEP_WINDOW = 3.0  # steps either side of a good step that count as on time
AIM_TOLERANCE = 0.10  # rad: turned far enough to fire at the next good step
MIN_TURN = 0.6  # rad/s: keep stepping (the phase only advances while walking)
KICKED_DISTANCE = 0.20  # m: the ball is away (seed 4.3.1.6: "A threshold of 20cm")
KICK_TIMEOUT = 40  # frames after firing before a kick that did not send the ball counts as missed
TURN_TIMEOUT = 150  # frames of turning without a shot
HELD_BALL_AHEAD = 0.2  # m: a held ball's centre ahead of the body centre


StepTable = dict[tuple[str, str], tuple[int, ...]]


def after_kick(action: Action, fired_at: int, missed: str) -> Decision:
    """A frame of ``action`` after its kick fired at its counter ``fired_at``: head up a little;
    DONE (its ``outState``) once the ball is ``KICKED_DISTANCE`` beyond the chest and the kick
    is over, fails with ``missed`` after ``KICK_TIMEOUT`` frames, else None (wait)."""
    percept: Percept = action.frame.percept
    action.frame.command.head(0.0, -0.3)
    if percept.ball.distance > KICKED_DISTANCE + 0.19 and percept.special is None:
        return action.outState  # 20 cm beyond the chest: kicked away
    if action.counter - fired_at > KICK_TIMEOUT:
        return fail(missed)
    return None


def good_step(kick: str, turning_cw: bool, step_phase: float, window: float = STEP_WINDOW,
              table: StepTable = GOOD_STEPS) -> bool:
    """Is the walk step (phase in [0, 1)) within ``window`` steps of a good step for ``kick``?"""
    step = step_phase * STEPS_PER_CYCLE
    for g in table[(kick, "cw" if turning_cw else "ccw")]:
        off = abs(step - g) % STEPS_PER_CYCLE
        if min(off, STEPS_PER_CYCLE - off) <= window:
            return True
    return False


Target = Union[tuple[float, float], Callable[[Percept], Optional[tuple[float, float]]]]


class TurnKick(Skill):
    """From a held ball: turn toward ``target`` (a field point, or a function of the percept) and kick.

    ``good_steps`` is the table of steps to fire at (default: the seed's); tune it as the
    seed did, by kicking at different steps and keeping the best.
    """

    def __init__(self, target: Target, kicks: tuple[str, ...] = SHOTS,
                 good_steps: StepTable = GOOD_STEPS, name: Optional[str] = None) -> None:
        super().__init__(name)
        self.target = target
        self.kicks = kicks
        self.good_steps = good_steps
        self.kick: Optional[str] = None
        self.fired_at = 0
        self.turn_sign = 1.0

    def _target(self, percept: Percept) -> Optional[tuple[float, float]]:
        return self.target(percept) if callable(self.target) else self.target

    def _aim_error(self, percept: Percept, kick: str, target: tuple[float, float]) -> float:
        pose = percept.pose
        # Aim from the held ball, a chest-length ahead of the body centre, not from the centre.
        bx = pose.x + HELD_BALL_AHEAD * math.cos(pose.theta)
        by = pose.y + HELD_BALL_AHEAD * math.sin(pose.theta)
        bearing = math.atan2(target[1] - by, target[0] - bx) - pose.theta
        return wrap_angle(bearing - KICK_DIRECTIONS[kick])

    def beginAction(self) -> None:
        self.kick = None
        self.fired_at = 0

    def decideNextAction(self) -> Decision:
        percept = self.frame.percept
        command = self.frame.command
        if self.fired_at:
            return after_kick(self, self.fired_at, "the kick missed the ball")
        target = self._target(percept)
        if target is None:
            return fail("no target to kick to")
        if not ball_under_chin(percept) and self.counter > 2:
            return fail("not holding the ball")
        if self.kick is None:
            self.kick = min(self.kicks, key=lambda k: abs(self._aim_error(percept, k, target)))
            err = self._aim_error(percept, self.kick, target)
            self.turn_sign = 1.0 if err >= 0 else -1.0
        err = self._aim_error(percept, self.kick, target)
        hold_ball(command)
        if self.counter > TURN_TIMEOUT:
            return fail("could not line up the kick")
        aimed = abs(err) < AIM_TOLERANCE or err * self.turn_sign < 0  # there, or just past
        cw = self.turn_sign < 0
        if aimed and good_step(self.kick, cw, percept.step_phase, table=self.good_steps):
            command.special_action(self.kick)
            self.fired_at = self.counter
            return None
        speed = max(MIN_TURN, abs(turn_to(err, command.limits))) if not aimed else MIN_TURN
        command.walk(0.0, 0.0, self.turn_sign * speed)
        return None


class ForwardKick(Skill):
    """Kick a ball lying at the paws straight ahead; DONE once it is away."""

    def __init__(self, name: Optional[str] = None) -> None:
        super().__init__(name)
        self.fired = False

    def beginAction(self) -> None:
        self.fired = False

    def decideNextAction(self) -> Decision:
        percept = self.frame.percept
        ball = percept.ball
        if not self.fired:
            if ball.distance > 0.32 or abs(ball.heading) > 0.3:
                return fail("ball not at the paws")
            self.frame.command.special_action("forward_kick")
            self.fired = True
            return None
        if percept.special is None:
            return self.outState if ball.distance > KICKED_DISTANCE + 0.19 else fail("the kick missed")
        return None


class StepBackward(Skill):
    """Walk backward for ``frames`` frames, keeping a held ball under the chin."""

    def __init__(self, frames: int = 30, speed: float = 0.15, name: Optional[str] = None) -> None:
        super().__init__(name)
        self.frames, self.speed = frames, speed

    def decideNextAction(self) -> Decision:
        command = self.frame.command
        if ball_under_chin(self.frame.percept):
            hold_ball(command)
        command.walk(-self.speed, 0.0, 0.0)
        return self.outState if self.counter >= self.frames else None


