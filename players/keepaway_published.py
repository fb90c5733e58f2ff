"""Keepaway benchmark keepers, its hand-coded policy as published, on the benchmark's low-level behaviour."""

from actionkit import Action
from skills.keepaway.baselines import BenchmarkKeeper
from skills.robot import RobotInfo


def make_root(info: RobotInfo) -> Action:
    """A fresh benchmark keeper for each robot."""
    return BenchmarkKeeper("published", info.region or 3.0, seed=info.number)
