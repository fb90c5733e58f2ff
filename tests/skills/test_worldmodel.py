"""The world model: fusion, odometry, confidence decay, the wireless ball."""

import math

from skills.contract import FRAME_TIME, Pose, RadioMessage
from skills.radio_keys import WORLD_MODEL
from skills.worldmodel import BALL_CONFIDENCE_TAU, BallSighting, RobotSighting, Sensors, WorldModel

DT = FRAME_TIME


def sensors(frame, ball=None, odometry=(0.0, 0.0, 0.0), pose=Pose(0, 0, 0, 0.05, 0.05), radio=()):
    return Sensors(frame, frame * DT, ball, (), odometry, pose, 0.0, 0.0, 0.0, False, 0.9, 0.0,
                   0.0, False, radio, None)


def test_sightings_are_fused_and_the_estimate_is_in_the_robot_frame():
    wm = WorldModel(1)
    p = wm.update(sensors(1, BallSighting(1.0, math.pi / 2, 0.05, 0.02)), DT)
    assert p.ball.seen and abs(p.ball.x) < 1e-9 and abs(p.ball.y - 1.0) < 1e-9
    assert abs(p.ball.field_y - 1.0) < 1e-9 and p.ball.confidence == 1.0


def test_confidence_decays_while_unseen_and_odometry_moves_the_estimate():
    wm = WorldModel(1)
    wm.update(sensors(1, BallSighting(1.0, 0.0, 0.02, 0.01)), DT)
    frames = 30
    for f in range(2, 2 + frames):
        p = wm.update(sensors(f, odometry=(0.01, 0.0, 0.0)), DT)  # walking 0.3 m/s at it
    assert not p.ball.seen
    assert abs(p.ball.confidence - math.exp(-frames * DT / BALL_CONFIDENCE_TAU)) < 1e-9
    assert abs(p.ball.x - (1.0 - 0.01 * frames)) < 0.02


def test_turning_rotates_the_estimate():
    wm = WorldModel(1)
    wm.update(sensors(1, BallSighting(1.0, 0.0, 0.02, 0.01)), DT)
    p = wm.update(sensors(2, odometry=(0.0, 0.0, math.pi / 2)), DT)
    assert abs(p.ball.heading + math.pi / 2) < 1e-6  # now to the robot's right


def test_a_more_confident_teammate_ball_replaces_a_lost_one():
    wm = WorldModel(1)
    wm.update(sensors(1, BallSighting(1.0, 0.0, 0.02, 0.01)), DT)
    for f in range(2, 92):  # 3 s unseen
        p = wm.update(sensors(f), DT)
    assert p.ball.confidence < 0.2
    report = RadioMessage(2, {WORLD_MODEL: [1.0, 1.0, 0.0, 2.0, 0.5, 1.0, 90]}, 90)
    p = wm.update(sensors(92, radio=(report,)), DT)
    assert p.ball.confidence > 0.8 and not p.ball.seen
    assert abs(p.ball.field_x - 2.0) < 1e-6 and abs(p.ball.field_y - 0.5) < 1e-6
    assert p.radio == ()  # world-model reports are consumed, not passed to behaviours
    assert [t.number for t in p.teammates] == [2]


def test_a_weaker_teammate_ball_does_not_override_our_sighting_and_junk_is_ignored():
    wm = WorldModel(1)
    junk = RadioMessage(3, {WORLD_MODEL: ["not", "numbers"]}, 1)
    user = RadioMessage(2, {"token": 1}, 1)
    weak = RadioMessage(2, {WORLD_MODEL: [0, 0, 0, 5.0, 5.0, 0.5, 1]}, 1)
    p = wm.update(sensors(2, BallSighting(1.0, 0.0, 0.02, 0.01), radio=(junk, user, weak)), DT)
    assert abs(p.ball.x - 1.0) < 1e-9 and p.radio == (user,)


# ----- opponent tracks: one per robot ---------------------------------------------------------
def robots_sensors(frame, robots=(), pan=0.0, tilt=-0.2, radio=()):
    return Sensors(frame, frame * DT, None, tuple(robots), (0.0, 0.0, 0.0), Pose(0, 0, 0, 0.05, 0.05),
                   pan, tilt, 0.0, False, 0.9, 0.0, 0.0, False, radio, None)


def seen_at(x, y):
    return RobotSighting(-1, False, math.hypot(x, y), math.atan2(y, x))


def test_a_robot_seen_again_after_walking_on_keeps_its_one_track():
    # Seen every 1.5 s while it walks 0.3 m/s across the view: 0.45 m from where it was,
    # farther than the 0.4 m gate for a fresh track, and still the same robot.
    wm = WorldModel(1)
    for k in range(5):
        wm.update(robots_sensors(1 + 45 * k, [seen_at(1.5, -0.9 + 0.45 * k)]), DT)
        for f in range(2 + 45 * k, 46 + 45 * k):
            p = wm.update(robots_sensors(f, pan=2.5), DT)  # looking away meanwhile
        assert len(p.opponents) == 1, p.opponents


def test_two_robots_close_together_seen_in_one_frame_are_two_tracks():
    wm = WorldModel(1)
    for f in range(1, 10):
        p = wm.update(robots_sensors(f, [seen_at(1.2, 0.0), seen_at(1.2, 0.3)]), DT)
    assert len(p.opponents) == 2
    assert sorted(round(o.y, 1) for o in p.opponents) == [0.0, 0.3]


def test_a_teammates_report_of_a_robot_we_see_does_not_add_a_second_one():
    wm = WorldModel(1)
    # The teammate's estimate is 0.5 m off ours (its own pose and sighting errors).
    report = RadioMessage(2, {WORLD_MODEL: [1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 5, 1.5, 0.5, 0.9]}, 5)
    for f in range(1, 8):
        p = wm.update(robots_sensors(f, [seen_at(1.5, 0.0)], radio=(report,) if f == 6 else ()), DT)
    assert len(p.opponents) == 1


# ----- carried elsewhere: the referee's reset ----------------------------------------------------
def test_a_robot_carried_elsewhere_forgets_ball_opponents_and_stale_reports():
    wm = WorldModel(1)
    mate = RadioMessage(2, {WORLD_MODEL: [1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 3, -1.0, 1.0, 0.9]}, 3)
    for f in range(1, 6):
        p = wm.update(Sensors(f, f * DT, BallSighting(1.0, 0.0, 0.02, 0.01), (seen_at(1.5, 0.5),),
                              (0.0, 0.0, 0.0), Pose(0, 0, 0, 0.05, 0.05), 0.0, -0.2, 0.0, False, 0.9,
                              0.0, 0.0, False, (mate,) if f == 4 else (), None), DT)
    assert p.ball.confidence == 1.0 and len(p.opponents) == 2 and len(p.teammates) == 1
    # Walking 1 cm a frame never counts as carried ...
    for f in range(6, 60):
        p = wm.update(sensors(f, odometry=(0.01, 0.0, 0.0), pose=Pose(0.01 * (f - 5), 0, 0, 0.05, 0.05)), DT)
    assert len(p.opponents) == 2 and p.ball.confidence > 0.1
    # ... but a 2 m jump in one frame does: everything remembered is dropped, and a report
    # sent before the jump (arriving late, by the radio's delay) is ignored.
    late = RadioMessage(2, {WORLD_MODEL: [1.0, 1.0, 0.0, 0.5, 0.5, 1.0, 58, -1.0, 1.0, 0.9]}, 58)
    p = wm.update(sensors(60, pose=Pose(-1.0, -1.5, 0.0, 0.05, 0.05), radio=(late,)), DT)
    assert p.ball.confidence == 0.0 and p.opponents == () and p.teammates == ()
    fresh = RadioMessage(2, {WORLD_MODEL: [1.0, 1.0, 0.0, 0.5, 0.5, 1.0, 61, -1.0, 1.0, 0.9]}, 61)
    p = wm.update(sensors(61, pose=Pose(-1.0, -1.5, 0.0, 0.05, 0.05), radio=(fresh,)), DT)
    assert [t.number for t in p.teammates] == [2] and len(p.opponents) == 1
