"""walk: every action a tree defines, each once, parents first; the one walk report, trace and reload use."""

from collections.abc import Iterator

from actionkit import Action, Brain, TraceRecorder, defined_actions, walk


class Holder(Action):
    """Holds children in each place walk looks: slots, outState, attributes, containers."""

    def __init__(self, name, **parts):
        super().__init__(name)
        for key, value in parts.items():
            setattr(self, key, value)


def names(actions):
    return [a.name for a in actions]


def test_walk_goes_through_slots_then_outstate_then_attributes_and_into_containers():
    slot, out = Action(name="InSlot"), Action(name="Out")
    in_list, in_dict, in_tuple, in_set = (Action(name=n) for n in ("L", "D", "T", "S"))
    root = Holder("Root", items=[in_list, {"k": in_dict}], pair=(in_tuple, "not an action"),
                  bag={in_set}, helper=object())
    root.set_slot("legs", slot)
    root.outState = out
    assert names(walk(root)) == ["Root", "InSlot", "Out", "L", "D", "T", "S"]


def test_walk_yields_an_action_reached_twice_or_through_a_cycle_once():
    a, b = Action(name="a"), Action(name="b")
    a.outState = b
    b.outState = a
    a.subState = a
    shared = Action(name="shared")
    root = Holder("Root", first=[shared, a], again={"x": shared}, also=b)
    assert names(walk(root)) == ["Root", "shared", "a", "b"]


def test_walk_of_several_roots_yields_what_they_share_once_in_root_order():
    shared = Action(name="shared")
    one, two = Holder("one", child=shared), Holder("two", child=shared)
    assert names(walk(one, two)) == ["one", "shared", "two"]
    assert list(walk()) == []


def test_walk_is_lazy_and_a_list_of_it_is_a_snapshot_of_the_tree():
    old_child, new_child = Action(name="old"), Action(name="new")
    root = Holder("Root")
    root.subState = old_child
    steps = walk(root)
    assert isinstance(steps, Iterator) and not isinstance(steps, list)
    snapshot = list(walk(root))
    root.subState = new_child
    assert names(snapshot) == ["Root", "old"]
    assert names(steps) == ["Root", "new"]


def test_defined_actions_are_the_walks_names_once_and_the_recorder_writes_them():
    twin_a, twin_b = Action(name="Twin"), Action(name="Twin")
    root = Holder("Root", pair=[twin_a, twin_b], last=Action(name="Last"))
    assert defined_actions(root) == ["Root", "Twin", "Last"]
    assert TraceRecorder.attach(Brain(root)).defined == ["Root", "Twin", "Last"]
