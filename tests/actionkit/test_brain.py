"""The Brain's frame context: percept in, command out, nothing global."""

from actionkit import Action, Brain


class Echo(Action):
    def decideNextAction(self):
        self.frame.command["seen"] = self.frame.percept
        self.frame.command["frame"] = self.frame.id


def test_step_passes_the_percept_and_returns_a_fresh_command():
    brain = Brain(Echo())
    first = brain.step("ball")
    second = brain.step(None)
    assert first == {"seen": "ball", "frame": 1}
    assert second == {"seen": None, "frame": 2} and first is not second


def test_command_factory_makes_the_command_type():
    class Cmd:
        def __init__(self):
            self.data = {}

        def __setitem__(self, k, v):
            self.data[k] = v

    out = Brain(Echo(), command_factory=Cmd).step(3)
    assert isinstance(out, Cmd) and out.data == {"seen": 3, "frame": 1}


def test_nothing_commanded_gives_an_empty_command():
    assert Brain(Action()).step() == {}


def test_two_brains_run_side_by_side_independently():
    a, b = Brain(Echo(), name="a"), Brain(Echo(), name="b")
    a.step(1)
    a.step(2)
    assert b.step(9) == {"seen": 9, "frame": 1} and a.frameID == 2


def test_replacing_the_root_between_frames_finishes_the_old_one():
    old, new = Action(name="old"), Action(name="new")
    brain = Brain(old)
    brain.step()
    brain.root = new
    assert not old.inRun and old.finishReason.value == "preempted"
    brain.step()
    assert new.inRun and brain.root is new
