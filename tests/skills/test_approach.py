"""ApproachingBall's linear slow-down and its break-out conditions (seed 4.3.1.1)."""

from actionkit import Brain
from skills.approach import ApproachingBall
from skills.contract import NO_BALL, BallPercept, Command, Percept, Pose


def percept(ball):
    return Percept(1, 0.0, ball, Pose(0, 0, 0), (), (), 0, 0, 0, False, 0.9, 0, 0, False, (), None)


def ball_at(x):
    return BallPercept(True, x, 0.0, x, 0.0, 0.0, 0.0, 1.0, x, 0.0)


def forward_at(distance):
    brain = Brain(ApproachingBall(slowdown_distance=0.6, stop_distance=0.1, max_forward=0.3,
                                  min_forward=0.05), command_factory=Command)
    return brain.step(percept(ball_at(distance + 0.17))), brain.root


def test_forward_speed_falls_linearly_between_the_two_distances():
    speeds = [forward_at(d)[0].forward for d in (0.55, 0.35, 0.15)]
    assert speeds[0] > speeds[1] > speeds[2] > 0.05
    assert abs((speeds[0] - speeds[1]) - (speeds[1] - speeds[2])) < 1e-9  # linear


def test_hands_over_when_near_and_breaks_out_when_far_or_lost():
    _, near = forward_at(0.05)
    assert near.outcome is not None and near.outcome.ok
    _, far = forward_at(0.8)
    assert far.outcome.reason == "ball beyond the slow-down distance"
    brain = Brain(ApproachingBall(), command_factory=Command)
    brain.step(percept(NO_BALL))
    assert brain.root.outcome.reason == "ball lost"
