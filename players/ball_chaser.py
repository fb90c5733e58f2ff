"""Ball chaser: finds the ball, walks to it with the seed's scaled turn and stops in front of it.

FindBall and ChaseBall switch by parent-side hysteresis on the world model's ball
confidence (chase above 0.5, search again below 0.15), so a ball lost for a frame or two
does not make the robot stop and look around.
"""

from __future__ import annotations

from actionkit import Action, Band
from skills.chase import ChaseBall, FindBall
from skills.robot import RobotInfo
from skills.skill import Skill

CHASE_ABOVE = 0.5  # ball confidence at which the search becomes a chase
SEARCH_BELOW = 0.15  # ball confidence at which the chase gives up


class BallChaser(Skill):
    """Root: FindBall <-> ChaseBall with hysteresis on ball confidence."""

    def __init__(self) -> None:
        super().__init__()
        self.find = FindBall()
        self.chase = ChaseBall()
        self.unsure = Band(lambda: self.frame.percept.ball.confidence, SEARCH_BELOW, CHASE_ABOVE)
        self.subState = self.find

    def decideNextAction(self) -> None:
        self.doHysteresis(self.chase, self.unsure.entering, self.find, self.unsure.leaving)
        self.runSubState()


def make_root(info: RobotInfo) -> Action:
    """A fresh chaser for each robot."""
    return BallChaser()
