"""Settings for the properties whose examples simulate play (the roles' radio, the token protocol).

Each example plays 10-13 s of frames (about 6 ms of work here), so a property keeps the
profile's example count (tests/conftest.py: 100, soak 1000) and a round takes seconds. Issue
30's roles bug reinjected (``not kicked`` removed from skills.roles and the test's two
``@example`` lines): ``HYPOTHESIS_PROFILE=soak pytest tests/skills/test_roles.py -k never_held
--hypothesis-seed=S`` found, shrank and explained it in 21 s (S=12) and 18 s (S=13) and missed
it in 10 s (S=11), so a failure reports its minimal example within a minute, and the
``@example`` lines catch it in every profile. The deadline is a stall guard, not a speed
check: an example that takes ``PLAY_DEADLINE`` is hundreds of times its usual cost, and
Hypothesis reports it as a failure with its example instead of soaking on.
"""

from __future__ import annotations

from collections.abc import Callable
from datetime import timedelta
from typing import Any, TypeVar

from hypothesis import settings

__all__ = ["PLAY_DEADLINE", "simulates_play"]

PLAY_DEADLINE = timedelta(seconds=2)  # ours: ~300x an example's cost here

F = TypeVar("F", bound=Callable[..., Any])


def simulates_play(test: F) -> F:
    """Decorate a property (under ``@given``) whose examples simulate play: the active
    profile's example count, and ``PLAY_DEADLINE`` a example."""
    decorated: F = settings(deadline=PLAY_DEADLINE)(test)
    return decorated
