"""Hot reload of a running tree: opt-in rebuild of what ``__init__`` computed, and the report of
actions that kept their old ``__init__`` state."""

from __future__ import annotations

import os
import sys
import textwrap

import pytest

from actionkit import Action, Brain
from actionkit.reload import ModuleWatcher, RebuildError, rebuild

GOALIE = '''
from actionkit import Action, Band

ATTACK_UNDER = {low}
DEFEND_OVER = 0.70


class Attack(Action):
    pass


class Defend(Action):
    pass


class Goalie(Action):
{optin}
    def __init__(self):
        super().__init__()
        self.attack = Attack()
        self.defend = Defend()
        self.near = Band(lambda: self.frame.percept, ATTACK_UNDER, DEFEND_OVER)
        self.kicks = 0
        self.subState = self.defend
{extra}
    def decideNextAction(self):
        self.doHysteresis(self.attack, self.near.leaving, self.defend, self.near.entering)
        self.seen = self.frame.percept
        self.runSubState()
'''


@pytest.fixture
def goalie_module(tmp_path, monkeypatch):
    """Writes goalie_mod.py; returns (write(low, optin, extra), import it)."""
    monkeypatch.syspath_prepend(str(tmp_path))
    monkeypatch.delitem(sys.modules, "goalie_mod", raising=False)
    path = tmp_path / "goalie_mod.py"
    version = [0]

    def write(low: float = 0.30, optin: str = "", extra: str = "") -> None:
        text = GOALIE.format(low=low, optin=textwrap.indent(optin, "    ") if optin else "",
                             extra=textwrap.indent(extra, "    ") if extra else "")
        path.write_text(textwrap.dedent(text))
        version[0] += 1
        os.utime(path, ns=(version[0] * 10**9, version[0] * 10**9))  # a change the watcher sees

    def load():
        import importlib

        return importlib.import_module("goalie_mod")

    yield write, load, tmp_path
    sys.modules.pop("goalie_mod", None)


def play(write, load, tmp_path, optin: str):
    """A Goalie that has played 5 frames attacking (ball at 0.2 m), and its watcher."""
    write(optin=optin)
    module = load()
    root = module.Goalie()
    brain = Brain(root)
    for _ in range(5):
        brain.step(0.2)
    watcher = ModuleWatcher(module, [tmp_path])
    return module, root, brain, watcher


def test_an_opted_in_action_rebuilds_init_values_keeping_its_run_state(goalie_module):
    write, load, tmp = goalie_module
    module, root, brain, watcher = play(write, load, tmp, "reload_rebuild = True")
    attack, defend = root.attack, root.defend
    assert root.subState is attack and attack.counter == 5 and root.counter == 5
    root.kicks = 3
    write(low=0.10, optin="reload_rebuild = True")
    result = watcher.reload(watcher.changed(), [root])
    assert result.ok and result.rebuilt == ["Goalie"] and result.stale == []
    assert "rebuilt __init__ of Goalie" in str(result)
    assert type(root) is module.Goalie and root.near.low == 0.10  # the new threshold
    # run state kept: counter, lastFrameID, in-run status, slot occupant, child instances
    assert root.counter == 5 and root.lastFrameID == 5 and root.inRun
    assert root.subState is attack and root.attack is attack and root.defend is defend
    assert attack.inRun and attack.counter == 5
    assert root.kicks == 0  # set by __init__: rebuilt
    assert root.seen == 0.2  # not set by __init__: kept
    brain.step(0.2)  # the run goes on where it was
    assert root.counter == 6 and root.lastFrameID == 6 and attack.counter == 6


def test_an_init_change_without_opt_in_is_reported_as_kept_old_state(goalie_module):
    write, load, tmp = goalie_module
    _, root, _, watcher = play(write, load, tmp, "")
    write(low=0.10)  # only a module constant that __init__ reads changed
    result = watcher.reload(watcher.changed(), [root])
    assert result.ok and result.rebuilt == [] and result.stale == ["Goalie"]
    assert root.near.low == 0.30  # old __init__ state kept, and said so:
    text = str(result)
    assert "kept old __init__ state: Goalie" in text and "reload_rebuild = True" in text


def test_an_unchanged_init_is_neither_rebuilt_nor_reported(goalie_module):
    write, load, tmp = goalie_module
    _, root, _, watcher = play(write, load, tmp, "reload_rebuild = True")
    root.kicks = 3
    write(optin="reload_rebuild = True", extra="def later(self):\n    return 1\n")
    result = watcher.reload(watcher.changed(), [root])
    assert result.ok and result.rebuilt == [] and result.stale == [] and result.migrated == 3
    assert root.kicks == 3


def test_a_failing_rebuild_keeps_the_whole_old_state_and_says_why(goalie_module):
    write, load, tmp = goalie_module
    _, root, brain, watcher = play(write, load, tmp, "reload_rebuild = True")
    before = dict(vars(root))
    write(low=0.90, optin="reload_rebuild = True")  # low above high: Band refuses it
    result = watcher.reload(watcher.changed(), [root])
    assert result.rebuilt == [] and len(result.rebuild_errors) == 1
    assert result.rebuild_errors[0].startswith("Goalie: rebuild failed (ConditionError: Band: thresholds")
    assert result.rebuild_errors[0].endswith("old state kept")
    assert vars(root) == before
    brain.step(0.2)
    assert root.counter == 6


def test_rebuild_passes_init_arguments_stored_under_their_own_names():
    class Kick(Action):
        reload_rebuild = True

        def __init__(self, power: float, name: str | None = None) -> None:
            super().__init__(name)
            self.power = power
            self.reach = power * 2

    kick = Kick(0.5, name="Big")
    brain = Brain(kick)
    brain.step()
    kick.power, kick.reach = 0.25, 99.0
    rebuild(kick)
    assert kick.reach == 0.5 and kick.name == "Big" and kick.counter == 1 and kick.inRun


def test_rebuild_names_the_argument_it_cannot_find():
    class Pass(Action):
        def __init__(self, target: str) -> None:
            super().__init__()
            self._target = target

    with pytest.raises(RebuildError, match=r"Pass.*'target'.*self\.target.*reload_args"):
        rebuild(Pass("left"))


def test_reload_args_gives_the_arguments_explicitly():
    class Pass(Action):
        def __init__(self, target: str) -> None:
            super().__init__()
            self._target = target
            self.built = target.upper()

        def reload_args(self) -> tuple[tuple[object, ...], dict[str, object]]:
            return (self._target,), {}

    p = Pass("left")
    p.built = "stale"
    rebuild(p)
    assert p.built == "LEFT"


def test_rebuild_points_helpers_back_at_the_kept_children_and_calls_on_rebuild():
    from actionkit import Ladder

    class Slow(Action):
        pass

    class Fast(Action):
        pass

    class Gait(Action):
        reload_rebuild = True
        top = 1.0

        def __init__(self) -> None:
            super().__init__()
            self.slow, self.fast = Slow(), Fast()
            self.ladder = Ladder(lambda: self.frame.percept, [self.slow, self.fast],
                                 [(0.4 * self.top, 0.6 * self.top)])
            self.carried: object = None

        def decideNextAction(self):
            self.ladder.apply(self)
            self.runSubState()

        def on_rebuild(self, old_state):
            self.carried = old_state["ladder"]

    gait = Gait()
    brain = Brain(gait)
    for _ in range(3):
        brain.step(1.0)
    slow, fast, old_ladder = gait.slow, gait.fast, gait.ladder
    assert gait.subState is fast and fast.counter == 3
    Gait.top = 2.0  # a class constant __init__ reads
    rebuild(gait)
    assert gait.ladder is not old_ladder and gait.ladder.highs == [1.2]
    assert gait.ladder.actions == [slow, fast] and gait.ladder.actions[1] is fast
    assert gait.carried is old_ladder
    brain.step(1.0)  # 1.0 is now below the new band's high: the ladder keeps Fast (no jump)
    assert gait.subState is fast and fast.counter == 4
    brain.step(0.5)  # and moves down to the kept Slow under the new low (0.8)
    assert gait.subState is slow and slow.inRun and not fast.inRun


def test_an_action_listed_as_stale_is_rebuilt_when_its_class_opts_in_later(goalie_module):
    write, load, tmp = goalie_module
    _, root, _, watcher = play(write, load, tmp, "")
    write(low=0.10)
    assert watcher.reload(watcher.changed(), [root]).stale == ["Goalie"]
    write(low=0.10, extra="def later(self):\n    return 1\n")  # still stale: said again
    assert watcher.reload(watcher.changed(), [root]).stale == ["Goalie"]
    write(low=0.10, optin="reload_rebuild = True")  # __init__ as last time; the state is older
    result = watcher.reload(watcher.changed(), [root])
    assert result.rebuilt == ["Goalie"] and result.stale == [] and root.near.low == 0.10
    write(low=0.10, optin="reload_rebuild = True", extra="def later(self):\n    return 2\n")
    assert watcher.reload(watcher.changed(), [root]).rebuilt == []  # up to date now


def test_a_raising_on_reload_hook_is_reported_and_the_other_actions_still_move(goalie_module):
    write, load, tmp = goalie_module
    _, root, _, watcher = play(write, load, tmp, "")
    write(extra="def on_reload(self, old_class):\n    raise KeyError('gone')\n")
    result = watcher.reload(watcher.changed(), [root])
    assert result.ok and result.migrated == 3
    assert result.rebuild_errors == ["Goalie: on_reload raised KeyError: 'gone'"]
    assert "problems: Goalie: on_reload raised" in str(result)


REACTIVE = '''
from actionkit import Behaviour, Layer, ReactiveAction


class Walk(Behaviour):
    def execute(self):
        self.steps = getattr(self, "steps", 0) + 1
        self.write("speed", {speed})


def make_root():
    return ReactiveAction(Layer([Walk()], name="legs"), name="Legs")
'''


def test_a_reactive_behaviour_moves_to_new_code_keeping_its_state(tmp_path, monkeypatch):
    monkeypatch.syspath_prepend(str(tmp_path))
    monkeypatch.delitem(sys.modules, "reactive_mod", raising=False)
    path = tmp_path / "reactive_mod.py"
    path.write_text(REACTIVE.format(speed=0.1))
    os.utime(path, ns=(10**9, 10**9))
    import reactive_mod

    root = reactive_mod.make_root()
    brain = Brain(root)
    assert [brain.step({})["speed"] for _ in range(3)] == [0.1, 0.1, 0.1]
    watcher = ModuleWatcher(reactive_mod, [tmp_path])
    path.write_text(REACTIVE.format(speed=0.2))
    os.utime(path, ns=(2 * 10**9, 2 * 10**9))
    result = watcher.reload(watcher.changed(), [root])
    assert not result.rebuild_errors
    walk = root.stack.layers[0].behaviours[0]
    assert type(walk).__module__ == "reactive_mod" and walk.steps == 3  # same object, state kept
    assert brain.step({})["speed"] == 0.2 and walk.steps == 4 and root.stack.frame == 4
