"""The anomaly report finds a planted chattering pair, a never-run action and error runs."""

from actionkit import Action, Brain, TraceRecorder
from actionkit.report import anomaly_report, defined_actions, runs_from_events


class Flip(Action):
    """No hysteresis: switches every 2 frames between two children (a planted chatter)."""

    def __init__(self):
        super().__init__()
        self.a, self.b = Action(name="Attack"), Action(name="Defend")
        self.spare = [Action(name="NeverRuns")]
        self.subState = self.a

    def decideNextAction(self):
        if self.counter % 2 == 0:
            self.subState = self.b if self.subState is self.a else self.a
        self.runSubState()


def test_report_finds_the_chattering_pair_and_the_action_that_never_ran():
    brain = Brain(Flip())
    rec = TraceRecorder.attach(brain)
    for _ in range(40):
        brain.step()
    brain.close()
    assert set(rec.defined) == {"Flip", "Attack", "Defend", "NeverRuns"}
    report = anomaly_report(runs_from_events(rec.events), rec.defined)
    print(report.format())
    assert report.never_executed == ["NeverRuns"]
    (where, a, b, n), *_ = report.chattering
    assert (where, a, b) == ("Flip", "Attack", "Defend") and n >= 15
    runs, mean = report.per_action["Attack"]
    assert runs == 11 and 1.8 < mean <= 2.0  # frame 1 alone, then 2-frame runs


def test_a_hysteresis_switch_is_not_chattering_and_errors_are_listed():
    class Boom(Action):
        def decideNextAction(self):
            raise RuntimeError("sensor unplugged")

    class Slow(Action):
        def __init__(self):
            super().__init__()
            self.a, self.b, self.bad = Action(name="A"), Action(name="B"), Boom()
            self.subState = self.a

        def decideNextAction(self):
            if self.counter == 20:
                self.subState = self.b
            if self.counter == 30:
                self.subState = self.bad
            try:
                self.runSubState()
            except RuntimeError:
                pass

    brain = Brain(Slow())
    rec = TraceRecorder.attach(brain)
    for _ in range(35):
        brain.step()
    report = anomaly_report(runs_from_events(rec.events), rec.defined)
    assert report.chattering == [] and report.never_executed == []
    assert len(report.errors) >= 1 and "sensor unplugged" in report.errors[0].detail


def test_defined_actions_walks_slots_pipelines_and_attributes():
    inner = Action(name="Leaf")
    pipe = Action(name="P1") >> Action(name="P2")

    class Root(Action):
        def __init__(self):
            super().__init__()
            self.table = {"x": inner}
            self.set_slot("legs", pipe)

    assert defined_actions(Root()) == ["Root", "Pipeline", "P1", "P2", "Leaf"]
