"""outState pipes and ``>>`` pipelines (seed 3.3.7)."""

import pytest

from actionkit import DONE, Action, Brain, NotAnActionError, Pipeline, fail

from .helpers import Parent, Rec


def _stage(name, log, frames=2, outcome=None):
    def decide(a):
        if a.counter >= frames:
            return outcome if outcome is not None else a.outState
        return None

    return Rec(name, log, decide=decide)


def test_rshift_wires_out_states_and_runs_stages_in_order_then_ends():
    log = []
    a, b, c = (_stage(n, log) for n in "abc")
    pipe = a >> b >> c
    assert isinstance(pipe, Pipeline) and pipe.stages == [a, b, c]
    assert a.outState is b and b.outState is c and c.outState is DONE
    parent = Parent("p", log, pipe)
    brain = Brain(parent)
    order = []
    for _ in range(4):
        brain.step()
        order.append(pipe.subState.name)
    # a hands over in its 2nd frame, and b starts in that same frame.
    assert order == ["a", "b", "c", "c"]
    assert parent.result is DONE and not pipe.inRun


def test_pipeline_hands_over_to_its_own_out_state():
    log = []
    pipe = _stage("a", log, 1) >> _stage("b", log, 1)
    after = Rec("after", log)
    pipe.setOutState(after)
    parent = Parent("p", log, pipe)
    Brain(parent).step()
    assert parent.subState is after and after.inRun


def test_failure_of_a_stage_fails_the_pipeline():
    log = []
    pipe = _stage("a", log, 1, outcome=fail("lost ball")) >> _stage("b", log, 1)
    parent = Parent("p", log, pipe)
    Brain(parent).step()
    assert parent.result.ok is False and parent.result.reason == "lost ball"
    assert not any(e[2] == "b" for e in log)


def test_wiring_can_change_while_running():
    log = []
    a, b, c = _stage("a", log, 2), _stage("b", log, 1), _stage("c", log, 1)
    pipe = a >> b
    parent = Parent("p", log, pipe)
    brain = Brain(parent)
    brain.step()
    a.setOutState(c)  # Dynamic Architecture: reroute before a hands over
    brain.step()
    assert pipe.subState is c


def test_disconnected_stage_ends_the_pipeline():
    log = []
    a, b = _stage("a", log, 1), _stage("b", log, 1)
    pipe = a >> b
    a.setOutState(None)
    assert a.getOutState() is DONE
    parent = Parent("p", log, pipe)
    Brain(parent).step()
    assert parent.result is DONE and not b.inRun


def test_restarting_a_pipeline_begins_at_its_first_stage():
    log = []
    pipe = _stage("a", log, 1) >> _stage("b", log, 5)
    parent = Parent("p", log, pipe)
    parent.skip = lambda p: p.counter == 2
    brain = Brain(parent)
    brain.step()
    assert pipe.subState.name == "b"
    brain.step()  # pipeline not executed: late finish
    brain.step()
    assert pipe.subState.name == "b" and pipe.stages[0].counter == 1
    assert [e for e in log if e[2] == "a" and e[1] == "begin"][-1][0] == 3


def test_pipeline_rejects_non_actions():
    with pytest.raises(NotAnActionError, match="pipeline stage must be an Action"):
        Action() >> 3
    with pytest.raises(ValueError):
        Pipeline()
