"""The Action semantics of DESIGN.md, case by case."""

import pytest

from actionkit import DONE, Action, Brain, FinishReason, fail

from .helpers import Parent, Rec


def test_counter_is_zero_in_begin_and_k_in_kth_decide_and_frame_ids_start_at_one():
    log = []
    brain = Brain(Rec("a", log))
    assert brain.frameID == 0
    for _ in range(3):
        brain.step()
    assert log == [(1, "begin", "a", 0), (1, "decide", "a", 1), (2, "decide", "a", 2),
                   (3, "decide", "a", 3)]
    assert brain.root.lastFrameID == 3


def test_returning_self_goes_on():
    log = []
    brain = Brain(Rec("a", log, decide=lambda a: a))
    brain.step()
    brain.step()
    assert [e[1] for e in log] == ["begin", "decide", "decide"]


def test_handover_finishes_first_and_successor_runs_in_the_same_frame():
    log = []
    b = Rec("b", log)
    a = Rec("a", log, decide=lambda a: a.outState)
    a.setOutState(b)
    parent = Parent("p", log, a)
    brain = Brain(parent)
    command = brain.step()
    assert log[2:] == [(1, "begin", "a", 0), (1, "decide", "a", 1), (1, "finish", "a", "handover"),
                       (1, "begin", "b", 0), (1, "decide", "b", 1)]
    assert parent.subState is b and command == {}
    assert a.getOutState() is b


def test_done_ends_the_run_and_the_parent_observes_it():
    log = []
    child = Rec("c", log, decide=lambda a: DONE if a.counter == 2 else None)
    parent = Parent("p", log, child)
    brain = Brain(parent)
    brain.step()
    assert parent.result is None
    brain.step()
    assert parent.result is DONE and child.outcome is DONE
    assert child.finishReason is FinishReason.DONE and not child.inRun
    assert parent.subState is child  # the slot keeps its occupant; running it again restarts it
    brain.step()
    assert log[-2:] == [(3, "begin", "c", 0), (3, "decide", "c", 1)]


def test_failure_says_why():
    log = []
    child = Rec("grab", log, decide=lambda a: fail("ball too far"))
    parent = Parent("p", log, child)
    Brain(parent).step()
    assert parent.result.ok is False and parent.result.reason == "ball too far"
    assert child.outcome == fail("ball too far")


def test_late_finish_when_the_parent_skips_the_child():
    log = []
    child = Rec("c", log)
    parent = Parent("p", log, child)
    parent.skip = lambda p: p.counter == 2
    brain = Brain(parent)
    brain.step()
    brain.step()
    # Finished during frame 2, after the parent decided not to run it.
    assert log[-2:] == [(2, "decide", "p", 2), (2, "finish", "c", "not_executed")]
    brain.step()
    assert log[-3:] == [(3, "decide", "p", 3), (3, "begin", "c", 0), (3, "decide", "c", 1)]


def test_late_finish_of_a_subtree_whose_parent_was_not_executed_children_first():
    log = []
    leaf = Rec("leaf", log)
    mid = Parent("mid", log, leaf)
    top = Parent("top", log, mid)
    top.skip = lambda p: p.counter == 2
    brain = Brain(top)
    brain.step()
    brain.step()
    assert log[-3:] == [(2, "decide", "top", 2), (2, "finish", "leaf", "not_executed"),
                        (2, "finish", "mid", "not_executed")]


def test_preempting_assignment_finishes_old_before_new_begins_and_new_command_wins():
    """py_trees #132 / BehaviorTree.CPP #106: the old one's cleanup must not win."""

    class Walker(Action):
        def __init__(self, name, speed):
            super().__init__(name)
            self.speed = speed

        def decideNextAction(self):
            self.frame.command["walk"] = self.speed

        def finishAction(self):
            self.frame.command["walk"] = 0.0  # cleanup: stop walking

    class Chooser(Action):
        def __init__(self):
            super().__init__()
            self.slow, self.fast = Walker("slow", 0.1), Walker("fast", 0.3)

        def decideNextAction(self):
            self.subState = self.fast if self.frame.percept else self.slow
            self.runSubState()

    brain = Brain(Chooser())
    assert brain.step(False) == {"walk": 0.1}
    assert brain.step(True) == {"walk": 0.3}
    assert brain.root.slow.finishReason is FinishReason.PREEMPTED


def test_finish_reasons_parent_ended_and_closed():
    log = []
    leaf = Rec("leaf", log)
    mid = Parent("mid", log, leaf, decide=lambda a: DONE if a.counter == 2 else None)
    top = Parent("top", log, mid)
    brain = Brain(top)
    brain.step()
    brain.step()
    assert (2, "finish", "leaf", "parent_ended") in log
    assert (2, "finish", "mid", "done") in log
    brain.step()
    brain.close()
    assert log[-3:] == [(3, "finish", "leaf", "closed"), (3, "finish", "mid", "closed"),
                        (3, "finish", "top", "closed")]
    assert not any(a.inRun for a in (leaf, mid, top))


def test_named_slots_run_in_parallel_and_finish_independently():
    log = []

    class Dog(Action):
        def __init__(self):
            super().__init__()
            self.legs, self.head = Rec("Chase", log), Rec("Track", log)
            self.look = True

        def decideNextAction(self):
            self.run_slot("legs", self.legs)
            if self.look:
                self.run_slot("head", self.head)

    dog = Dog()
    brain = Brain(dog)
    brain.step()
    assert brain.active_path() == "Dog[1]>{legs: Chase[1], head: Track[1]}"
    dog.look = False
    brain.step()
    assert (2, "finish", "Track", "not_executed") in log and dog.legs.inRun
    assert brain.active_path() == "Dog[2]>{legs: Chase[2]}"
    assert dog.legs.slot_name == "legs" and dog.legs.parent is dog
    assert dog.slots["head"] is dog.head


def test_assigning_the_same_action_does_not_restart_it():
    log = []

    class P(Action):
        def __init__(self):
            super().__init__()
            self.c = Rec("c", log)

        def decideNextAction(self):
            self.subState = self.c
            self.runSubState()

    brain = Brain(P())
    for _ in range(3):
        brain.step()
    assert [e[1] for e in log] == ["begin", "decide", "decide", "decide"]


def test_clearing_a_slot_preempts_its_occupant():
    log = []
    child = Rec("c", log)
    parent = Parent("p", log, child)
    parent.skip = lambda p: p.counter > 1
    parent.decide = lambda p: setattr(p, "subState", None) if p.counter == 2 else None
    brain = Brain(parent)
    brain.step()
    brain.step()
    assert (2, "finish", "c", "preempted") in log and parent.subState is None


def test_root_handover_replaces_the_root():
    log = []
    b = Rec("b", log)
    a = Rec("a", log, decide=lambda a: b)
    brain = Brain(a)
    brain.step()
    assert brain.root is b and log[-1] == (1, "decide", "b", 1)


def test_moving_an_action_to_another_slot_restarts_it_there():
    log = []
    shared = Rec("s", log)

    class P(Action):
        def decideNextAction(self):
            self.run_slot("head" if self.counter == 1 else "legs", shared)

    brain = Brain(P())
    brain.step()
    brain.step()
    assert log == [(1, "begin", "s", 0), (1, "decide", "s", 1), (2, "finish", "s", "preempted"),
                   (2, "begin", "s", 0), (2, "decide", "s", 1)]
    assert shared.slot_name == "legs"


@pytest.mark.parametrize("frames", [1, 5])
def test_brain_close_finishes_deepest_first(frames):
    log = []
    top = Parent("top", log, Parent("mid", log, Rec("leaf", log)))
    with Brain(top) as brain:
        for _ in range(frames):
            brain.step()
    finishes = [e[2] for e in log if e[1] == "finish"]
    assert finishes == ["leaf", "mid", "top"]


def test_engine_detach_leaves_a_fresh_action_and_reattach_restores_the_run_and_adds_new_slots():
    class Top(Action):
        def decideNextAction(self):
            self.runSubState()

    top, leaf = Top(name="top"), Action(name="leaf")
    top.subState = leaf
    top.outState = Action(name="next")
    brain = Brain(top)
    brain.step()
    brain.step()
    table = top.__dict__["_slots"]
    saved = top.engine_detach()
    assert not top.inRun and top.slots == {} and top.lastFrameID == 0
    Action.__init__(top, "top")  # what a rebuild does between the two calls
    replacement = Action(name="replacement")
    top.set_slot("head", Action(name="head"))
    top.set_slot("subState", Action(name="new leaf"))
    top.engine_reattach(saved, lambda a: replacement if a.name == "head" else a)
    assert top.__dict__["_slots"] is table
    assert dict(top.slots) == {"subState": leaf, "head": replacement}
    assert top.inRun and top.counter == 2 and top.lastFrameID == 2 and top.outState.name == "next"
    brain.step()
    assert top.counter == 3 and leaf.counter == 3


def test_engine_initialised_tells_whether_action_init_ran():
    class Forgot(Action):
        def __init__(self):
            pass

    assert Action().engine_initialised and not Forgot().engine_initialised


def test_no_module_reaches_into_another_objects_privates_but_the_brains_run_record():
    # The seams of issue 14: outside action.py only brain.py reads an action's run record
    # and slot table (documented in actionkit.action), and no module names them as strings.
    import ast
    from pathlib import Path

    import actionkit

    allowed = {
        "action.py": {"_runOwner", "_runSlot"},  # other Actions' fields, in their own class
        "brain.py": {"_runOwner", "_runSlot", "_brain", "_slots"},
    }
    engine_names = {"_slots", "_runOwner", "_runSlot", "_brain", "_outState"}
    found = {}
    for path in sorted(Path(actionkit.__file__).parent.glob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if (isinstance(node, ast.Attribute) and node.attr.startswith("_")
                    and not node.attr.startswith("__")
                    and not (isinstance(node.value, ast.Name) and node.value.id in ("self", "cls"))):
                found.setdefault(path.name, set()).add(node.attr)
            elif (isinstance(node, ast.Constant) and node.value in engine_names
                    and path.name != "action.py"):
                found.setdefault(path.name, set()).add(repr(node.value))
    assert found == allowed
