"""players/runswift.py: the 2004 report's action-based team against the chasers baseline."""

from sim.runner import build_world, load_player, play

from .matches import CHASERS, against_chasers

RUNSWIFT = "players/runswift.py"


def test_runswift_beats_the_chasers_over_seeded_matches():
    # 16 games of 2 x 120 s from seed 100 measured +2.56 goals a game (95 %: +1.62 to +3.51);
    # these 8 (seeds 100-103, each from both ends) +2.88; the threshold sits below the interval.
    t, mean, n = against_chasers(RUNSWIFT, 8, seed=100, half_seconds=120.0)
    assert n == 8 and mean >= 1.0
    wins = next(s for s in t.standings if s.team == RUNSWIFT).wins
    assert wins >= 4


def test_runswift_is_rarely_penalised():
    runswift, chasers = load_player(RUNSWIFT), load_player(CHASERS)
    rules = {"ball holding": [0, 0], "illegal defender": [0, 0]}
    for seed in (7, 8):
        world = build_world(runswift, 4, chasers, 4, seed=seed, task="match")
        world.referee.set_half_seconds(120.0)
        play(world, 240.0)
        for _, number, rule in world.referee.penalties:
            rules[rule][0 if number <= 4 else 1] += 1
    print("penalties over 2 games of 2 x 120 s, (runswift, chasers):", rules)
    # measured: runswift 0 ball holding and 2 illegal defenders, the chasers 0 and 15
    assert rules["ball holding"][0] <= 1 and 3 * rules["illegal defender"][0] <= rules["illegal defender"][1]
