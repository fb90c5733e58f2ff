"""Keepaway tasks on field2d: the referee's rules, the runner and the command line."""

from sim.cli import main
from sim.field2d import Field2D
from sim.field2d import params as P
from sim.referee import HOLD_LIMIT, KeepawayReferee
from sim.runner import KEEPAWAY_REGION, build_world, load_player, play
from sim.trace import read_trace
from skills.contract import Command
from skills.grab import GRAB_TILT, GRABBING_MOUTH_OPEN


def test_a_keeper_loses_the_ball_at_the_hold_limit_and_cannot_regrab_at_once():
    ref = KeepawayReferee(size=3.0, takers=(9,))
    world = Field2D(seed=1, referee=ref)
    keeper = world.add_robot(1, 0, (0.0, 0.0, 0.0))
    world.place_ball(P.BODY_LENGTH / 2 + P.BALL_RADIUS + 0.01, 0.0)
    held, released, held_after = [], [], 0
    for frame in range(int(HOLD_LIMIT * 30) + 25):  # the keeper goes on grabbing all along
        c = Command()
        c.head(0.0, GRAB_TILT)
        c.mouth(GRABBING_MOUTH_OPEN)
        world.step({1: c})
        held_after += keeper.holding and bool(released)
        held += [frame] if keeper.holding else []
        released += [frame for e in world.events if e == "robot 1 held the ball 3 s: released"]
    assert abs(len(held) - HOLD_LIMIT * 30) <= 2
    # world.events holds one frame's events: the release is announced once, in the frame it happens,
    # HOLD_LIMIT after the grab
    assert len(released) == 1 and abs(released[0] - held[0] - HOLD_LIMIT * 30) <= 2, (held[0], released)
    assert held_after == 0  # the 25 frames after it, within REGRAB_BAN: no regrab


def test_keepaway_world_has_keepers_takers_region_and_episodes():
    keepers, takers = load_player("players.keepaway"), load_player("players.takers")
    world = build_world(keepers, 0, takers, 0, seed=2, task="keepaway-3v2")
    assert [r.team for r in world.robots] == [0, 0, 0, 1, 1]
    assert world.referee.size == KEEPAWAY_REGION and world.referee.takers == (4, 5)
    result = play(world, 60.0)
    mean, half, n = result.episode_stats()
    print(f"keepaway-3v2, seed 2, 60 s: {n} episodes, mean {mean:.1f} s +- {half:.1f}")
    assert n >= 2 and 1.0 < mean < 60.0


def test_our_keepers_never_have_two_attackers_and_never_none_for_long_on_the_field():
    keepers, takers = load_player("players.keepaway"), load_player("players.takers")
    from sim.radio import RadioConfig

    world = build_world(keepers, 0, takers, 0, seed=3, task="keepaway-3v2",
                        radio=RadioConfig(delay=6, jitter=3, loss=0.3))
    two = none_run = longest_none = 0
    for _ in range(30 * 60):
        world.step()
        attackers = sum(c.brain.root.token.attacker for n, c in world.controllers.items() if n <= 3)
        two += attackers > 1
        none_run = none_run + 1 if attackers == 0 else 0
        longest_none = max(longest_none, none_run)
    print(f"60 s, 30 % loss: {two} frames with two attackers, longest no-attacker spell {longest_none}")
    assert two == 0 and longest_none <= 60  # token.py: never two; none only while a token is in flight


def test_cli_runs_a_keepaway_task_and_prints_the_mean_episode(tmp_path, capsys):
    trace = tmp_path / "k.jsonl"
    assert main(["run", "players/keepaway.py", "--task", "keepaway-2v1", "--seconds", "40",
                 "--seed", "1", "--trace", str(trace)]) == 0
    out = capsys.readouterr().out
    assert "keepaway-2v1:" in out and "mean episode" in out and "confidence interval" in out
    assert read_trace(trace).header["region"] == KEEPAWAY_REGION
