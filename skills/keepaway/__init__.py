"""Keepaway (seed 001, chapter 4.2-4.4): token-passing roles, supporter positioning, ball states.

``keeper`` is a robot's root: it reads the radio, detects the episode reset, arbitrates
the token and runs the role the token gives it; ``attacker`` gets the ball and picks a
ball state, ``pass_choice`` decides when and to whom a holder under pressure passes,
``supporter`` gets open and expects passes. ``token`` is the role-switching protocol
(plain code); ``positioning`` the supporter's places; ``passing`` pass lanes, the pass and
the carry; ``receive`` trapping a rolling ball; ``baselines`` the keepaway benchmark's
reference keepers and the hand-coded takers. Each module's tuned values are one frozen
parameter object, read when used (``ATTACKER``, ``PASS_CHOICE``, ``SUPPORTER``, ``KEEPER``;
``PASSING``, ``RECEIVE``, ``POSITIONING``, ``TOKEN_PROTOCOL``, ``BASELINES``, ``COMMON``).
"""

from .attacker import ATTACKER, Attacker, AttackerParams
from .baselines import BASELINES, BaselinesParams
from .common import COMMON, CommonParams
from .keeper import KEEPER, Keeper, KeeperParams
from .pass_choice import PASS_CHOICE, PassChoiceParams
from .passing import PASSING, PassingParams
from .positioning import POSITIONING, PositioningParams
from .receive import RECEIVE, ReceiveParams
from .supporter import SUPPORTER, ExpectBallFromTeammate, Supporter, SupporterParams
from .token import TOKEN_PROTOCOL, TokenProtocolParams

__all__ = [
    "ATTACKER",
    "BASELINES",
    "COMMON",
    "KEEPER",
    "PASSING",
    "PASS_CHOICE",
    "POSITIONING",
    "RECEIVE",
    "SUPPORTER",
    "TOKEN_PROTOCOL",
    "Attacker",
    "AttackerParams",
    "BaselinesParams",
    "CommonParams",
    "ExpectBallFromTeammate",
    "Keeper",
    "KeeperParams",
    "PassChoiceParams",
    "PassingParams",
    "PositioningParams",
    "ReceiveParams",
    "Supporter",
    "SupporterParams",
    "TokenProtocolParams",
]
