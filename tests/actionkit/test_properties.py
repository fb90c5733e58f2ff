"""Property tests of the Action semantics (DESIGN.md), one invariant per test.

Random action trees (actionkit.testing) run for random numbers of frames with handovers,
DONE, failures, exceptions in every hook, slot switches, skipped slots and shared
instances; the invariants are read from the log of real hook calls.
"""

from hypothesis import given
from hypothesis import strategies as st

from actionkit.testing import (
    ScriptedTree,
    action_trees,
    check_begin_finish_alternate,
    check_children_finish_first,
    check_counter_counts_decides,
    check_finish_in_last_frame_or_next,
    check_last_frame_id,
    check_nothing_open,
    check_one_run_per_slot,
    check_runs_consecutive,
    run_frames,
)

frames = st.integers(min_value=1, max_value=40)


def _played(tree: ScriptedTree, n: int, close: bool = True) -> ScriptedTree:
    return run_frames(tree, n, close=close)


@given(action_trees(), frames)
def test_begin_and_finish_alternate_for_every_action_starting_with_begin(tree, n):
    assert check_begin_finish_alternate(_played(tree, n).log) == []


@given(action_trees(), frames)
def test_every_decide_is_inside_a_run_and_counter_counts_decides_since_begin(tree, n):
    assert check_counter_counts_decides(_played(tree, n).log) == []


@given(action_trees(), frames)
def test_a_run_spans_consecutive_frames_only(tree, n):
    assert check_runs_consecutive(_played(tree, n).log) == []


@given(action_trees(), frames)
def test_late_finish_comes_in_the_frame_after_the_last_execution_at_the_latest(tree, n):
    assert check_finish_in_last_frame_or_next(_played(tree, n).log) == []


@given(action_trees(), frames)
def test_per_slot_one_run_at_a_time_and_old_finish_precedes_new_begin(tree, n):
    assert check_one_run_per_slot(_played(tree, n).log) == []


@given(action_trees(), frames)
def test_children_finish_before_their_parent(tree, n):
    assert check_children_finish_first(_played(tree, n).log) == []


@given(action_trees(), frames)
def test_after_close_nothing_is_in_a_run(tree, n):
    tree = _played(tree, n)
    assert check_nothing_open(tree.log) == []
    assert not any(node.inRun for node in tree.nodes.values())


@given(action_trees(), frames)
def test_last_frame_id_is_the_frame_of_the_last_decide(tree, n):
    tree = _played(tree, n, close=False)
    assert check_last_frame_id(tree.log, tree.nodes) == []


@given(action_trees(), frames)
def test_brain_stays_usable_after_errors_frame_ids_keep_counting(tree, n):
    tree = _played(tree, n)
    assert tree.brain is not None and tree.brain.frameID == n
    root = tree.root.name
    executed = {r.frame for r in tree.log if r.name == root and r.kind in ("begin", "decide")}
    # The root is executed in every frame (its begin may raise), errors or not.
    assert executed == set(range(1, n + 1))
