"""Pass lanes, carrying away and open positions against two takers (skills.keepaway.passing, positioning)."""

import math

from hypothesis import given
from hypothesis import strategies as st

from skills.keepaway import positioning
from skills.keepaway.passing import PASSING, away_heading, lane_margin, pass_score
from skills.keepaway.positioning import POSITIONING, coming_takers, open_position

REGION = 3.0
coord = st.floats(-1.4, 1.4)


def test_a_taker_on_the_lane_closes_it_and_one_aside_does_not():
    frm, to = (0.0, 0.0), (1.3, 0.0)
    assert lane_margin(frm, to, [(0.65, 0.05)]) < 0
    assert lane_margin(frm, to, [(0.0, -1.2)]) > 0
    assert lane_margin(frm, to, []) == math.inf


def test_a_taker_near_the_receiver_closes_the_lane_too():
    assert lane_margin((0.0, 0.0), (1.3, 0.0), [(1.6, 0.2)]) < 0


def test_pass_score_prefers_the_receiver_needing_less_turn():
    takers = [(-1.0, 1.0)]
    ahead = pass_score((0.0, 0.0), 0.0, (1.3, 0.0), takers)
    behind = pass_score((0.0, 0.0), 0.0, (-1.3, -0.2), takers)
    assert ahead > behind


def test_carrying_away_turns_from_the_taker():
    heading = away_heading((0.0, 0.0), [(0.5, 0.0)], REGION)
    assert abs(heading - math.pi) < 0.3 or abs(heading + math.pi) < 0.3


@given(coord, coord, coord, coord, coord, coord)
def test_carrying_never_heads_out_of_the_region(mx, my, ax, ay, bx, by):
    heading = away_heading((mx, my), [(ax, ay), (bx, by)], REGION)
    h = REGION / 2
    if max(abs(mx), abs(my)) < h - PASSING.edge_guard - 0.5:
        px, py = mx + 0.5 * math.cos(heading), my + 0.5 * math.sin(heading)
        assert abs(px) <= h - PASSING.edge_guard + 1e-9 and abs(py) <= h - PASSING.edge_guard + 1e-9


@given(coord, coord, coord, coord, coord, coord, coord, coord)
def test_the_open_position_is_inside_the_region(bx, by, ax, ay, cx, cy, mx, my):
    p = open_position((bx, by), [(ax, ay), (cx, cy)], (mx, my), [], REGION)
    assert max(abs(p[0]), abs(p[1])) <= REGION / 2 - POSITIONING.open_inset + 1e-9


def _fully_scored_open_position(ball, takers, me, mates, region, previous, side, facing):
    """open_position's choice with every candidate scored in full (lane_margin, no shortcuts)."""
    prm = POSITIONING
    h = region / 2 - prm.open_inset
    coming = coming_takers(ball, takers)
    candidates = []
    if takers:
        nearest = min(takers, key=lambda t: math.hypot(t[0] - ball[0], t[1] - ball[1]))
        candidates += [(positioning._triangle(ball, nearest, me, s, region), prm.triangle_bonus)
                       for s in (side, 1 - side)]
    step = prm.open_step
    candidates += [((ball[0] + r * math.cos(i * step), ball[1] + r * math.sin(i * step)), 0.0)
                   for r in prm.open_radii for i in range(round(2 * math.pi / step))]
    if previous is not None:
        candidates.append((previous, prm.keep_bonus))

    def score(p, bonus):
        if abs(p[0]) > h or abs(p[1]) > h:
            return -math.inf
        lane = min(lane_margin(ball, p, coming), prm.lane_cap)
        guard = min((math.hypot(p[0] - t[0], p[1] - t[1]) for t in takers), default=prm.guard_cap)
        crowd = sum(max(0.0, prm.crowd - math.hypot(p[0] - o[0], p[1] - o[1])) for o in mates)
        walk = math.hypot(p[0] - me[0], p[1] - me[1])
        turn = 0.0
        if facing is not None:
            face = math.atan2(facing[1] - ball[1], facing[0] - ball[0])
            turn = abs(positioning._wrap(math.atan2(p[1] - ball[1], p[0] - ball[0]) - face))
        return (lane + prm.guard_weight * min(guard, prm.guard_cap) - crowd - prm.walk_cost * walk
                - prm.turn_cost * turn + bonus)

    scores = [score(p, bonus) for p, bonus in candidates]
    best = max(range(len(candidates)), key=lambda i: (scores[i], -i))  # the first of the best
    return candidates[best][0] if scores[best] > -math.inf else positioning.clamp_to_region(
        ball, region, prm.open_inset)


point = st.tuples(coord, coord)


@given(point, st.lists(point, max_size=3), point, st.lists(point, max_size=2), st.none() | point,
       st.integers(0, 1), st.none() | point)
def test_the_open_position_is_the_first_best_spot_of_the_full_scoring(ball, takers, me, mates, previous,
                                                                       side, facing):
    # open_position skips the lane of a spot that cannot win: it must choose exactly as scoring all does
    chosen = open_position(ball, takers, me, mates, REGION, previous, side, facing)
    assert chosen == _fully_scored_open_position(ball, takers, me, mates, REGION, previous, side, facing)


def test_the_open_position_has_a_lane_clear_of_both_coming_takers_when_one_exists():
    ball, takers = (0.0, 0.0), [(1.0, 0.1), (0.1, 1.0)]
    p = open_position(ball, takers, (0.5, 0.5), [], REGION)
    assert lane_margin(ball, p, coming_takers(ball, takers)) > 0
    assert lane_margin(ball, p, takers) > 0


def test_coming_takers_walk_at_the_ball_but_stop_short_of_it():
    near, far = coming_takers((0.0, 0.0), [(0.4, 0.0), (0.0, -2.0)], seconds=1.0)
    assert near == (POSITIONING.closest, 0.0)
    assert far[0] == 0.0 and abs(far[1] - (-2.0 + PASSING.taker_speed)) < 1e-9


def test_taker_estimates_merge_fading_tracks_and_keep_the_freshest():
    from skills.contract import NO_BALL, Percept, Pose, RobotSeen
    from skills.keepaway.common import taker_estimates

    tracks = (RobotSeen(-1, 0.0, 0.0, 1.0, 0.0, 0.4),  # where taker A was a moment ago
              RobotSeen(-1, 0.2, 0.1, 1.0, 0.0, 1.0),  # where it is now
              RobotSeen(-1, 1.5, 1.0, 1.0, 0.0, 0.9),  # taker B
              RobotSeen(-1, -1.0, 1.0, 1.0, 0.0, 0.3))  # an old ghost
    percept = Percept(1, 0.0, NO_BALL, Pose(0.0, 0.0, 0.0), (), tracks, 0.0, 0.0, 0.0, False, 1.0,
                      0.0, 0.0, False, (), None)
    got = [(o.x, o.y) for o in taker_estimates(percept, 2)]
    assert got == [(0.2, 0.1), (1.5, 1.0)]
