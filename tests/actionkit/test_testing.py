"""The invariant checks of actionkit.testing catch planted violations."""

from actionkit.testing import (
    HookRecord,
    ScriptedAction,
    Step,
    check_begin_finish_alternate,
    check_children_finish_first,
    check_counter_counts_decides,
    check_finish_in_last_frame_or_next,
    check_last_frame_id,
    check_nothing_open,
    check_one_run_per_slot,
    check_runs_consecutive,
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
