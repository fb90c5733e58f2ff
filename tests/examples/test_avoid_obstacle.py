"""examples/avoid_obstacle.py: walking to the ball blended with obstacle avoidance gets around a
standing robot, where walking alone runs into it and avoiding alone never reaches the ball.

Rates over the same 100 seeded scenes for each walker (``python examples/avoid_obstacle.py
--trials 100`` prints the table); each threshold sits below (or, for an at-most rate, above)
the 95 % interval measured on 2026-12-21, stated beside it.
"""

import pytest

from tests.rates import check_rate

from . import load_example

TRIALS = 100


@pytest.fixture(scope="module")
def example():
    return load_example("avoid_obstacle")


@pytest.fixture(scope="module")
def outcomes(example):
    return {mode: [example.trial(seed, mode) for seed in range(TRIALS)] for mode in example.MODES}


def test_the_blend_reaches_the_ball_without_touching_the_robot_in_the_way(outcomes):
    blend = outcomes["blend"]
    # measured 97/100 (95 % interval 91.5-99.0 %); 90/100 of them needed VII.6's sidestep
    check_rate("blend: ball reached without touching", sum(r.clean for r in blend), TRIALS, 0.85,
               f"{sum(r.sidestepped for r in blend)} sidestepped")


def test_walking_alone_runs_into_the_robot(outcomes):
    # measured 100/100 (95 % interval 96.3-100 %)
    check_rate("walk alone: touched the robot", sum(r.touched for r in outcomes["walk"]), TRIALS, 0.90)


def test_avoiding_alone_never_reaches_the_ball(outcomes):
    # measured 0/100 (95 % interval 0-3.7 %)
    check_rate("avoid alone: reached the ball", sum(r.reached for r in outcomes["avoid"]), TRIALS, 0.08,
               at_most=True)


def test_the_example_prints_its_table(example, capsys, tmp_path):
    assert example.main(["--trials", "2", "--trace", str(tmp_path / "blend.jsonl")]) == 0
    out = capsys.readouterr().out
    assert "blend" in out and "sidestepped" in out
    assert (tmp_path / "blend.jsonl").stat().st_size > 10_000


MUJOCO_TRIALS = 40  # about 0.3 s a trial


def test_on_mujoco_the_blend_gets_around_and_walking_alone_runs_into_the_robot(example):
    # The same scenes in full physics; touching there is body centres closer than 0.26 m (no
    # shape query). Measured seeds 0-39: blend clean 38/40 (95 % interval 83.5-98.6 %), walk
    # alone touched 34/40 (70.9-92.9 %); seeds 0-59: 55/60 and 51/60.
    blend = [example.trial(seed, "blend", sim="mujoco") for seed in range(MUJOCO_TRIALS)]
    walk = [example.trial(seed, "walk", sim="mujoco") for seed in range(MUJOCO_TRIALS)]
    check_rate("MuJoCo blend: ball reached without touching", sum(r.clean for r in blend), MUJOCO_TRIALS,
               0.70, f"{sum(r.sidestepped for r in blend)} sidestepped")
    check_rate("MuJoCo walk alone: touched the robot", sum(r.touched for r in walk), MUJOCO_TRIALS, 0.60)
