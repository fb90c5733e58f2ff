"""The keepaway benchmark's keeper policies as published (skills.keepaway.baselines)."""

import math
import random

from hypothesis import given
from hypothesis import strategies as st

from skills.contract import NO_BALL, Percept, Pose, RobotSeen
from skills.keepaway.baselines import BASELINES, choose, decision_frames, published_scores

REGION = 3.0
PUBLISHED_HOLD_CLEAR, PUBLISHED_ALPHA = BASELINES.published_hold_clear, BASELINES.published_alpha
PUBLISHED_DIST_WEIGHT, PUBLISHED_REGION = BASELINES.published_dist_weight, BASELINES.published_region
SCALE = PUBLISHED_REGION / REGION  # our metres into the benchmark's


def _seen(number, x, y, me=(0.0, 0.0)):
    return RobotSeen(number, x, y, math.hypot(x - me[0], y - me[1]), math.atan2(y - me[1], x - me[0]), 1.0)


def _percept(mates, takers):
    return Percept(1, 0.0, NO_BALL, Pose(0.0, 0.0, 0.0), tuple(_seen(n, x, y) for n, x, y in mates),
                   tuple(_seen(-1, x, y) for x, y in takers), 0.0, 0.0, 0.0, False, 1.0, 0.0, 0.0, False, (),
                   None)


def test_the_published_constants_are_the_benchmarks():
    # HandCodedAgent::handCoded (Stone, Sutton and Kuhlmann 2005): 5 m, alpha 90, dist weight 4.
    published = (PUBLISHED_HOLD_CLEAR, PUBLISHED_ALPHA, PUBLISHED_DIST_WEIGHT, PUBLISHED_REGION)
    assert published == (5.0, 90.0, 4.0, 20.0)
    assert decision_frames("published") == 3 and decision_frames("handcoded") == BASELINES.decision_frames


def test_no_taker_within_5_benchmark_metres_holds():
    clear = PUBLISHED_HOLD_CLEAR / SCALE  # 0.75 m here
    far = _percept([(2, 1.0, 0.0)], [(clear + 0.05, 0.5)])
    assert choose("published", far, random.Random(0), 0.0, REGION) is None


def test_a_pass_is_scored_4_per_benchmark_metre_plus_degrees_against_holding_at_90():
    # Teammate 2 straight ahead at 1 m; the taker 0.5 m off to the side at 90 degrees from the lane.
    p = _percept([(2, 1.0, 0.0)], [(0.0, 0.5)])
    scores = published_scores(p, REGION)
    guard = math.hypot(1.0, 0.5)
    assert math.isclose(scores[2], 4.0 * guard * SCALE + 90.0)
    assert scores[None] == 90.0
    assert choose("published", p, random.Random(0), 0.0, REGION) == 2  # 119.8 beats holding's 90


def test_a_covered_teammate_loses_to_holding():
    # The taker stands on the lane, close to the receiver: 4 x 0.3 m x 6.7 + 0 degrees = 8 < 90.
    p = _percept([(2, 1.0, 0.0)], [(0.7, 0.0)])
    assert published_scores(p, REGION)[2] < PUBLISHED_ALPHA
    assert choose("published", p, random.Random(0), 0.0, REGION) is None


def test_near_the_hold_limit_every_policy_but_hold_passes_to_the_best_scored():
    p = _percept([(2, 1.0, 0.0), (3, -1.0, 0.2)], [(0.7, 0.0)])
    late = BASELINES.pass_before
    assert choose("published", p, random.Random(0), late, REGION) == 3  # teammate 2 is covered
    assert all(choose("random", p, random.Random(s), late, REGION) in (2, 3) for s in range(20))
    assert choose("hold", p, random.Random(0), late, REGION) is None


def test_random_picks_each_macro_action_about_equally():
    p = _percept([(2, 1.0, 0.0), (3, -1.0, 0.2)], [(0.3, 0.0)])
    rng = random.Random(4)
    picks = [choose("random", p, rng, 0.0, REGION) for _ in range(3000)]
    for option in (None, 2, 3):
        assert 900 < picks.count(option) < 1100, option


@given(st.floats(-1.4, 1.4), st.floats(-1.4, 1.4), st.floats(-1.4, 1.4), st.floats(-1.4, 1.4))
def test_the_published_choice_is_hold_or_the_best_scored_teammate(mx, my, tx, ty):
    p = _percept([(2, mx, my), (3, -mx, my + 0.1)], [(tx, ty)])
    pick = choose("published", p, random.Random(0), 0.0, REGION)
    scores = published_scores(p, REGION)
    near = math.hypot(tx, ty)
    if near > PUBLISHED_HOLD_CLEAR / SCALE:
        assert pick is None
    else:
        assert scores[pick] == max(scores.values())
