"""The walk trial: the hand-set walk's time over the course, failures scored too slow, policies."""

import dataclasses
import math
import pickle

import pytest

from sim.learning import TOO_SLOW
from sim.mujoco import DEFAULT_POLICY, DEFAULT_WALK, WALK_BOUNDS, WalkParams, run_course, walk_of, walk_time
from sim.mujoco.walk_trial import COURSE_LENGTH, in_bounds, policy_of, top_speed

SEEDS = (0, 1, 2, 3, 4)  # seeds 0-11 all finish, 4.66-4.74 s (0.32 m/s); seeds 100-159 too


def test_the_hand_set_walk_finishes_the_course_near_course_over_its_speed_on_most_seeds():
    times = [walk_time(DEFAULT_POLICY, seed) for seed in SEEDS]
    done = [t for t in times if t < TOO_SLOW]
    print(f"hand-set walk over {COURSE_LENGTH} m: {[round(t, 2) for t in times]} s, "
          f"{[round(COURSE_LENGTH / t, 3) for t in done]} m/s")
    assert len(done) >= 4
    assert all(COURSE_LENGTH / 0.36 <= t <= COURSE_LENGTH / 0.26 for t in done)


def test_a_trial_is_deterministic_per_seed_and_seeds_differ():
    a, b, c = walk_time(DEFAULT_POLICY, 7), walk_time(DEFAULT_POLICY, 7), walk_time(DEFAULT_POLICY, 8)
    assert a == b and a != c


def test_a_walk_faster_than_the_contracts_top_command_shows_up():
    faster = dataclasses.replace(DEFAULT_WALK, pg=25)  # top speed 0.408 m/s, over max_forward's 0.34
    assert top_speed(faster) > 0.4
    t = walk_time(policy_of(faster), 0)
    assert t < TOO_SLOW and COURSE_LENGTH / t > 0.38


@pytest.mark.parametrize("field, value", [("pg", 8.0), ("front_width", 0.01), ("hf", 0.15), ("ta", 4.0)])
def test_a_policy_outside_the_bounds_scores_too_slow(field, value):
    policy = policy_of(dataclasses.replace(DEFAULT_WALK, **{field: int(value) if field == "pg" else value}))
    assert not in_bounds(policy) and walk_time(policy, 0) == TOO_SLOW


def test_a_policy_walk_params_rejects_scores_too_slow():
    policy = list(DEFAULT_POLICY)
    policy[list(WALK_BOUNDS).index("pg")] = math.nan
    assert walk_time(tuple(policy), 0) == TOO_SLOW


def test_a_walk_that_falls_scores_too_slow():
    wild = dataclasses.replace(DEFAULT_WALK, pg=10, front_width=0.14, rear_width=0.14)  # 1.68 m/s strides
    policy = policy_of(wild)
    assert in_bounds(policy)
    run = run_course(wild, 0)
    assert run.fell and run.seconds is None
    assert walk_time(policy, 0) == TOO_SLOW


def test_policy_of_and_walk_of_round_trip_and_bounds_hold_the_hand_set_walk():
    assert walk_of(DEFAULT_POLICY) == DEFAULT_WALK and len(DEFAULT_POLICY) == 12
    walk = WalkParams(front_width=0.1, pg=27, ta=1.1, hf=0.11)
    assert walk_of(policy_of(walk)) == walk and policy_of(walk_of(policy_of(walk))) == policy_of(walk)
    assert walk_of((*DEFAULT_POLICY[:10], 24.6, DEFAULT_POLICY[11])).pg == 25
    assert in_bounds(DEFAULT_POLICY)
    with pytest.raises(ValueError, match="12 numbers"):
        walk_of(DEFAULT_POLICY[:11])


def test_a_walk_that_veers_out_of_the_corridor_scores_too_slow():
    crouched = dataclasses.replace(DEFAULT_WALK, pg=10, hf=0.06, hb=0.06, front_height=0.05, rear_height=0.05)
    runs = [run_course(crouched, seed) for seed in (0, 1)]
    assert all(r.left_corridor and not r.fell and r.seconds is None for r in runs)
    assert walk_time(policy_of(crouched), 0) == TOO_SLOW


def test_walk_time_pickles_as_the_pool_needs():
    assert pickle.loads(pickle.dumps(walk_time)) is walk_time
