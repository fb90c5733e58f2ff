"""Hand-coded keepaway takers: the two takers nearest the ball go for it, any others mark."""

from actionkit import Action
from skills.keepaway.baselines import Taker
from skills.robot import RobotInfo


def make_root(info: RobotInfo) -> Action:
    """A fresh taker for each robot."""
    return Taker()
