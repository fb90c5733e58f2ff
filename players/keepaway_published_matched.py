"""Keepaway benchmark keepers, its hand-coded policy as published, on our keepers' own skills."""

from actionkit import Action
from skills.keepaway.matched import MatchedKeeper
from skills.robot import RobotInfo


def make_root(info: RobotInfo) -> Action:
    """A fresh skill-matched benchmark keeper for each robot."""
    return MatchedKeeper("published", info.region or 3.0, info.number, max(1, info.team_size - 1),
                         seed=info.number)
