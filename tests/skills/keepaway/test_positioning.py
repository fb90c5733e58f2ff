"""Supporter positioning (seed 4.4.2): the right triangle and its special cases."""

import math

from hypothesis import given
from hypothesis import strategies as st

from skills.keepaway.positioning import (
    POSITIONING,
    clamp_to_region,
    support_position,
)

REGION = 3.0
inner = st.floats(-1.0, 1.0)


@given(inner, inner, inner, inner, inner, inner, st.integers(0, 1))
def test_the_position_is_always_inside_the_region(bx, by, ox, oy, mx, my, side):
    x, y = support_position((bx, by), (ox, oy), REGION, (mx, my), side)
    assert abs(x) <= REGION / 2 - POSITIONING.inset + 1e-9 and abs(y) <= REGION / 2 - POSITIONING.inset + 1e-9


def test_general_case_is_a_right_angle_at_the_teammate():
    ball, opponent = (0.0, -0.3), (0.8, -0.3)
    x, y = support_position(ball, opponent, REGION, (0.0, 0.5))
    v1 = (x - ball[0], y - ball[1])
    v2 = (opponent[0] - ball[0], opponent[1] - ball[1])
    assert abs(v1[0] * v2[0] + v1[1] * v2[1]) < 1e-9  # perpendicular at the ball
    # ... so the supporter sees teammate and opponent within 90 degrees of each other.
    a = math.atan2(ball[1] - y, ball[0] - x)
    b = math.atan2(opponent[1] - y, opponent[0] - x)
    assert abs((a - b + math.pi) % (2 * math.pi) - math.pi) < math.pi / 2


def test_far_opponent_is_marked_between_it_and_the_ball():
    ball, opponent = (-0.9, -0.9), (0.9, 0.9)
    assert math.dist(ball, opponent) > POSITIONING.mark_distance
    x, y = support_position(ball, opponent, REGION, (0.0, 0.0))
    assert abs(x - y) < 1e-9 and -0.9 < x < 0.9  # on the line, between them


def test_teammate_in_danger_makes_the_supporter_hang_back():
    ball, opponent = (0.0, 0.0), (0.3, 0.0)
    assert math.dist(ball, opponent) < POSITIONING.danger_distance
    x, y = support_position(ball, opponent, REGION, (0.0, 1.0))
    assert x < -0.8 and abs(y) < 1e-9  # behind the teammate, away from the opponent


def test_opponent_in_a_corner_sends_supporters_to_mid_edges():
    x, y = support_position((0.0, 0.0), (1.4, 1.4), REGION, (0.0, 0.0), side=0)
    x2, y2 = support_position((0.0, 0.0), (1.4, 1.4), REGION, (0.0, 0.0), side=1)
    assert {(round(x, 3), round(y, 3)), (round(x2, 3), round(y2, 3))} == {(-1.2, 0.0), (0.0, -1.2)}


def test_clamp():
    assert clamp_to_region((5.0, -5.0), REGION) == (1.2, -1.2)
