"""field2d physics and sensors: the behaviours skills rely on, measured."""

import math

import pytest

from sim.camera import Eye, see_ball
from sim.field2d import Field2D, FieldSpec
from sim.field2d import params as P
from sim.noise import Noise
from sim.referee import GameReferee, KeepawayReferee
from skills.contract import Command

from ..helpers import cmd


def _sighting_errors(distance, trials=400):
    world = Field2D(seed=1)
    robot = world.add_robot(1, 0, (0.0, 0.0, 0.0))
    robot.tilt = -math.atan2(P.CAMERA_HEIGHT - P.BALL_RADIUS, distance - P.CAMERA_FORWARD)
    noise = Noise(3)
    errors = []
    for _ in range(trials):
        s = see_ball(robot.eye, distance, 0.0, noise)
        if s is not None:
            errors.append(abs(s.distance - distance))
    return sum(errors) / len(errors), len(errors) / trials


def test_a_ball_at_3_m_is_seen_with_larger_error_and_more_misses_than_at_half_a_metre():
    near_err, near_rate = _sighting_errors(0.5)
    far_err, far_rate = _sighting_errors(3.0)
    print(f"mean |error|: {near_err:.3f} m at 0.5 m, {far_err:.3f} m at 3 m; "
          f"seen {near_rate:.0%} vs {far_rate:.0%}")
    assert far_err > 4 * near_err and far_rate < near_rate


def test_ball_outside_the_field_of_view_or_behind_is_not_seen():
    world = Field2D(seed=1)
    robot = world.add_robot(1, 0, (0.0, 0.0, 0.0))
    noise = Noise(0)
    assert all(see_ball(robot.eye, -1.0, 0.0, noise) is None for _ in range(50))  # behind
    assert all(see_ball(robot.eye, 1.0, 1.0, noise) is None for _ in range(50))  # 45 deg off
    robot.tilt = P.GRAB_TILT  # head down: only the carpet right in front
    assert all(see_ball(robot.eye, 2.0, 0.0, noise) is None for _ in range(50))


def test_the_camera_model_reads_only_the_eye_value_and_its_field_of_view():
    world = Field2D(seed=1)
    robot = world.add_robot(1, 0, (0.0, 0.0, 0.0))
    robot.tilt = -0.2
    eye = robot.eye
    assert (eye.cam_x, eye.cam_z, eye.hfov) == (P.CAMERA_FORWARD, P.CAMERA_HEIGHT, P.HFOV)
    noise = Noise(0)
    ball = 2.0, 2.0 * math.tan(math.radians(20))  # 20 deg off the camera's axis
    assert sum(see_ball(eye, *ball, noise) is not None for _ in range(50)) > 35
    def like(held=False, hfov=P.HFOV):
        return Eye(eye.x, eye.y, eye.heading, eye.cam_x, eye.cam_y, eye.cam_z, eye.pan, eye.tilt,
                   eye.spin, held, eye.team, hfov)
    assert all(see_ball(like(hfov=math.radians(30)), *ball, noise) is None for _ in range(50))
    assert all(see_ball(like(held=True), 1.0, 0.0, noise) is None for _ in range(50))


def test_turning_fast_blurs_the_camera():
    world = Field2D(seed=1)
    robot = world.add_robot(1, 0, (0.0, 0.0, 0.0))
    robot.tilt = -0.3
    noise = Noise(0)
    steady = sum(see_ball(robot.eye, 1.0, 0.0, noise) is not None for _ in range(500))
    robot.w = 3.0  # rad/s
    blurred = sum(see_ball(robot.eye, 1.0, 0.0, noise) is not None for _ in range(500))
    print(f"seen at 1 m: {steady / 5:.0f}% steady, {blurred / 5:.0f}% turning at 3 rad/s")
    assert blurred < 0.8 * steady


def _grab(world, robot):
    world.place_ball(robot.x + P.BODY_LENGTH / 2 + P.BALL_RADIUS + 0.02, robot.y)
    for _ in range(25):
        world.step({1: cmd(walk=(0.02, 0, 0), head=(0.0, -1.2), mouth=0.7)})


def test_grab_holds_the_ball_and_the_mouth_reads_short_of_the_command():
    world = Field2D(seed=2)
    robot = world.add_robot(1, 0, (0.0, 0.0, 0.0))
    _grab(world, robot)
    assert robot.holding
    sensors = world.sense(robot)
    print(f"mouth commanded 0.70 rad, sensor reads {sensors.mouth:.2f} rad; chin {sensors.chin}")
    assert sensors.mouth < 0.7 - 0.2  # the seed's grab check (4.3.1.2)
    assert sensors.ball is None  # a held ball is out of the camera's sight


def test_without_a_ball_the_mouth_opens_fully():
    world = Field2D(seed=2)
    robot = world.add_robot(1, 0, (0.0, 0.0, 0.0))
    world.place_ball(2.0, 1.0)
    for _ in range(25):
        world.step({1: cmd(head=(0.0, -1.2), mouth=0.7)})
    assert not robot.holding and abs(robot.mouth - 0.7) < 1e-9 and not robot.chin


def test_a_held_ball_turns_with_the_robot():
    world = Field2D(seed=2)
    robot = world.add_robot(1, 0, (0.0, 0.0, 0.0))
    _grab(world, robot)
    for _ in range(60):
        world.step({1: cmd(walk=(0, 0, 1.5), head=(0.0, -1.2), mouth=0.7)})
    x, y, _, _ = world.ball_state
    lx, ly = robot.to_local(x, y)
    print(f"robot turned {math.degrees(robot.a):.0f} deg; ball at local ({lx:.3f}, {ly:.3f})")
    assert robot.holding and abs(robot.a) > math.radians(90)
    assert abs(lx - (P.BODY_LENGTH / 2 + P.BALL_RADIUS)) < 0.03 and abs(ly) < 0.04


def test_raising_the_head_releases_and_a_kick_sends_the_ball_off():
    world = Field2D(seed=2)
    robot = world.add_robot(1, 0, (0.0, 0.0, 0.0))
    _grab(world, robot)
    world.step({1: cmd(head=(0.0, -1.2), special="forward_kick")})
    for _ in range(P.KICKS["forward_kick"][0]):
        world.step({1: cmd(head=(0.0, -1.2))})
    assert not robot.holding and robot.kicked is None
    vx, vy = world.ball_state[2:]
    assert world.ball_state[0] > 0.5 or vx > 0.5


def test_kick_strength_follows_the_walk_step_table():
    world = Field2D(seed=2)
    robot = world.add_robot(1, 0, (0.0, 0.0, 0.0))
    # 19 is a good step for upenn_left out of a clockwise turn (seed 4.3.1.8); 40 is not.
    good = robot.kick_strength("upenn_left", 19 / 80, clockwise=True)
    bad = robot.kick_strength("upenn_left", 40 / 80, clockwise=True)
    assert good > 0.99 and bad < 0.5
    assert robot.kick_strength("upenn_left", 43 / 80, clockwise=False) > 0.99


def test_pushing_a_wall_raises_the_leg_load_and_stalls():
    world = Field2D(seed=3)
    robot = world.add_robot(1, 0, (2.45, 1.0, 0.0))  # nose 0.1 m from the +x wall, off the goal
    world.place_ball(-2.0, -1.0)
    loads = []
    for _ in range(60):
        world.step({1: cmd(walk=(0.3, 0, 0))})
        loads.append(robot.leg_load)
    free = Field2D(seed=3)
    walker = free.add_robot(1, 0, (0.0, 0.0, 0.0))
    free_loads = []
    for _ in range(60):
        free.step({1: cmd(walk=(0.3, 0, 0))})
        free_loads.append(walker.leg_load)
    print(f"leg load: {sum(loads[-20:]) / 20:.2f} against the wall, {sum(free_loads[-20:]) / 20:.2f} free")
    assert sum(loads[-20:]) / 20 > 0.9 and sum(free_loads[-20:]) / 20 < 0.3
    assert robot.x < 2.7 - P.BODY_LENGTH / 2 + 0.02


def test_infrared_sees_the_wall_ahead():
    world = Field2D(seed=3)
    robot = world.add_robot(1, 0, (2.0, 1.0, 0.0))
    world.place_ball(-2.0, -1.0)
    ir = world.sense(robot).infrared
    expected = 2.7 - (2.0 + P.CAMERA_FORWARD)
    assert abs(ir - expected) < 0.05


def test_walk_speed_is_limited_and_ramped():
    world = Field2D(seed=4)
    robot = world.add_robot(1, 0, (0.0, 0.0, 0.0))
    world.place_ball(2.0, 1.5)
    xs = []
    for _ in range(90):
        world.step({1: cmd(walk=(1.0, 0, 0))})
        xs.append(robot.x)
    early = (xs[2] - xs[0]) * 15
    late = (xs[-1] - xs[-31])
    print(f"speed: {early:.2f} m/s after 0.1 s, {late:.2f} m/s at full walk")
    assert early < 0.2 and 0.28 < late < 0.38


def test_no_command_freezes_the_robot():
    world = Field2D(seed=4)
    robot = world.add_robot(1, 0, (0.0, 0.0, 0.0))
    for _ in range(30):
        world.step({1: cmd(walk=(0.3, 0, 0), head=(0.5, -0.2))})
    for _ in range(30):
        world.step()
    x, pan = robot.x, robot.pan
    for _ in range(10):
        world.step()
    assert abs(robot.x - x) < 0.005 and robot.pan == pan


def test_goal_is_counted_and_the_field_resets():
    world = Field2D(seed=5, referee=GameReferee())
    world.add_robot(1, 0, (-1.0, 0.0, 0.0))
    world.place_ball(2.2, 0.1, 2.0, 0.0)
    for _ in range(60):
        world.step()
    assert world.referee.score == [1, 0] and world.ball_state[:2] == (0.0, 0.0)


def test_keepaway_episode_ends_when_the_ball_leaves_the_region():
    ref = KeepawayReferee(size=2.0, takers=(3,))
    world = Field2D(seed=6, referee=ref)
    world.add_robot(1, 0, (-0.5, -0.5, 0.0))
    world.add_robot(3, 1, (0.8, 0.8, 0.0))
    world.place_ball(0.0, 0.0, 1.5, 0.0)
    for _ in range(60):
        world.step()
    assert ref.end_reasons[:1] == ["ball left the region"] and ref.episodes[0] > 0


def test_keepaway_taker_control_for_four_frames_ends_an_episode():
    ref = KeepawayReferee(size=2.0, takers=(3,))
    world = Field2D(seed=6, referee=ref)
    taker = world.add_robot(3, 1, (0.0, 0.0, 0.0))
    world.place_ball(taker.x + 0.2, 0.0)
    for _ in range(3):
        world.step()
    assert ref.end_reasons == []
    world.step()
    assert ref.end_reasons == ["taker controlled the ball"]


def test_bad_field_and_duplicate_robot():
    with pytest.raises(ValueError, match="goal_width"):
        FieldSpec(goal_width=5.0)
    world = Field2D()
    world.add_robot(1, 0, (0, 0, 0))
    with pytest.raises(ValueError, match="already on the field"):
        world.add_robot(1, 1, (1, 0, 0))


def test_a_pose_is_any_sequence_of_three_numbers_and_anything_else_is_refused():
    # The same in the compiled build (setup.py) as in pure Python: a list and ints are fine.
    world = Field2D()
    robot = world.add_robot(1, 0, [0.5, -1, 0])
    assert robot.pose == (0.5, -1.0, 0.0)
    world.step({1: Command()})
    with pytest.raises(ValueError, match="robot 2's pose"):
        world.add_robot(2, 0, (1.0, 2.0))
