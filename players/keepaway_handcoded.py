"""Keepaway keepers on our earlier hand-coded rule (not the benchmark's: keepaway_published.py is)."""

from actionkit import Action
from skills.keepaway.baselines import BenchmarkKeeper
from skills.robot import RobotInfo


def make_root(info: RobotInfo) -> Action:
    """A fresh benchmark keeper for each robot."""
    return BenchmarkKeeper("handcoded", info.region or 3.0, seed=info.number)
