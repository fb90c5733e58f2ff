"""Keepaway (seed 001, chapter 4.2-4.4): token-passing roles, supporter positioning, ball states.

``keeper`` is a robot's root: it reads the radio, detects the episode reset, arbitrates
the token and runs the role the token gives it; ``attacker`` gets the ball and picks a
ball state, ``pass_choice`` decides when and to whom a holder under pressure passes,
``supporter`` gets open and expects passes. ``token`` is the role-switching protocol
(plain code); ``positioning`` the supporter's places; ``passing`` pass lanes, the pass and
the carry; ``receive`` trapping a rolling ball; ``baselines`` the keepaway benchmark's
reference keepers and the hand-coded takers. Each role module's tuned values are one
frozen parameter object (``ATTACKER``, ``PASS_CHOICE``, ``SUPPORTER``, ``KEEPER``).
"""

from .attacker import ATTACKER, Attacker, AttackerParams
from .keeper import KEEPER, Keeper, KeeperParams
from .pass_choice import PASS_CHOICE, PassChoiceParams
from .supporter import SUPPORTER, ExpectBallFromTeammate, Supporter, SupporterParams

__all__ = [
    "ATTACKER",
    "KEEPER",
    "PASS_CHOICE",
    "SUPPORTER",
    "Attacker",
    "AttackerParams",
    "ExpectBallFromTeammate",
    "Keeper",
    "KeeperParams",
    "PassChoiceParams",
    "Supporter",
    "SupporterParams",
]
