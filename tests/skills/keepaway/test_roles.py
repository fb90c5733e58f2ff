"""The keepaway modules' parameter objects and the Keeper's frame as a sequence of named steps."""

import ast
import dataclasses
import inspect

import pytest

from actionkit import Brain
from skills import keepaway
from skills.contract import HOLD_LIMIT, NO_BALL, Command, Percept, Pose
from skills.keepaway import (
    attacker,
    baselines,
    common,
    keeper,
    pass_choice,
    passing,
    positioning,
    receive,
    supporter,
    token,
)
from skills.robot import RobotInfo

PARAMS = [
    (attacker, attacker.AttackerParams, attacker.ATTACKER),
    (pass_choice, pass_choice.PassChoiceParams, pass_choice.PASS_CHOICE),
    (supporter, supporter.SupporterParams, supporter.SUPPORTER),
    (keeper, keeper.KeeperParams, keeper.KEEPER),
    (passing, passing.PassingParams, passing.PASSING),
    (receive, receive.ReceiveParams, receive.RECEIVE),
    (positioning, positioning.PositioningParams, positioning.POSITIONING),
    (token, token.TokenProtocolParams, token.TOKEN_PROTOCOL),
    (baselines, baselines.BaselinesParams, baselines.BASELINES),
    (common, common.CommonParams, common.COMMON),
]


@pytest.mark.parametrize(("module", "cls", "default"), PARAMS, ids=lambda v: getattr(v, "__name__", ""))
def test_each_keepaway_module_has_one_frozen_parameter_object_with_a_default_instance(module, cls, default):
    assert type(default) is cls and default == cls() and cls.__module__ == module.__name__
    own = [v for v in vars(module).values() if isinstance(v, type) and v.__module__ == module.__name__]
    # token's TokenAgent is a (mutable) dataclass too: the parameter object is the one frozen one
    assert [v for v in own if dataclasses.is_dataclass(v) and v.__dataclass_params__.frozen] == [cls]
    field = dataclasses.fields(cls)[0].name
    with pytest.raises(dataclasses.FrozenInstanceError):
        setattr(default, field, 0)


@pytest.mark.parametrize("module", [m for m, _, _ in PARAMS], ids=lambda m: m.__name__)
def test_no_keepaway_module_keeps_a_tuned_number_as_a_module_level_name(module):
    assigned = [node for node in ast.parse(inspect.getsource(module)).body
                if isinstance(node, (ast.Assign, ast.AnnAssign))]
    targets = [t for node in assigned
               for t in (node.targets if isinstance(node, ast.Assign) else [node.target])]
    names = [t.id for t in targets if isinstance(t, ast.Name)]
    values = {n: getattr(module, n) for n in names}
    assert [n for n, v in values.items() if isinstance(v, (int, float)) and not isinstance(v, bool)] == []


def test_a_helper_reads_its_parameters_when_used_so_an_edited_value_takes_effect(monkeypatch):
    assert len(receive.roll_path(0.0, 0.0, 1.0, 0.0)) > 10
    monkeypatch.setattr(receive, "RECEIVE", dataclasses.replace(receive.RECEIVE, horizon=10))
    assert len(receive.roll_path(0.0, 0.0, 1.0, 0.0)) == 10
    before = passing.lane_margin((0.0, 0.0), (1.5, 0.0), [(0.75, 1.0)])
    monkeypatch.setattr(passing, "PASSING", dataclasses.replace(passing.PASSING, taker_speed=0.0))
    assert passing.lane_margin((0.0, 0.0), (1.5, 0.0), [(0.75, 1.0)]) > before


def test_a_token_agent_built_after_an_edit_uses_the_edited_request_interval(monkeypatch):
    monkeypatch.setattr(token, "TOKEN_PROTOCOL", dataclasses.replace(token.TOKEN_PROTOCOL, request_every=2))
    agent = token.TokenAgent.starting(2, first_holder=1)
    sent = []
    for _ in range(4):
        agent.request()
        sent += agent.tick()
    assert len(sent) == 2  # frames 0 and 2, not once in 5


def test_the_package_exports_the_roles_and_their_parameters():
    for name in keepaway.__all__:
        assert getattr(keepaway, name) is not None
    assert keepaway.Keeper is keeper.Keeper and keepaway.KEEPER is keeper.KEEPER


def test_the_pass_choice_slack_is_what_the_hold_limit_leaves_after_hold_safe():
    assert pass_choice.PASS_CHOICE.limit_slack == HOLD_LIMIT - pass_choice.PASS_CHOICE.hold_safe > 0


def test_a_keeper_frame_reads_the_radio_detects_a_reset_arbitrates_picks_a_role_and_writes_the_radio():
    info = RobotInfo(2, 0, 1, 3, 5.4, 3.6, 0.8, region=3.0)
    root = keeper.Keeper(info)
    steps = []
    for name in ("_read_radio", "_detect_reset", "_arbitrate_token", "_pick_role", "_write_radio"):
        method = getattr(root, name)
        setattr(root, name, lambda *a, _m=method, _n=name: (steps.append(_n), _m(*a))[1])
    percept = Percept(1, 0.0, NO_BALL, Pose(1.0, 0.0, 0.0), (), (), 0, 0, 0, False, 0.9, 0, 0, False, (),
                      None)
    Brain(root, command_factory=Command).step(percept)
    assert steps == ["_read_radio", "_detect_reset", "_arbitrate_token", "_pick_role", "_write_radio"]
    assert root.role == "supporter" and root.subState is root.supporter  # robot 2 starts without the token
