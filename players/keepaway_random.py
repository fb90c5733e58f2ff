"""Keepaway benchmark keepers, 'random' policy: the reference the benchmark compares learners with."""

from actionkit import Action
from skills.keepaway.baselines import BenchmarkKeeper
from skills.robot import RobotInfo


def make_root(info: RobotInfo) -> Action:
    """A fresh benchmark keeper for each robot."""
    return BenchmarkKeeper("random", info.region or 3.0, seed=info.number)
