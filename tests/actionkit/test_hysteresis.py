"""doHysteresis to the letter of seed 3.3.5, Band, minimum dwell and Ladder."""

import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from actionkit import Action, Band, Brain, ConditionError, Ladder

LOW, HIGH = 0.30, 0.70  # the seed's goalie, 3.3.5


class Goalie(Action):
    """Attack under LOW, defend over HIGH; counts switches."""

    def __init__(self, min_dwell=0):
        super().__init__()
        self.attack, self.defend = Action(name="Attack"), Action(name="Defend")
        self.near = Band(lambda: self.frame.percept, LOW, HIGH)
        self.subState = self.defend
        self.min_dwell = min_dwell
        self.switches = 0

    def decideNextAction(self):
        before = self.subState
        self.doHysteresis(self.attack, self.near.leaving, self.defend, self.near.entering,
                          min_dwell=self.min_dwell)
        self.switches += self.subState is not before
        self.runSubState()


def _crossings(values, start_side):
    """How often the signal passes from one side of the band to the other."""
    side, n = start_side, 0
    for v in values:
        now = "below" if v < LOW else "above" if v > HIGH else None
        if now is not None and now != side:
            side, n = now, n + 1
    return n


inside = st.floats(min_value=LOW, max_value=HIGH)
anywhere = st.floats(min_value=0.0, max_value=1.5) | st.just(math.nan)


@given(st.lists(inside, min_size=1, max_size=60))
def test_signal_inside_the_band_never_switches(values):
    goalie = Goalie()
    brain = Brain(goalie)
    for v in values:
        brain.step(v)
    assert goalie.switches == 0 and goalie.subState is goalie.defend


@given(st.lists(anywhere, min_size=1, max_size=80))
def test_switches_never_exceed_band_crossings(values):
    goalie = Goalie()
    brain = Brain(goalie)
    for v in values:
        brain.step(v)
    assert goalie.switches <= _crossings(values, "above")


@given(st.lists(anywhere, min_size=1, max_size=80), st.booleans())
def test_band_state_follows_the_last_sample_outside_the_band(values, start):
    band = Band(lambda: 0.0, LOW, HIGH, active=start)
    expected = start
    for v in values:
        got = band.update(v)
        if v < LOW:
            expected = True
        elif v > HIGH:
            expected = False
        assert got == expected


@given(st.lists(st.tuples(st.booleans(), st.booleans()), min_size=1, max_size=40),
       st.sampled_from(["a1", "a2", None]))
def test_do_hysteresis_matches_the_seed_pseudocode(conditions, start):
    """The seed: if subState == action1: if condition1(): subState = action2;
    else: if condition2(): subState = action1. Conditions are evaluated only there."""
    a1, a2 = Action(name="a1"), Action(name="a2")
    parent = Action(name="p")
    parent.subState = {"a1": a1, "a2": a2, None: None}[start]
    model = parent.subState
    for c1, c2 in conditions:
        calls: list[int] = []
        parent.doHysteresis(a1, lambda c1=c1, calls=calls: calls.append(1) or c1, a2,
                            lambda c2=c2, calls=calls: calls.append(2) or c2)
        if model is a1:
            expected_calls = [1]
            if c1:
                model = a2
        else:
            expected_calls = [2]
            if c2:
                model = a1
        assert parent.subState is model and calls == expected_calls


def test_min_dwell_holds_a_fresh_occupant():
    goalie = Goalie(min_dwell=5)
    brain = Brain(goalie)
    brain.step(0.1)  # defend -> attack at once (defend was not in a run yet)
    assert goalie.subState is goalie.attack
    for _ in range(3):
        brain.step(0.9)  # attack has run 1..3 frames: held
    assert goalie.subState is goalie.attack
    brain.step(0.9)
    brain.step(0.9)  # counter reached 5 before this frame's decision
    assert goalie.subState is goalie.defend


@pytest.mark.parametrize("low, high", [(0.7, 0.3), (0.5, 0.5), (math.nan, 1.0), (0.0, math.inf)])
def test_band_rejects_bad_thresholds(low, high):
    with pytest.raises(ConditionError, match="low < high"):
        Band(lambda: 0.0, low, high)


def test_band_rejects_a_value_instead_of_a_function():
    with pytest.raises(ConditionError, match="not callable"):
        Band(0.5, LOW, HIGH)


class Speed(Action):
    def __init__(self, bands):
        super().__init__()
        self.rungs = [Action(name=n) for n in ("Near", "Mid", "Far")]
        self.ladder = Ladder(lambda: self.frame.percept, self.rungs, bands)

    def decideNextAction(self):
        self.ladder.apply(self)
        self.runSubState()


def test_ladder_climbs_and_descends_with_hysteresis():
    root = Speed([(0.4, 0.6), (1.0, 1.4)])
    brain = Brain(root)
    seen = []
    for v in [0.45, 0.65, 0.5, 0.45, 0.35, 1.5, 1.2, 0.9, 0.1, 1.6, 0.2]:
        brain.step(v)
        seen.append(root.subState.name)
    assert seen == ["Near", "Mid", "Mid", "Mid", "Near", "Far", "Far", "Mid", "Near", "Far", "Near"]


@given(st.lists(st.floats(min_value=0.5, max_value=0.7), min_size=1, max_size=30))
def test_ladder_signal_inside_one_band_never_switches_after_the_first_choice(values):
    root = Speed([(0.4, 0.8), (1.0, 1.4)])
    brain = Brain(root)
    names = []
    for v in values:
        brain.step(v)
        names.append(root.subState.name)
    assert len(set(names)) == 1


def test_ladder_rejects_overlapping_bands_and_wrong_counts():
    acts = [Action(), Action(), Action()]
    with pytest.raises(ConditionError, match="overlaps"):
        Ladder(lambda: 0.0, acts, [(0.1, 0.5), (0.4, 0.9)])
    with pytest.raises(ConditionError, match="need 2 bands"):
        Ladder(lambda: 0.0, acts, [(0.1, 0.5)])
