"""The invariant checks of actionkit.testing catch planted violations."""

import pytest
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

from actionkit import Brain, FinishReason
from actionkit.testing import (
    HookRecord,
    ScriptedAction,
    Step,
    build_tree,
    check_begin_finish_alternate,
    check_children_finish_first,
    check_counter_counts_decides,
    check_finish_in_last_frame_or_next,
    check_last_frame_id,
    check_nothing_open,
    check_one_run_per_slot,
    check_runs_consecutive,
    run_frames,
    tree_specs,
)


def rec(frame, kind, name, counter=0, reason=None, parent="P", slot="subState"):
    return HookRecord(frame, kind, name, counter, reason, parent, slot)


GOOD = [
    rec(1, "begin", "a"),
    rec(1, "decide", "a", 1),
    rec(2, "decide", "a", 2),
    rec(3, "finish", "a", 2, "not_executed"),
]


def test_good_log_passes_every_check():
    for check in (
        check_begin_finish_alternate,
        check_counter_counts_decides,
        check_runs_consecutive,
        check_finish_in_last_frame_or_next,
        check_one_run_per_slot,
        check_children_finish_first,
        check_nothing_open,
    ):
        assert check(GOOD) == [], check.__name__


def test_double_begin_is_caught():
    assert check_begin_finish_alternate([rec(1, "begin", "a"), rec(2, "begin", "a")])


def test_wrong_counter_and_decide_outside_run_are_caught():
    assert check_counter_counts_decides([rec(1, "begin", "a"), rec(1, "decide", "a", 2)])
    assert check_counter_counts_decides([rec(1, "decide", "a", 1)])


def test_gap_in_a_run_is_caught():
    log = [rec(1, "begin", "a"), rec(1, "decide", "a", 1), rec(3, "decide", "a", 2)]
    assert check_runs_consecutive(log)


def test_finish_two_frames_late_is_caught():
    log = [rec(1, "begin", "a"), rec(1, "decide", "a", 1), rec(3, "finish", "a", 1)]
    assert check_finish_in_last_frame_or_next(log)


def test_two_runs_in_one_slot_are_caught():
    log = [rec(1, "begin", "a"), rec(1, "begin", "b")]
    assert check_one_run_per_slot(log)


def test_parent_finishing_before_child_is_caught():
    log = [rec(1, "begin", "P", parent="brain"), rec(1, "begin", "c"), rec(1, "finish", "P")]
    assert check_children_finish_first(log)


def test_open_run_is_caught():
    assert check_nothing_open([rec(1, "begin", "a")])


def test_wrong_last_frame_id_is_caught():
    node = ScriptedAction("a", [Step()], [])
    node.lastFrameID = 5
    assert check_last_frame_id([rec(4, "decide", "a", 1)], {"a": node})


def _sweep_stopping_at_the_first_error(self, action, f):
    """The late finish before issue 13: a raising finishAction left the later siblings in a run."""
    for child in [c for c in action._slots.values()
                  if c is not None and c._runOwner is action and c.lastFrameID != f]:
        if child._runOwner is action:
            self.finish(child, FinishReason.NOT_EXECUTED)


def test_the_tree_strategy_finds_the_old_late_finish_bug_within_a_few_hundred_trees(monkeypatch):
    # Mutation check of the strategy itself: with the engine's late finish put back as it was
    # before issue 13, derandomized random trees must break an invariant well within the CI
    # profile's 1500 examples (about 1 tree in 100 does), or the property tests lost their teeth.
    monkeypatch.setattr(Brain, "_sweep", _sweep_stopping_at_the_first_error)
    seen = []

    @settings(max_examples=600, derandomize=True, database=None, phases=[Phase.generate],
              deadline=None, suppress_health_check=list(HealthCheck))
    @given(tree_specs(), st.integers(1, 40))
    def play(spec, n):
        seen.append(spec)
        log = run_frames(build_tree(spec), n).log
        assert check_runs_consecutive(log) + check_finish_in_last_frame_or_next(log) == []

    with pytest.raises(AssertionError):
        play()
    print(f"the old late finish broke an invariant in tree {len(seen)}")
