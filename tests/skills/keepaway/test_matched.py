"""Skill-matched benchmark keepers (skills.keepaway.matched): the published rule on our skills."""

import pytest

from skills.keepaway.matched import MatchedKeeper

from ...rates import check_rate
from .test_keepers import _passes


def test_matched_keepers_pass_with_our_tap_and_most_passes_reach_a_keeper():
    passes = caught = released = 0
    for seed in (0, 1):
        p, c, r = _passes(seed, player="players.keepaway_published_matched")
        passes, caught, released = passes + p, caught + c, released + r
    # 17/20 = 85 % (95 % interval 64.0-94.8 %), 24 balls taken at the hold limit; threshold 50 %
    assert passes >= 15  # WalkingPass's tap, as our keepers pass
    check_rate("3v2 published rule on our skills, 2 seeds x 90 s: passes caught by a keeper", caught,
               passes, 0.5, f"{released} balls taken at the 3 s hold limit")


def test_an_unknown_policy_is_refused_naming_the_choices():
    with pytest.raises(ValueError, match="published"):
        MatchedKeeper("greedy", 3.0, 1, 2)
