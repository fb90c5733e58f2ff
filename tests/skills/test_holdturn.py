"""HoldTurning turns by the asked angle with the ball held; the frames-per-360 constant is calibrated."""

import math

from actionkit import Action
from sim.odometer import frames_per_360
from skills.holdturn import FRAMES_PER_360, HoldTurning
from skills.robot import Robot

from .trials import holding_world


def test_frames_per_360_matches_a_fresh_odometer_run():
    measured = [frames_per_360(seed) for seed in range(3)]
    print(f"odometer: {measured} frames per 360 deg; constant {FRAMES_PER_360}")
    assert all(abs(m - FRAMES_PER_360) <= 0.03 * FRAMES_PER_360 for m in measured)


class Stand(Action):
    def decideNextAction(self):
        self.frame.command.walk(0.0, 0.0, 0.0)


def test_hold_turning_turns_the_asked_angle_holding_the_ball():
    errors = []
    for seed, angle in enumerate((math.pi / 2, -math.pi / 2, math.pi, -2.0, 2.5)):
        world = holding_world(seed, 0.0)
        body = world.robots[0]
        root = HoldTurning(angle)
        world.controllers[1] = Robot(root, 1)
        start = body.a
        for _ in range(200):
            world.step()
            if not root.inRun:
                break
        world.controllers[1] = Robot(Stand(), 1)  # the run is over: stand and let the turn settle
        for _ in range(10):
            world.step()
        turned = body.a - start
        errors.append(math.degrees(abs(turned - angle)))
        assert root.outcome is not None and root.outcome.ok
    print(f"HoldTurning angle errors (deg): {[round(e, 1) for e in errors]}")
    assert max(errors) < 12.0
