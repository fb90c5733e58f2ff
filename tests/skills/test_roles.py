"""Role negotiation by ball-control claims (skills.roles) over the simulator's lossy radio (hypothesis).

Each scenario: 2 or 3 field players (and sometimes a goalie) whose ball distance, ball angle
and positioning utility wander at random around the claim thresholds, with random falls and
kicks, talking over ``sim.radio.Radio`` with the drawn loss (0-60 %), delay (0-0.5 s) and
jitter, for 10 s of frames.
"""

import random

from hypothesis import example, given
from hypothesis import strategies as st

from sim.radio import Radio, RadioConfig
from skills.contract import FRAME_RATE
from skills.roles import (
    CLAIM_ANGLE,
    CLAIM_DISTANCE,
    GOALIE_CLEARANCE,
    RELEASE_ANGLE,
    RELEASE_DISTANCE,
    BallControl,
    positioning_utility,
)
from tests.properties import simulates_play

FRAMES = int(10 * FRAME_RATE)

scenarios = st.fixed_dictionaries({
    "n": st.integers(2, 3),
    "goalie": st.booleans(),
    "loss": st.floats(0.0, 0.6),
    "delay": st.integers(0, int(0.5 * FRAME_RATE)),
    "jitter": st.integers(0, 2),
    "step": st.floats(0.005, 0.08),  # how fast the ball's distance wanders (m a frame)
    "mishaps": st.floats(0.0, 0.01),  # chance of a fall, and of a kick, a frame
    "seed": st.integers(0, 2**32 - 1),
})


def simulate(s):
    """Per frame, per player: (claiming, role, distance, angle, fallen, kicked, teammate claim known)."""
    rng = random.Random(s["seed"])
    radio = Radio(RadioConfig(delay=s["delay"], jitter=s["jitter"], loss=s["loss"]), seed=s["seed"] + 1)
    players = [BallControl(1, goalie=True)] if s["goalie"] else []
    players += [BallControl(i) for i in range(2, 2 + s["n"])]
    for p in players:
        radio.join(p.number, 0)
    state = [[rng.uniform(0.2, 1.2), rng.uniform(-1.0, 1.0), rng.random()] for _ in players]
    history = []
    for frame in range(1, FRAMES + 1):
        rows = []
        for p, st_ in zip(players, state, strict=True):
            st_[0] = min(2.0, max(0.0, st_[0] + rng.gauss(0.0, s["step"])))
            st_[1] = min(3.0, max(-3.0, st_[1] + rng.gauss(0.0, 0.05)))
            st_[2] = min(1.0, max(0.0, st_[2] + rng.gauss(0.0, 0.02)))
            fallen, kicked = rng.random() < s["mishaps"], rng.random() < s["mishaps"]
            known_before = p.known_claim(frame)
            role = p.step(frame, st_[0], st_[1], st_[2], radio.receive(p.number, frame), fallen, kicked)
            known = p.known_claim(frame)
            rows.append((p.claiming, role, st_[0], st_[1], fallen, kicked, known, known_before, p.goalie))
            for message in p.messages():
                radio.send(p.number, message, frame)
        history.append(rows)
    return history


@simulates_play
@given(scenarios)
def test_at_most_one_player_claims_ball_control_for_more_than_a_second(s):
    longest = run = 0
    for rows in simulate(s):
        run = run + 1 if sum(r[0] for r in rows) > 1 else 0
        longest = max(longest, run)
    assert longest <= FRAME_RATE, f"two claims at once for {longest} frames"


@simulates_play
@given(scenarios)
# issue 30: both began a claim in the very frame the player kicked (frames 62 and 84, player 0)
@example({"n": 2, "goalie": False, "loss": 0.0, "delay": 4, "jitter": 0, "step": 0.0625,
          "mishaps": 0.0078125, "seed": 213})
@example({"n": 2, "goalie": False, "loss": 0.0047240767780548166, "delay": 8, "jitter": 1, "step": 0.005,
          "mishaps": 0.0047240767780548166, "seed": 8})
def test_a_claim_is_never_held_or_begun_in_a_fall_a_kick_or_beyond_the_larger_threshold(s):
    for rows in simulate(s):
        for claiming, _, d, a, fallen, kicked, *_ in rows:
            if fallen or kicked or d > RELEASE_DISTANCE or abs(a) > RELEASE_ANGLE:
                assert not claiming


@simulates_play
@given(scenarios)
def test_a_claim_begins_only_near_the_ball_and_only_when_no_teammate_claims(s):
    before = None
    for rows in simulate(s):
        if before is not None:
            for (was, *_), (now, _, d, a, _, _, known, _, goalie) in zip(before, rows, strict=True):
                if now and not was:
                    assert d < CLAIM_DISTANCE and abs(a) < CLAIM_ANGLE and known is None
                    assert not goalie or d < GOALIE_CLEARANCE
        before = rows


@simulates_play
@given(scenarios)
def test_the_roles_follow_the_claims(s):
    for rows in simulate(s):
        for claiming, role, d, _, _, _, known, _, goalie in rows:
            if goalie and not d < GOALIE_CLEARANCE:
                assert role == "goalie" and not claiming
            elif claiming or known is None:
                assert role == "offensive"
            else:
                assert role == "defensive"


def test_an_earlier_claim_wins_and_a_simultaneous_one_goes_to_the_lower_number():
    a, b = BallControl(2), BallControl(3)
    a.step(10, 0.3, 0.0, 0.9)
    b.step(10, 0.3, 0.0, 0.9)
    assert a.claiming and b.claiming  # neither has heard the other yet
    b.step(11, 0.3, 0.0, 0.9, radio=[(2, a.messages()[0], 10)])
    a.step(11, 0.3, 0.0, 0.9, radio=[(3, b.messages()[0], 10)])
    assert a.claiming and not b.claiming and b.role == "defensive" and a.role == "offensive"


def test_the_better_placed_player_claims_and_an_old_message_is_forgotten():
    a = BallControl(2)
    a.step(1, 0.3, 0.0, 0.5, radio=[(3, {"bc": [-1, 0.8]}, 1)])
    assert not a.claiming  # 3 is better placed
    a.step(int(1.5 * FRAME_RATE), 0.3, 0.0, 0.5)
    assert a.claiming  # 3 has not been heard from for a second: forgotten
    assert positioning_utility(0.0) == 1.0 > positioning_utility(0.5) > positioning_utility(2.0)
