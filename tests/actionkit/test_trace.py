"""Trace events, the JSON Lines recorder, the active path and the rich tree."""

import io

from rich.console import Console

from actionkit import Action, Brain, TraceRecorder, read_jsonl, rich_tree

from .helpers import Parent, Rec


def _tree():
    log = []
    b = Rec("B", log)
    a = Rec("A", log, decide=lambda s: b if s.counter == 2 else None)
    return Parent("Root", log, a)


def test_events_name_frame_path_slot_counter_and_reason():
    brain = Brain(_tree())
    rec = TraceRecorder.attach(brain)
    brain.step()
    brain.step()
    brain.close()
    kinds = [(e.frame, e.kind, ">".join(e.path), e.detail or e.reason) for e in rec.events]
    assert kinds == [
        (1, "begin", "Root", None),
        (1, "begin", "Root>A", None),
        (1, "decide", "Root>A", "continue"),
        (1, "decide", "Root", "continue"),
        (2, "decide", "Root>A", "handover"),
        (2, "handover", "Root>A", "B"),
        (2, "finish", "Root>A", "handover"),
        (2, "begin", "Root>B", None),
        (2, "decide", "Root>B", "continue"),
        (2, "decide", "Root", "continue"),
        (2, "finish", "Root>B", "closed"),
        (2, "finish", "Root", "closed"),
    ]
    finish_a = rec.of_kind("finish")[0]
    assert finish_a.slot == "subState" and finish_a.counter == 2 and finish_a.action == "A"


def test_jsonl_round_trip(tmp_path):
    brain = Brain(_tree(), name="robot1")
    rec = TraceRecorder.attach(brain)
    for _ in range(3):
        brain.step()
    path = tmp_path / "trace.jsonl"
    rec.write_jsonl(path)
    lines = path.read_text().splitlines()
    assert '"format": "actionkit-trace/1"' in lines[0] and "robot1" in lines[0]
    assert read_jsonl(path) == rec.events


def test_read_jsonl_names_the_bad_line():
    import pytest

    with pytest.raises(ValueError, match="trace line 2"):
        read_jsonl(['{"format": "actionkit-trace/1"}', "not json"])


def test_active_path_shows_counters_and_rich_tree_renders():
    class Player(Action):
        def __init__(self):
            super().__init__()
            self.legs, self.head = _tree(), Action(name="Scan")

        def decideNextAction(self):
            self.run_slot("legs", self.legs)
            self.run_slot("head", self.head)

    brain = Brain(Player(), name="dog")
    assert brain.active_path() == ""
    brain.step()
    assert brain.active_path() == "Player[1]>{legs: Root[1]>A[1], head: Scan[1]}"
    out = io.StringIO()
    Console(file=out, width=80, color_system=None).print(rich_tree(brain))
    text = out.getvalue()
    for part in ("dog frame 1", "Player counter=1", "legs: Root counter=1", "head: Scan"):
        assert part in text


def test_no_observer_means_no_events_and_removing_stops_them():
    brain = Brain(_tree())
    rec = TraceRecorder()
    brain.step()
    brain.add_observer(rec)
    brain.step()
    n = len(rec)
    brain.remove_observer(rec)
    brain.step()
    assert n > 0 and len(rec) == n
