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


def test_active_root_is_the_root_only_while_it_is_in_a_run():
    from actionkit import DONE

    class OnceDone(Action):
        def decideNextAction(self):
            return DONE if self.counter == 2 else None

    root = OnceDone()
    brain = Brain(root)
    assert brain.active_root is None
    brain.step()
    assert brain.active_root is root
    brain.step()
    assert brain.active_root is None and brain.outcome is DONE
    brain.step()
    assert brain.active_root is root
    brain.close()
    assert brain.active_root is None


def test_the_engine_protocol_runs_in_order_around_the_seed_hooks():
    from actionkit import FinishReason

    log = []

    class Logged(Action):
        def engine_begin(self, owner, slot, brain):
            log.append(("engine_begin", self.name, slot, self.inRun))
            super().engine_begin(owner, slot, brain)

        def engine_finish(self, reason):
            log.append(("engine_finish", self.name, reason.value, self.inRun))
            super().engine_finish(reason)

        def beginAction(self):
            log.append(("beginAction", self.name, self.counter, self.inRun))

        def finishAction(self):
            log.append(("finishAction", self.name, self.finishReason.value, self.inRun))

    class Top(Logged):
        def decideNextAction(self):
            self.run_slot("legs", self.child)

    top = Top(name="top")
    top.child = Logged(name="leg")
    brain = Brain(top)
    brain.step()
    brain.finish(top, FinishReason.PREEMPTED)  # the public seam Action.set_slot uses
    assert log == [
        ("engine_begin", "top", "root", False), ("beginAction", "top", 0, True),
        ("engine_begin", "leg", "legs", False), ("beginAction", "leg", 0, True),
        ("engine_finish", "leg", "parent_ended", True), ("finishAction", "leg", "parent_ended", False),
        ("engine_finish", "top", "preempted", True), ("finishAction", "top", "preempted", False),
    ]
    brain.step()  # the root slot still holds top: a new run begins
    assert top.inRun and top.counter == 1 and brain.frameID == 2


def test_an_action_runs_its_slots_through_brain_run_slot():
    calls = []

    class Watching(Brain):
        def run_slot(self, owner, name):
            calls.append((owner, name))
            return super().run_slot(owner, name)

    class Top(Action):
        def decideNextAction(self):
            self.subState = self.subState or Action(name="leaf")
            self.runSubState()
            self.run_slot("head", self.head)

    top = Top(name="top")
    top.head = Action(name="head")
    brain = Watching(top)
    brain.step()
    assert calls == [(brain, "root"), (top, "subState"), (top, "head")]
