"""PullBallOffGoal (seed 001, 4.3.1.5): get a ball out of the goal box without help.

A pipeline of four actions: ApproachingBall >> GrabBall >> StepBackward >> HoldTurning
(180 degrees). It is triggered when the robot "sees almost nothing except the goal
colour" (``in_goal_box``: the goal fills most of the camera image).
"""

from __future__ import annotations

import math

from actionkit import Pipeline

from .approach import ApproachingBall
from .contract import Percept
from .grab import GrabBall
from .holdturn import HoldTurning
from .kick import StepBackward

__all__ = ["GOAL_FILL", "PullBallOffGoal", "in_goal_box"]

GOAL_FILL = 0.8  # share of the image covered by goal colour that means "inside the goal box"
STEP_BACK_FRAMES = 50  # 1.7 s backward at 0.15 m/s: the held ball clears the posts when turning


def in_goal_box(percept: Percept) -> bool:
    """The seed's trigger: the goal colour covers (almost) the whole image."""
    return percept.goal_fill >= GOAL_FILL


def PullBallOffGoal() -> Pipeline:  # noqa: N802 (reads as the seed's action name)
    """ApproachingBall >> GrabBall >> StepBackward >> HoldTurning(pi), named PullBallOffGoal."""
    pipeline = (ApproachingBall(slowdown_distance=0.8, stop_distance=0.12, confirm_frames=3) >> GrabBall()
                >> StepBackward(STEP_BACK_FRAMES) >> HoldTurning(math.pi))
    pipeline.name = "PullBallOffGoal"
    return pipeline
