"""DribbleTowardTeammate (seed 001, 4.3.1.6): run to the ball, grab it, turn-kick it to a teammate.

The decision to turn-kick belongs to this action, not to TurnKick (as in the seed). The
teammate's position comes from the world model (the nearest teammate it knows); without
one, ``fallback`` (a field point) is the target.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Optional

from actionkit import Pipeline

from .contract import Percept
from .kick import TurnKick
from .runtograb import RunToGrabBall

__all__ = ["DribbleTowardTeammate", "teammate_target"]


def teammate_target(
    fallback: Optional[tuple[float, float]] = None,
) -> Callable[[Percept], Optional[tuple[float, float]]]:
    """A TurnKick target: the nearest known teammate's field position, else ``fallback``."""

    def target(percept: Percept) -> Optional[tuple[float, float]]:
        mates = [t for t in percept.teammates if t.confidence > 0.2]
        if not mates:
            return fallback
        best = min(mates, key=lambda t: t.distance)
        return best.x, best.y

    return target


def DribbleTowardTeammate(  # noqa: N802 (the seed's action name)
    fallback: Optional[tuple[float, float]] = None, field_length: float = 5.4, field_width: float = 3.6
) -> Pipeline:
    """RunToGrabBall >> TurnKick(toward the nearest teammate), named DribbleTowardTeammate."""
    pipeline = RunToGrabBall(field_length, field_width) >> TurnKick(teammate_target(fallback))
    pipeline.name = "DribbleTowardTeammate"
    return pipeline
