"""Reactive walker: NimbRo's walking to the ball blended with obstacle avoidance (seed 002 VII.2, VII.6).

The legs are a reactive stack (``skills.reactive.walker_stack``: a body layer every frame, a
soccer layer every other frame) run by a :class:`~actionkit.ReactiveAction` in the ``legs``
slot; the head is ordinary actions in the ``head`` slot, LookAtBall and FindBall switched by
parent-side hysteresis on the ball's confidence. So one Brain runs both kinds, and the trace
and replay show both: the head's runs as bars, the soccer behaviours shaded by activation.
"""

from __future__ import annotations

from actionkit import Action, Band, ReactiveAction
from skills.chase import FindBall, LookAtBall
from skills.reactive import apply_actuators, percept_sensors, walker_stack
from skills.robot import RobotInfo
from skills.skill import Skill

LOOK_ABOVE = 0.5  # ball confidence at which the head stops searching (as players/ball_chaser.py)
SEARCH_BELOW = 0.15  # and below which it searches again


class ReactiveWalker(Skill):
    """Root: reactive legs and an action-based head, side by side in two slots."""

    def __init__(self, info: RobotInfo, *, walk: bool = True, avoid: bool = True) -> None:
        super().__init__()
        self.legs = ReactiveAction(walker_stack(info.limits, walk=walk, avoid=avoid),
                                   sensors=percept_sensors, actuate=apply_actuators, name="Legs")
        self.look = LookAtBall()
        self.find = FindBall(move_body=False, name="SearchHead")
        self.unsure = Band(lambda: self.frame.percept.ball.confidence, SEARCH_BELOW, LOOK_ABOVE)
        self.set_slot("legs", self.legs)
        self.set_slot("head", self.find)

    def decideNextAction(self) -> None:
        self.run_slot("legs")
        self.doHysteresis(self.look, self.unsure.entering, self.find, self.unsure.leaving, slot="head")
        self.run_slot("head")


def make_root(info: RobotInfo) -> Action:
    """A fresh walker for each robot."""
    return ReactiveWalker(info)
