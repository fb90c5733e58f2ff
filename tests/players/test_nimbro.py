"""players/nimbro.py: NimbRo's reactive layers and role negotiation playing a match."""

from collections import Counter

from sim.runner import build_world, load_player, play

from .matches import CHASERS, against_chasers

NIMBRO = "players/nimbro.py"


def test_nimbro_plays_a_match_negotiating_roles_in_three_layers():
    nimbro, chasers = load_player(NIMBRO), load_player(CHASERS)
    world = build_world(nimbro, 4, chasers, 4, seed=3, task="match")
    world.referee.set_half_seconds(30.0)
    roles, claims, kicks, active = Counter(), Counter(), Counter(), Counter()

    def watch(w):
        for n in range(1, 5):
            if w.robot(n).benched:
                continue
            root = w.controllers[n].brain.root
            roles[(n, root.control.role)] += 1
            claims[n] += root.control.claiming
            kicks[n] += w.robot(n).kicked is not None
            for layer in root.subState.stack.layers:
                active.update(b.name for b, a in layer.activations.items() if a > 0)

    world.observers.append(watch)
    result = play(world, 60.0)
    print("roles", sorted(roles.items()), "claims", dict(claims), "kicks", dict(kicks), "score", result.score)
    assert result.faults.total == 0 and world.referee.finished
    stack = world.controllers[2].brain.root.subState.stack
    assert [layer.period for layer in stack.layers] == [1, 2, 4]
    for n in (2, 3, 4):  # every field player attacked and defended; claims changed hands
        assert roles[(n, "offensive")] > 0 and roles[(n, "defensive")] > 0
    assert sum(1 for n in (2, 3, 4) if claims[n] > 0) >= 2
    assert roles[(1, "goalie")] > roles[(1, "offensive")]  # the goalkeeper mostly keeps goal
    assert sum(kicks.values()) > 0
    for name in ("PositionBehindBall", "KickBall", "Goalkeeping", "RoleAssignment", "Gaze", "KickMotion"):
        assert active[name] > 0, name


def test_nimbro_beats_the_chasers_over_seeded_matches():
    # 18 games of 2 x 120 s (seeds 300-305 and 400-402, each from both ends) measured +1.50 goals
    # a game (95 %: +0.47 to +2.53); these 8 (seeds 300-303) +1.38; the threshold sits below the
    # interval. Ten-minute games widen the lead: +6.15 over 40 (benchmarks/bench_soccer.py).
    _, mean, n = against_chasers(NIMBRO, 8, seed=300, half_seconds=120.0)
    assert n == 8 and mean >= 0.25
