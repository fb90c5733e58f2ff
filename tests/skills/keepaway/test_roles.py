"""The keepaway roles' parameter objects and the Keeper's frame as a sequence of named steps."""

import dataclasses

import pytest

from actionkit import Brain
from skills import keepaway
from skills.contract import HOLD_LIMIT, NO_BALL, Command, Percept, Pose
from skills.keepaway import attacker, keeper, pass_choice, supporter
from skills.robot import RobotInfo

PARAMS = [
    (attacker, attacker.AttackerParams, attacker.ATTACKER),
    (pass_choice, pass_choice.PassChoiceParams, pass_choice.PASS_CHOICE),
    (supporter, supporter.SupporterParams, supporter.SUPPORTER),
    (keeper, keeper.KeeperParams, keeper.KEEPER),
]


@pytest.mark.parametrize(("module", "cls", "default"), PARAMS, ids=lambda v: getattr(v, "__name__", ""))
def test_each_role_module_has_one_frozen_parameter_object_with_a_default_instance(module, cls, default):
    assert type(default) is cls and default == cls() and cls.__module__ == module.__name__
    own = [v for v in vars(module).values() if isinstance(v, type) and v.__module__ == module.__name__]
    assert [v for v in own if dataclasses.is_dataclass(v)] == [cls]
    field = dataclasses.fields(cls)[0].name
    with pytest.raises(dataclasses.FrozenInstanceError):
        setattr(default, field, 0)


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
