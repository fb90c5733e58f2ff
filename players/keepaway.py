"""Keepaway keepers after the rUNSWift 2004 Open Challenge: token-passing Attacker and Supporter.

The token holder attacks: fetches the ball, holds it while the opponent is far, passes
with a tap when it comes (or before the 3 s hold limit), kicks it away in a panic. The
others support from the seed's right-triangle positions and run to expected passes.
Roles switch by a token that is re-sent until acknowledged, so radio loss cannot lose it.
"""

from actionkit import Action
from skills.keepaway.keeper import Keeper
from skills.robot import RobotInfo


def make_root(info: RobotInfo) -> Action:
    """A fresh keeper for each robot."""
    return Keeper(info)
