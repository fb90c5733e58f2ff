"""examples/goalie.py: hysteresis stops the chattering a single threshold shows."""

import pytest

from . import load_example


@pytest.fixture(scope="module")
def goalie():
    return load_example("goalie")


@pytest.mark.parametrize("seed", range(5))
def test_goalie_switches_once_each_way_while_a_single_threshold_chatters(goalie, seed, capsys):
    assert goalie.main(["--seed", str(seed)]) == 0
    out = capsys.readouterr().out
    switch_lines = [line for line in out.splitlines() if line.startswith("frame")]
    assert "AttackBall" in switch_lines[1] and "DefendGoal" in switch_lines[2]
    summary = next(line for line in out.splitlines() if "switches with" in line)
    hysteresis = int(summary.split(": ")[1].split(" switches")[0])
    naive = int(summary.split(", ")[1].split(" with")[0])
    print(f"seed {seed}: hysteresis {hysteresis} switches, single threshold {naive}")
    assert hysteresis == 2 and naive > 10


def test_goalie_rejects_bad_arguments(goalie):
    with pytest.raises(SystemExit):
        goalie.main(["--frames", "0"])
