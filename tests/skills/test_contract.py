"""The robot contract: immutable percepts, validated commands (the module's table)."""

import math

import pytest

from skills.contract import ERS7, NO_BALL, Command, CommandError, Percept, Pose


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf, "fast", None])
@pytest.mark.parametrize("field", ["forward", "left", "turn"])
def test_walk_rejects_non_finite_values_naming_the_field(field, bad):
    args = {"forward": 0.0, "left": 0.0, "turn": 0.0, field: bad}
    with pytest.raises(CommandError, match=f"walk.{field}"):
        Command().walk(**args)


def test_walk_clamps_out_of_range_to_the_robot_limits():
    c = Command()
    c.walk(5.0, -3.0, 99.0)
    assert (c.forward, c.left, c.turn) == (ERS7.max_forward, -ERS7.max_left, ERS7.max_turn)
    c.walk(-1.0, 0.0, -99.0)
    assert c.forward == -ERS7.max_backward and c.turn == -ERS7.max_turn


def test_head_and_mouth_clamp_and_reject():
    c = Command()
    c.head(3.0, -5.0)
    assert (c.pan, c.tilt) == (ERS7.pan_limit, ERS7.tilt_min)
    c.mouth(2.0)
    assert c.mouth_angle == ERS7.mouth_open_max
    c.mouth(-1.0)
    assert c.mouth_angle == 0.0
    with pytest.raises(CommandError, match="head.tilt"):
        c.head(0.0, math.nan)
    with pytest.raises(CommandError, match="mouth"):
        c.mouth(math.inf)


def test_special_actions_and_indicators_reject_unknown_names():
    c = Command()
    c.special_action("forward_kick")
    assert c.special == "forward_kick"
    with pytest.raises(CommandError, match="not a special action of the ERS-7; use one of forward_kick"):
        c.special_action("bicycle_kick")
    c.indicator("face", 3.0)
    assert c.indicators == {"face": 1.0}
    with pytest.raises(CommandError, match="indicator 'ears'"):
        c.indicator("ears", 1.0)


def test_radio_rejects_oversized_unserialisable_and_too_many_messages():
    c = Command()
    c.say({"token": 1})
    assert c.messages == [{"token": 1}] and c.sized_messages == [({"token": 1}, 11)]
    with pytest.raises(CommandError, match="over the 256-byte payload limit"):
        c.say("x" * 300)
    with pytest.raises(CommandError, match="not JSON-serialisable"):
        c.say({1, 2})
    for _ in range(ERS7.radio_messages - 1):
        c.say(0)
    with pytest.raises(CommandError, match="more than 4 messages"):
        c.say(0)


def test_empty_command_freezes_and_as_dict_lists_only_what_was_set():
    c = Command()
    assert c.empty and c.as_dict() == {} and not c.commanded_walk
    c.walk(0.1, 0.0, 0.0)
    assert not c.empty and c.as_dict() == {"walk": [0.1, 0.0, 0.0]}


def test_percepts_are_immutable():
    p = Percept(1, 0.0, NO_BALL, Pose(0, 0, 0), (), (), 0, 0, 0, False, 0.9, 0, 0, False, (), None)
    with pytest.raises(AttributeError):
        p.frame = 2
    with pytest.raises(AttributeError):
        p.ball.seen = True
