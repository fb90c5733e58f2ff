"""actionkit.reactive: one test per rule of the module docstring (R1-R12), properties over random
layers and inhibition graphs (actionkit.testing's layer strategies)."""

from __future__ import annotations

import doctest
import math
from fractions import Fraction

import pytest
from hypothesis import given
from hypothesis import strategies as st

import actionkit.reactive
from actionkit import (
    Action,
    Behaviour,
    Brain,
    InhibitionCycleError,
    Layer,
    ReactiveAction,
    ReactiveError,
    Stack,
    TraceRecorder,
    walk,
)
from actionkit.report import runs_from_events
from actionkit.testing import ACTUATOR_KINDS, LayerSpec, build_layer, layer_specs

TOL = 1e-9


def _clamp(a: float) -> float:
    return min(1.0, max(0.0, a))


def inhibited_activations(spec: LayerSpec, step: int) -> list[float]:
    """R2 as written, by recursion over each behaviour's inhibitors (no topological order)."""
    raw = [_clamp(b.activations[step % len(b.activations)]) for b in spec.behaviours]
    inhibitors: dict[int, list[int]] = {}
    for i, j in spec.inhibits:
        inhibitors.setdefault(j, []).append(i)
    memo: dict[int, float] = {}

    def t(j: int) -> float:
        if j not in memo:
            memo[j] = raw[j] * math.prod(1.0 - t(i) for i in inhibitors.get(j, []))
        return memo[j]

    return [t(j) for j in range(len(raw))]


def expected_finals(spec: LayerSpec, step: int) -> list[float]:
    """R3 on top: the inhibited activations' shares."""
    ts = inhibited_activations(spec, step)
    total = sum(ts)
    return [x / total if total > 0 else 0.0 for x in ts]


def run(layer: Layer, steps: int) -> list[tuple[list[float], dict]]:
    """Step ``layer`` ``steps`` times; each step's final activations and output."""
    out = []
    for _ in range(steps):
        output = layer.step({})
        out.append(([b.final_activation for b in layer.behaviours], output))
    return out


STEPS = st.integers(1, 6)


# ----- R1 raw activation -----------------------------------------------------------------------
@given(layer_specs(), STEPS)
def test_r1_raw_activation_is_the_clamped_return_value(spec, steps):
    layer = build_layer(spec)
    for step in range(steps):
        layer.step({})
        for b, bspec in zip(layer.behaviours, spec.behaviours, strict=True):
            assert b.raw_activation == _clamp(bspec.activations[step % len(bspec.activations)])


@pytest.mark.parametrize("bad", [math.nan, "0.5", None, [0.5]])
def test_r1_nan_or_non_number_activation_is_an_error_naming_the_behaviour(bad):
    class Odd(Behaviour):
        def activation(self):
            return bad

    layer = Layer([Behaviour("Fine"), Odd("Odd")], name="legs")
    with pytest.raises(ReactiveError, match=r"legs\.Odd") as info:
        layer.step({})
    assert "activation()" in str(info.value) + "".join(getattr(info.value, "__notes__", []))


def test_r1_bools_and_ints_count_as_numbers():
    class Flag(Behaviour):
        def activation(self):
            return self.sensors["on"]

    layer = Layer([Flag()])
    layer.step({"on": True})
    assert layer.behaviours[0].raw_activation == 1.0
    layer.step({"on": 0})
    assert layer.behaviours[0].raw_activation == 0.0


# ----- R2 inhibition order ---------------------------------------------------------------------
@given(layer_specs(), STEPS)
def test_r2_r3_final_activations_follow_the_product_rule_and_the_shares(spec, steps):
    layer = build_layer(spec)
    for step, (finals, _) in enumerate(run(layer, steps)):
        want = expected_finals(spec, step)
        assert finals == pytest.approx(want, abs=TOL)


@given(layer_specs(max_behaviours=6), st.data())
def test_r2_an_inhibition_cycle_is_an_error_naming_the_cycle(spec, data):
    n = len(spec.behaviours)
    if n == 1:
        cycle = [0]
    else:
        cycle = data.draw(st.lists(st.integers(0, n - 1), min_size=2, max_size=n, unique=True))
    edges = list(spec.inhibits) + [(cycle[k], cycle[(k + 1) % len(cycle)]) for k in range(len(cycle))]
    with pytest.raises(InhibitionCycleError) as info:
        build_layer(spec._replace(inhibits=tuple(edges)))
    message = str(info.value)
    named = message[message.index("(") + 1:message.index(")")].split(" -> ")
    assert named[0] == named[-1] and len(named) >= 2
    # the named cycle is made of inhibitions that were given
    pairs = {(f"b{i}", f"b{j}") for i, j in edges}
    assert all((a, b) in pairs for a, b in zip(named, named[1:], strict=False))


def test_r2_inhibition_does_not_chain():
    a, b, c = Behaviour("A"), Behaviour("B"), Behaviour("C")
    layer = Layer([a, b, c], inhibits={a: [b], b: [c]})
    layer.step({})
    assert (a.final_activation, b.final_activation, c.final_activation) == (0.5, 0.0, 0.5)


def test_r2_inhibits_takes_names_and_rejects_strangers():
    a, b = Behaviour("A"), Behaviour("B")
    layer = Layer([a, b], inhibits={"A": "B"})
    layer.step({})
    assert b.final_activation == 0.0
    with pytest.raises(ReactiveError, match="not one of the layer's behaviours"):
        Layer([Behaviour("X")], inhibits={"X": [Behaviour("Y")]})


# ----- R3 sharing ------------------------------------------------------------------------------
@given(layer_specs(), STEPS)
def test_r3_every_final_activation_lies_in_the_unit_interval(spec, steps):
    for finals, _ in run(build_layer(spec), steps):
        assert all(0.0 <= a <= 1.0 for a in finals)


@given(layer_specs(), STEPS)
def test_r3_final_activations_sum_to_one_or_are_all_zero(spec, steps):
    for finals, _ in run(build_layer(spec), steps):
        assert sum(finals) == pytest.approx(1.0, abs=TOL) or all(a == 0.0 for a in finals)


@given(layer_specs(), STEPS)
def test_r3_a_fully_active_inhibitor_silences_what_it_inhibits(spec, steps):
    layer = build_layer(spec)
    for step, (finals, _) in enumerate(run(layer, steps)):
        t = inhibited_activations(spec, step)
        for i, j in spec.inhibits:
            if t[i] == 1.0:
                assert finals[j] == 0.0


@given(layer_specs(), STEPS, st.data())
def test_r3_an_inactive_inhibitor_changes_nothing(spec, steps, data):
    inhibitors = sorted({i for i, _ in spec.inhibits})
    if not inhibitors:
        return
    who = data.draw(st.sampled_from(inhibitors))
    bspec = spec.behaviours[who]
    spec = spec._replace(behaviours=tuple(
        b._replace(activations=(0.0,)) if k == who else b for k, b in enumerate(spec.behaviours)))
    assert bspec.name == spec.behaviours[who].name
    with_it, without = run(build_layer(spec), steps), run(build_layer(spec, drop=who), steps)
    assert with_it == without


@given(layer_specs(), STEPS)
def test_r3_the_inhibited_together_never_exceed_what_the_inhibitor_leaves(spec, steps):
    for finals, _ in run(build_layer(spec), steps):
        for i in {i for i, _ in spec.inhibits}:
            share = sum(finals[j] for k, j in spec.inhibits if k == i)
            assert share <= 1.0 - finals[i] + TOL


def test_r3_a_behaviour_active_alone_takes_the_whole_share():
    class Weak(Behaviour):
        def activation(self):
            return 0.1

    layer = Layer([Weak(), Behaviour("Off")], inhibits={})
    layer.behaviours[1].activation = lambda: 0.0  # type: ignore[method-assign]
    layer.step({})
    assert layer.activations == {layer.behaviours[0]: 1.0, layer.behaviours[1]: 0.0}


# ----- R4 execution ----------------------------------------------------------------------------
@given(layer_specs(), STEPS)
def test_r4_active_behaviours_execute_and_the_others_run_inhibited(spec, steps):
    layer = build_layer(spec)
    history = run(layer, steps)
    for k, b in enumerate(layer.behaviours):
        assert len(b.calls) == steps
        was = 0.0
        for step, (call_step, kind, just_activated, just_inhibited) in enumerate(b.calls):
            level = history[step][0][k]
            assert call_step == step + 1
            assert kind == ("execute" if level > 0.0 else "inhibited")
            assert just_activated == (level > 0.0 and (step == 0 or was == 0.0))
            assert just_inhibited == (level == 0.0 and (step == 0 or was > 0.0))
            was = level


def test_r4_behaviours_execute_in_the_listed_order():
    order = []

    class Note(Behaviour):
        def execute(self):
            order.append(self.name)

    a, b, c = Note("A"), Note("B"), Note("C")
    Layer([c, a, b], inhibits={b: [a]}).step({})  # B inhibits A: A gets 0 and does not execute
    assert order == ["C", "B"]


# ----- R5 writes -------------------------------------------------------------------------------
def test_r5_a_write_outside_execute_is_an_error():
    b = Behaviour("Walk")
    Layer([b], name="legs")
    with pytest.raises(ReactiveError, match=r"legs\.Walk.*outside execute"):
        b.write("speed", 0.1)


@pytest.mark.parametrize("value", [math.nan, math.inf, (0.1, -math.inf)])
def test_r5_a_non_finite_write_is_an_error_naming_behaviour_and_actuator(value):
    class Bad(Behaviour):
        def execute(self):
            self.write("gait", value)

    with pytest.raises(ReactiveError, match=r"legs\.Bad.*'gait'.*not finite"):
        Layer([Bad()], name="legs").step({})


def test_r5_the_last_write_of_an_execute_wins():
    class Twice(Behaviour):
        def execute(self):
            self.write("speed", 0.1)
            self.write("speed", 0.2)

    assert Layer([Twice()]).step({}) == {"speed": 0.2}


# ----- R6 blend --------------------------------------------------------------------------------
def _writers(layer: Layer, name: str, step: int) -> list[tuple[float, object]]:
    out = []
    for b in layer.behaviours:
        if b.final_activation > 0.0:
            writes = dict(b.spec.writes[(step) % len(b.spec.writes)])
            if name in writes:
                out.append((b.final_activation, writes[name]))
    return out


def _exact_mean(pairs: list[tuple[float, float]]) -> float:
    """The weighted mean in exact rational arithmetic (no underflow, no rounding until the end)."""
    weight = sum(Fraction(w) for w, _ in pairs)
    return float(sum(Fraction(w) * Fraction(v) for w, v in pairs) / weight)


@given(layer_specs(), STEPS)
def test_r6_a_blended_value_is_the_activation_weighted_mean_of_the_values_written(spec, steps):
    layer = build_layer(spec)
    for step in range(steps):
        output = layer.step({})
        for name in ("speed", "gait"):
            writers = _writers(layer, name, step)
            if not writers:
                assert name not in output
                continue
            if name == "speed":
                assert output[name] == pytest.approx(_exact_mean(writers), abs=TOL)
            else:
                for c in range(3):
                    mean = _exact_mean([(w, v[c]) for w, v in writers])
                    assert output[name][c] == pytest.approx(mean, abs=TOL)


def test_r6_a_denormal_activation_does_not_distort_the_mean():
    # found by the soak: a weight of 5e-324 made a product round to twice its value
    class Put(Behaviour):
        def __init__(self, name, a, value):
            super().__init__(name)
            self.a, self.value = a, value

        def activation(self):
            return self.a

        def execute(self):
            self.write("speed", self.value)

    layer = Layer([Put("Big", 1.0, 0.0), Put("Tiny", 5e-324, 1.5), Put("Small", 5e-324, 0.5)])
    assert layer.step({})["speed"] == pytest.approx(0.0, abs=1e-300)
    layer = Layer([Put("Tiny", 5e-324, 1.5), Put("Small", 5e-324, 0.5)])
    assert layer.step({}) == {"speed": 1.0}  # the two share equally: (1.5 + 0.5) / 2


@given(layer_specs(), STEPS)
def test_r6_a_blended_value_lies_between_the_smallest_and_largest_written(spec, steps):
    layer = build_layer(spec)
    for step in range(steps):
        output = layer.step({})
        writers = _writers(layer, "speed", step)
        if writers:
            assert min(v for _, v in writers) <= output["speed"] <= max(v for _, v in writers)
        writers = _writers(layer, "gait", step)
        for c in range(3) if writers else ():
            assert min(v[c] for _, v in writers) <= output["gait"][c] <= max(v[c] for _, v in writers)


@given(layer_specs(), STEPS)
def test_r6_a_single_writers_value_passes_unchanged(spec, steps):
    layer = build_layer(spec)
    for step in range(steps):
        output = layer.step({})
        for name in ACTUATOR_KINDS:
            writers = _writers(layer, name, step)
            if len(writers) == 1:
                assert output[name] is writers[0][1]


# ----- R7 non-blendable values -----------------------------------------------------------------
@given(layer_specs(), STEPS)
def test_r7_a_flag_takes_the_value_of_its_most_active_writer_ties_to_the_first(spec, steps):
    layer = build_layer(spec)
    for step in range(steps):
        output = layer.step({})
        writers = _writers(layer, "kick", step)
        if writers:
            best = max(w for w, _ in writers)
            assert output["kick"] is next(v for w, v in writers if w == best)


@pytest.mark.parametrize("values", [(0.2, True), ((0.1, 0.2), (0.1, 0.2, 0.3)), (0.3, (0.1, 0.2))])
def test_r7_values_of_different_kinds_on_one_actuator_are_an_error(values):
    class Put(Behaviour):
        def __init__(self, name, value):
            super().__init__(name)
            self.value = value

        def execute(self):
            self.write("gait", self.value)

    layer = Layer([Put("One", values[0]), Put("Two", values[1])], name="legs")
    with pytest.raises(ReactiveError, match=r"'gait'.*One=.*Two="):
        layer.step({})


# ----- R8 outputs ------------------------------------------------------------------------------
@given(layer_specs(), STEPS)
def test_r8_output_is_this_steps_writes_and_actuators_keep_the_latest_values(spec, steps):
    layer = build_layer(spec)
    latest: dict = {}
    for _ in range(steps):
        output = layer.step({})
        assert output is layer.output
        latest.update(output)
        assert layer.actuators == latest


# ----- R9 stacks and rates ---------------------------------------------------------------------
class Clock(Behaviour):
    """Records the stack frames its layer stepped on and writes them."""

    def __init__(self, name, stack_ref, out):
        super().__init__(name)
        self.stack_ref, self.out, self.frames = stack_ref, out, []

    def execute(self):
        f = self.stack_ref[0].frame
        self.frames.append(f)
        self.write(self.out, f)


@given(st.lists(st.integers(1, 5), min_size=1, max_size=4), st.integers(1, 40))
def test_r9_a_layer_of_period_k_steps_on_frames_1_plus_multiples_of_k(periods, frames):
    ref: list[Stack] = []
    clocks = [Clock(f"c{i}", ref, f"out{i}") for i in range(len(periods))]
    stack = Stack([Layer([c], period=k, name=f"l{i}") for i, (c, k) in enumerate(zip(clocks, periods,
                                                                                   strict=True))])
    ref.append(stack)
    for _ in range(frames):
        stack.step({})
    for c, k in zip(clocks, periods, strict=True):
        assert c.frames == list(range(1, frames + 1, k))


def test_r9_higher_actuators_are_lower_sensors_in_the_same_frame_and_shadow_them():
    seen = []

    class Tactic(Behaviour):
        def execute(self):
            self.write("target", self.sensors["tick"] * 10)

    class Walk(Behaviour):
        def execute(self):
            seen.append((self.sensors["tick"], self.sensors.get("target")))
            self.write("speed", self.sensors["target"])

    stack = Stack([Layer([Walk()], name="body"), Layer([Tactic()], period=2, name="tactics")])
    outs = [stack.step({"tick": f, "target": -1}) for f in range(1, 6)]
    assert seen == [(1, 10), (2, 10), (3, 30), (4, 30), (5, 50)]
    assert [o["speed"] for o in outs] == [10, 10, 30, 30, 50]


def test_r9_sense_runs_every_frame_and_its_layer_reads_the_result():
    calls = []

    def mean_of(sensors):
        calls.append(sensors["x"])
        return {"mean": sum(calls) / len(calls)}

    class Read(Behaviour):
        def execute(self):
            self.write("mean", self.sensors["mean"])

    top = Layer([Read()], period=3, sense=mean_of, name="top")
    stack = Stack([Layer([Behaviour("Idle")], name="bottom"), top])
    for x in (3.0, 6.0, 9.0, 12.0):
        stack.step({"x": x})
    assert calls == [3.0, 6.0, 9.0, 12.0]
    assert top.output == {"mean": 7.5}  # its second step, on frame 4, read the mean of four frames


def test_r9_the_stack_returns_the_bottom_output_held_between_its_steps():
    class Count(Behaviour):
        def __init__(self):
            super().__init__()
            self.n = 0

        def execute(self):
            self.n += 1
            if self.n % 2:
                self.write("kick", True)

    stack = Stack([Layer([Count()], period=2, name="legs")])
    outs = [dict(stack.step({})) for _ in range(6)]
    assert outs == [{"kick": True}, {"kick": True}, {}, {}, {"kick": True}, {"kick": True}]


def test_r9_bad_stacks_and_layers_are_errors_that_say_what_to_do():
    with pytest.raises(ReactiveError, match="period=0"):
        Layer([Behaviour()], period=0)
    with pytest.raises(ReactiveError, match="two behaviours are named"):
        Layer([Behaviour("A"), Behaviour("A")])
    with pytest.raises(ReactiveError, match="two layers are named"):
        Stack([Layer([Behaviour()]), Layer([Behaviour()])])
    shared = Behaviour("Shared")
    Layer([shared], name="one")
    with pytest.raises(ReactiveError, match="already belongs to layer 'one'"):
        Layer([shared], name="two")
    class Forgot(Behaviour):
        def __init__(self):
            self.gain = 2.0

    with pytest.raises(ReactiveError, match=r"Forgot.__init__ did not call super\(\).__init__\(\)"):
        Layer([Forgot()])
    with pytest.raises(ReactiveError, match="not a Behaviour instance"):
        Layer([Behaviour, Behaviour()])  # type: ignore[list-item]
    with pytest.raises(ReactiveError, match="not callable"):
        Layer([Behaviour()], sense=3)  # type: ignore[arg-type]
    with pytest.raises(ReactiveError, match="sense returned"):
        Stack([Layer([Behaviour()], sense=lambda s: 3)]).step({})  # type: ignore[arg-type,return-value]


# ----- R10 determinism -------------------------------------------------------------------------
@given(layer_specs(), STEPS)
def test_r10_the_same_inputs_give_the_same_outputs(spec, steps):
    assert run(build_layer(spec), steps) == run(build_layer(spec), steps)


# ----- R11 in a Brain --------------------------------------------------------------------------
class Kick(Action):
    def __init__(self):
        super().__init__("Kick")
        self.begins = self.finishes = 0
        self.reasons = []

    def beginAction(self):
        self.begins += 1

    def decideNextAction(self):
        self.frame.command["kicked"] = self.frame.id

    def finishAction(self):
        self.finishes += 1
        self.reasons.append((self.frame.id, self.finishReason.value))


class Kicker(Behaviour):
    def __init__(self):
        super().__init__()
        self.kick = Kick()

    def activation(self):
        return self.sensors["kick"]

    def execute(self):
        self.run(self.kick)


class Stand(Behaviour):
    def execute(self):
        self.write("speed", 0.0)


def _kicking_brain(period=1):
    kicker, stand = Kicker(), Stand()
    host = ReactiveAction(Layer([kicker, stand], inhibits={kicker: [stand]}, period=period, name="legs"),
                          name="Reactive")
    return Brain(host), kicker, host


def test_r11_an_action_in_a_behaviour_runs_every_frame_and_finishes_the_frame_after():
    brain, kicker, host = _kicking_brain(period=2)
    kicks = [0, 1, 1, 1, 1, 0, 0, 0]
    commands = [brain.step({"kick": k}) for k in kicks]
    # frames 1, 3, 5, 7 are the layer's steps: the kicker becomes active at 3 (frame 2's
    # sensor waits for the layer's next step), its Kick runs at 3-6 (4 and 6 between the
    # steps), and at 7 the kicker is 0 again, so the Kick gets its late finish in frame 7
    assert [c.get("kicked") for c in commands] == [None, None, 3, 4, 5, 6, None, None]
    assert kicker.kick.begins == 1 and kicker.kick.reasons == [(7, "not_executed")]
    assert [c.get("speed") for c in commands] == [0.0, 0.0, None, None, None, None, 0.0, 0.0]


def test_r11_a_run_of_the_host_starts_the_stack_afresh():
    brain, kicker, host = _kicking_brain(period=3)
    for _ in range(4):
        brain.step({"kick": 1})
    assert host.stack.frame == 4
    brain.root = Action(name="Other")
    brain.step({})
    brain.root = host
    brain.step({"kick": 1})
    assert host.stack.frame == 1 and kicker.final_activation == 1.0 and kicker.just_activated


def test_r11_run_outside_a_reactive_action_is_an_error():
    layer = Layer([Kicker()], name="legs")
    with pytest.raises(ReactiveError, match=r"legs\.Kicker.*ReactiveAction"):
        layer.step({"kick": 1})


def test_r11_walk_finds_actions_inside_behaviours():
    brain, kicker, host = _kicking_brain()
    assert [a.name for a in walk(host)] == ["Reactive", "Kick"]


def test_r11_default_adapters_want_mappings():
    brain = Brain(ReactiveAction(Layer([Stand()])), command_factory=list)
    with pytest.raises(ReactiveError, match="not a mapping"):
        brain.step(3)
    with pytest.raises(ReactiveError, match="pass actuate="):
        brain.step({})


# ----- R12 trace -------------------------------------------------------------------------------
def test_r12_activations_and_stretches_appear_in_the_trace():
    class Ramp(Behaviour):
        def activation(self):
            return self.sensors["a"]

        def execute(self):
            self.write("speed", 0.2)

    ramp, base = Ramp(), Stand("Base")
    host = ReactiveAction(Layer([ramp, base], inhibits={ramp: [base]}, name="legs"), name="Reactive")
    brain = Brain(Action(name="Root"))
    brain.root = host
    rec = TraceRecorder.attach(brain)
    for a in (0.0, 0.5, 0.5, 1.0, 0.0):
        brain.step({"a": a})
    brain.close()
    events = [(e.frame, e.kind, e.action, e.detail, e.reason) for e in rec.events
              if e.slot == "legs"]
    assert events == [
        (1, "begin", "Base", None, None), (1, "activation", "Base", "1.00", None),
        (2, "begin", "Ramp", None, None), (2, "activation", "Ramp", "0.50", None),
        (2, "activation", "Base", "0.50", None),
        (4, "activation", "Ramp", "1.00", None), (4, "finish", "Base", None, "inhibited"),
        (5, "finish", "Ramp", None, "inhibited"), (5, "begin", "Base", None, None),
        (5, "activation", "Base", "1.00", None),
        (5, "finish", "Base", None, "closed"),
    ]
    runs = [(r.name, r.start, r.length, r.reason) for r in runs_from_events(rec.events) if r.slot == "legs"]
    assert sorted(runs) == [("Base", 1, 3, "inhibited"), ("Base", 5, 1, "closed"),
                            ("Ramp", 2, 3, "inhibited")]
    assert all(e.path[:-1] == ("Reactive",) for e in rec.events if e.slot == "legs")


def test_the_module_docstring_example_runs():
    assert doctest.testmod(actionkit.reactive).failed == 0
