"""Pass lanes, carrying away and open positions against two takers (skills.keepaway.passing, positioning)."""

import math

from hypothesis import given
from hypothesis import strategies as st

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
