"""Reactive behaviours after NimbRo (seed 002, section V): activation, inhibition, blending, layers.

Actions (the rest of actionkit) switch: one occupant a slot. Here behaviours are *activated*:
each has an activation in [0, 1] computed from its sensors, several are active at once, and
an actuator that several write takes the activation-weighted blend of their values. A
:class:`Layer` holds behaviours and their inhibitions; a :class:`Stack` runs layers at their
own rates, each higher layer's actuators being the sensors of the one below; a
:class:`ReactiveAction` runs a stack as an Action, so reactive and action-based parts share
one Brain, one trace and one replay.

The rules, exactly as implemented (``tests/actionkit/test_reactive.py`` has a test for each,
named after it):

R1 *Raw activation.* On each step of its layer a behaviour's ``sensors`` is set to the
   layer's sensors and ``activation()`` is called. A real number (or bool) is clamped to
   [0, 1] and kept as ``raw_activation``; NaN or a non-number is a :class:`ReactiveError`
   naming the behaviour.

R2 *Inhibition order.* ``inhibits={A: [B, C]}`` means A inhibits B and C. The inhibition graph
   must be acyclic (a cycle, self-inhibition included, is an :class:`InhibitionCycleError`
   naming the cycle, raised when the layer is built). In a topological order of the graph
   (behaviours listed earlier first among those ready), each behaviour's *inhibited
   activation* is ``t = raw × Π (1 − t_I)`` over the behaviours I that inhibit it. Inhibition
   does not chain: if A inhibits B and B inhibits C, C is scaled by B's inhibited activation,
   so a fully active A frees C (write ``{A: [B, C]}`` to inhibit both). As the product
   commutes, the order only guarantees each ``t_I`` is known before it is used.

R3 *Sharing.* Final activations are the inhibited ones normalised over the layer:
   ``final = t / Σ t``, or 0 for every behaviour when ``Σ t = 0``. Seed 002 V: "if an
   inhibiting behavior is not completely active, the inhibited behaviors share the remaining
   activation, such that the activation factors sum to one"; the successor framework
   (NimbRo-OP's Behaviour Control Framework) normalises the same way. Consequences, each
   tested: every final activation lies in [0, 1]; an inhibitor with ``t = 1`` silences what it
   inhibits (their finals are 0); an inhibitor with ``t = 0`` changes nothing (the finals are
   those of the layer without its inhibitions); the behaviours an inhibitor I inhibits have
   finals that together never exceed ``1 − final_I`` (up to rounding, 1e-9). An activation is
   a share, not a gain: a behaviour active alone has final activation 1.

R4 *Execution.* Then, in the layer's order, each behaviour with final activation > 0 runs
   ``execute()``; each with final activation 0 runs ``inhibited()`` instead (the successor
   framework's hook), on every such step. ``just_activated`` is True during the first
   ``execute()`` after a step at 0, ``just_inhibited`` during the first ``inhibited()`` after
   an active step; on the layer's first step the one that runs sees its flag True.

R5 *Writes.* ``self.write(name, value)`` is allowed only inside ``execute()`` (else a
   ReactiveError); writing the same actuator twice in one ``execute()`` keeps the last value.
   A number or vector component that is NaN or infinite is a ReactiveError naming the
   behaviour and the actuator.

R6 *Blend.* A value is *blendable* if it is an int or float (not a bool) or a tuple or list of
   them. When every writer of an actuator in a step wrote a blendable value of the same shape,
   the actuator takes the activation-weighted mean ``Σ final_w v_w / Σ final_w`` over its
   writers w (per component for vectors, given as a tuple), computed with the weights taken
   relative to the largest (the same mean, and no underflow for tiny activations) and held
   within the smallest and largest value written (which only guards rounding). A single
   writer's value passes unchanged. The seed says "the weighted sum of desired values, where
   the activation factors are used as weights": with R3's shares summing to one that *is* this
   mean when every active behaviour writes the actuator; dividing by the writers' total keeps
   one behaviour's walk speed from being shrunk toward 0 by active behaviours that do not
   drive the legs.

R7 *Non-blendable values* (a kick trigger, a bool, a name, None): the writer with the largest
   final activation wins, a tie going to the behaviour listed first. Blendable and
   non-blendable values, or vectors of different lengths, written to one actuator in one step
   are a ReactiveError naming the actuator and the writers.

R8 *Outputs.* ``Layer.step(sensors)`` returns a new dict of the actuators written in that step
   (also kept as ``output``); ``actuators`` keeps each actuator's latest value across steps,
   so an abstract actuator keeps configuring the layer below until a behaviour writes it
   again. ``activations`` maps each behaviour to its final activation of the latest step.

R9 *Stack and rates.* ``Stack([bottom, ..., top])`` lists layers fastest first. Each
   ``Stack.step(sensors)`` is one base frame f, counted from 1 (``frame``). (a) Sensors go up:
   layer i's sensors are ``sense(sensors of layer i − 1)`` if it has a ``sense`` function,
   else the same mapping; ``sense`` runs every base frame, so it may aggregate the faster
   readings (seed 002 V: abstract sensors "aggregated from faster, more basic sensors").
   (b) Each layer of period k steps on frames 1, 1 + k, 1 + 2k, ..., top layer first, and sees
   its sensors updated with the ``actuators`` of the layer above as they are now (what that
   layer wrote this frame counts; an actuator shadows a sensor of the same name). (c) The
   stack returns the bottom layer's ``output``: the writes of its latest step, held on the
   frames between its steps; what no behaviour writes is not commanded.

R10 *Determinism.* Nothing here reads a clock or random numbers: the same behaviours given
   the same sensors produce the same activations and outputs.

R11 *In a Brain.* :class:`ReactiveAction` steps its stack once per frame it is executed
   (``sensors(frame)`` in, ``actuate(frame, output)`` out); a run of it starts the stack from
   frame 1 with every activation at 0 (``Stack.reset``). ``Behaviour.run(action)`` executes an
   Action in the host's slot ``"layer.behaviour"`` with the engine's semantics; on the frames
   between its layer's steps the host executes it again while the behaviour stays active, so
   it runs every frame, and it gets its late finish the frame after the behaviour stops
   running it. Such an action writes the frame's command itself, before ``actuate``.

R12 *Trace.* While the Brain is traced, a behaviour whose final activation rises above 0 gets
   a ``begin`` event (path: the host's path and the behaviour's name; slot: the layer's name),
   an ``activation`` event (detail: the final activation to two decimals) then and whenever
   that rounded value changes, and a ``finish`` event with reason ``inhibited`` when it falls
   to 0 (counter: the base frames it was active). When the host's run ends, the stretches
   still open finish with the host's finish reason.

>>> class Go(Behaviour):
...     def execute(self):
...         self.write("speed", 0.3)
>>> class Halt(Behaviour):
...     def activation(self):
...         return self.sensors["danger"]
...     def execute(self):
...         self.write("speed", 0.0)
>>> go, halt = Go(), Halt()
>>> layer = Layer([go, halt], inhibits={halt: [go]})
>>> layer.step({"danger": 0.75})
{'speed': 0.075}
>>> layer.activations[go], layer.activations[halt]
(0.25, 0.75)
"""

from __future__ import annotations

import numbers
from collections.abc import Callable, Iterable, Mapping, MutableMapping, Sequence
from typing import Any, Optional, Union

from .action import Action
from .errors import InhibitionCycleError, ReactiveError
from .frame import Frame
from .outcome import Done
from .trace import TraceEvent

__all__ = [
    "INHIBITED",
    "Behaviour",
    "Layer",
    "ReactiveAction",
    "Sense",
    "Stack",
]

INHIBITED = "inhibited"
"""Finish reason in the trace of a behaviour whose final activation fell to 0 (R12)."""

Sense = Callable[[Mapping[str, Any]], Mapping[str, Any]]
"""A layer's abstract sensors from the sensors of the layer below (R9a)."""

_EMPTY: Mapping[str, Any] = {}
_UNTRACED = (0.0, 0)


class Behaviour:
    """A reactive behaviour: override ``activation()`` and ``execute()`` (and ``inhibited()``).

    ``activation()`` reads ``self.sensors`` and returns the raw activation (clamped to [0, 1],
    R1; the default is 1, always active); ``execute()`` writes actuators with
    ``self.write(name, value)`` while the final activation is above 0 (R4-R7). After each step
    of its layer ``raw_activation`` and ``final_activation`` hold this step's values.
    """

    def __init__(self, name: Optional[str] = None) -> None:
        self.name: str = name if name is not None else type(self).__name__
        self.sensors: Mapping[str, Any] = _EMPTY
        self.raw_activation: float = 0.0
        self.final_activation: float = 0.0
        self.just_activated: bool = False
        self.just_inhibited: bool = False
        self.layer: Optional[Layer] = None
        self._writes: Optional[dict[str, Any]] = None  # a dict only during execute()
        self._action: Optional[Action] = None  # the action run() executed in this step (R11)

    # ----- hooks ------------------------------------------------------------------------
    def activation(self) -> float:
        """The raw activation from ``self.sensors``, in [0, 1] (clamped if outside)."""
        return 1.0

    def execute(self) -> None:
        """Called on each step with final activation > 0: write the actuators."""

    def inhibited(self) -> None:
        """Called on each step with final activation 0 instead of ``execute()``."""

    # ----- what execute() uses -------------------------------------------------------------
    def write(self, name: str, value: Any) -> None:
        """Set actuator ``name`` to ``value`` for this step (blended with other writers, R6-R7)."""
        writes = self._writes
        if writes is None:
            raise ReactiveError(
                f"behaviour {self._where()}: write({name!r}, ...) outside execute(); write "
                "actuators only from execute(), which runs while the behaviour is active"
            )
        kind = value.__class__
        if kind is float:
            if value - value != 0.0:
                raise ReactiveError(self._bad_value(name, value))
        elif kind is tuple or kind is list:
            for v in value:
                if v.__class__ is float and v - v != 0.0:
                    raise ReactiveError(self._bad_value(name, value))
        writes[name] = value

    def run(self, action: Action) -> Optional[Done]:
        """Execute ``action`` this frame in the host's slot ``"layer.behaviour"`` (R11).

        Returns what ``Action.run_slot`` returns: None while it goes on, or its Done. Only from
        ``execute()`` of a behaviour whose stack runs in a :class:`ReactiveAction`.
        """
        host = self._host()
        if self._writes is None or host is None:
            where = "outside execute()" if self._writes is None else "in a stack no ReactiveAction runs"
            raise ReactiveError(
                f"behaviour {self._where()}: run({action!r}) was called {where}; an action runs "
                "from execute() of a behaviour whose stack a ReactiveAction executes in a Brain"
            )
        self._action = action
        return host.engine_run(self, action)

    @property
    def current_action(self) -> Optional[Action]:
        """The Action ``run()`` executed in this behaviour's latest step, or None (R11)."""
        return self._action

    # ----- the layer's protocol (a behaviour needs none of it) ------------------------------
    def engine_step(self, level: float, first: bool) -> Optional[dict[str, Any]]:
        """The layer's call in each step after the activations (R3-R5): keep the final
        activation ``level``, then run ``execute()`` and return its writes, or run
        ``inhibited()`` and return None. ``first``: the layer's first step."""
        was = self.final_activation
        self.final_activation = level
        self._action = None
        if level > 0.0:
            self.just_activated = first or was == 0.0
            self.just_inhibited = False
            writes: dict[str, Any] = {}
            self._writes = writes
            try:
                self.execute()
            finally:
                self._writes = None
            return writes
        self.just_inhibited = first or was > 0.0
        self.just_activated = False
        self.inhibited()
        return None

    def engine_reset(self) -> None:
        """Back to before the layer's first step (``Layer.reset``)."""
        self.raw_activation = self.final_activation = 0.0
        self.just_activated = self.just_inhibited = False
        self._action = None

    def actionkit_children(self) -> list[Any]:
        """What :func:`actionkit.walk` looks into: this behaviour's attributes but its layer."""
        return [value for key, value in vars(self).items() if key not in ("layer", "sensors")]

    # ----- helpers ------------------------------------------------------------------------
    def _host(self) -> Optional[ReactiveAction]:
        layer = self.layer
        stack = layer.stack if layer is not None else None
        return stack.host if stack is not None else None

    def _where(self) -> str:
        layer = self.layer
        return f"{layer.name}.{self.name}" if layer is not None else repr(self.name)

    def _bad_value(self, name: str, value: Any) -> str:
        return (f"behaviour {self._where()} wrote {value!r} to actuator {name!r}: not finite; "
                "write finite numbers (clamp or skip the write when a sensor is missing)")

    def __repr__(self) -> str:
        return f"<{type(self).__name__} {self.name!r} activation={self.final_activation:.3g}>"


def _topological(behaviours: list[Behaviour], edges: dict[int, list[int]], layer: str) -> list[int]:
    """Indices of ``behaviours`` in an order where each inhibitor precedes what it inhibits
    (listed order among those ready, R2); an InhibitionCycleError names a cycle."""
    n = len(behaviours)
    inhibitors = [0] * n
    for targets in edges.values():
        for j in targets:
            inhibitors[j] += 1
    order: list[int] = []
    ready = [i for i in range(n) if inhibitors[i] == 0]
    while ready:
        i = min(ready)
        ready.remove(i)
        order.append(i)
        for j in edges.get(i, ()):
            inhibitors[j] -= 1
            if inhibitors[j] == 0:
                ready.append(j)
    if len(order) == n:
        return order
    # Each behaviour left unordered has an unordered inhibitor: walk back along those until
    # one repeats, and that loop, read forwards, is a cycle.
    left = set(range(n)) - set(order)
    node = min(left)
    path: list[int] = []
    while node not in path:
        path.append(node)
        node = min(i for i, targets in edges.items() if i in left and node in targets)
    cycle = list(reversed(path[path.index(node):]))
    cycle.append(cycle[0])
    names = " -> ".join(behaviours[i].name for i in cycle)
    raise InhibitionCycleError(
        f"layer {layer!r}: the inhibitions form a cycle ({names}), so no order can apply them; "
        "remove one of these inhibitions"
    )


class Layer:
    """Behaviours, their inhibitions and a period: one level of the hierarchy (R1-R8).

    ``Layer(behaviours, inhibits={inhibitor: [inhibited, ...]}, period=k)``: behaviours or
    their names may be used in ``inhibits``. ``sense`` computes the layer's abstract sensors
    from the layer below's in a :class:`Stack` (R9). ``step(sensors)`` runs one step.
    """

    def __init__(
        self,
        behaviours: Iterable[Behaviour],
        inhibits: Optional[Mapping[Any, Any]] = None,
        period: int = 1,
        *,
        name: str = "layer",
        sense: Optional[Sense] = None,
    ) -> None:
        self.name = name
        members = list(behaviours)
        if not members:
            raise ReactiveError(f"layer {name!r}: no behaviours; give at least one Behaviour")
        by_name: dict[str, int] = {}
        for i, b in enumerate(members):
            if not isinstance(b, Behaviour):
                raise ReactiveError(f"layer {name!r}: {b!r} is not a Behaviour instance; "
                                    "subclass actionkit.reactive.Behaviour and pass an instance")
            if "_writes" not in vars(b):
                raise ReactiveError(f"layer {name!r}: {type(b).__name__}.__init__ did not call "
                                    "super().__init__(); add it as the first line of __init__")
            if b.name in by_name:
                raise ReactiveError(f"layer {name!r}: two behaviours are named {b.name!r}; give "
                                    "each a distinct name (Behaviour(name=...)) so traces tell them apart")
            if b.layer is not None and b.layer is not self:
                raise ReactiveError(f"layer {name!r}: behaviour {b.name!r} already belongs to layer "
                                    f"{b.layer.name!r}; a behaviour lives in one layer, make another")
            by_name[b.name] = i
        if isinstance(period, bool) or not isinstance(period, int) or period < 1:
            raise ReactiveError(f"layer {name!r}: period={period!r}; give a whole number of base "
                                "frames >= 1 (1 steps every frame, 2 every other frame, ...)")
        if sense is not None and not callable(sense):
            raise ReactiveError(f"layer {name!r}: sense={sense!r} is not callable; pass a function "
                                "from the lower layer's sensors to this layer's")
        self.period = period
        self.sense = sense
        self.stack: Optional[Stack] = None

        def index(item: Union[Behaviour, str], role: str) -> int:
            key = item if isinstance(item, str) else getattr(item, "name", None)
            i = by_name.get(key) if isinstance(key, str) else None
            if i is None or (not isinstance(item, str) and members[i] is not item):
                raise ReactiveError(f"layer {name!r}: {role} {item!r} in inhibits is not one of the "
                                    f"layer's behaviours ({', '.join(by_name)})")
            return i

        edges: dict[int, list[int]] = {}
        for inhibitor, inhibited in (inhibits or {}).items():
            named = [inhibited] if isinstance(inhibited, (str, Behaviour)) else list(inhibited)
            i = index(inhibitor, "inhibitor")
            mine = edges.setdefault(i, [])
            for target in named:
                j = index(target, "inhibited behaviour")
                if j not in mine:
                    mine.append(j)
        order = _topological(members, edges, name)
        for b in members:
            b.layer = self
        self.behaviours: tuple[Behaviour, ...] = tuple(members)
        inhibitors: list[list[int]] = [[] for _ in members]
        for i, targets in edges.items():
            for j in targets:
                inhibitors[j].append(i)
        # The order R2 applies inhibitions in: (index, its inhibitors' indices) per inhibited one.
        self._plan: tuple[tuple[int, tuple[int, ...]], ...] = tuple(
            (i, tuple(inhibitors[i])) for i in order if inhibitors[i])
        self._t = [0.0] * len(members)
        self.steps = 0
        self.output: dict[str, Any] = {}
        self.actuators: dict[str, Any] = {}

    @property
    def activations(self) -> dict[Behaviour, float]:
        """Each behaviour's final activation of the latest step (0 before the first)."""
        return {b: b.final_activation for b in self.behaviours}

    def reset(self) -> None:
        """Back to before the first step: activations 0, no outputs, no actuator values."""
        for b in self.behaviours:
            b.engine_reset()
        self.steps = 0
        self.output = {}
        self.actuators = {}

    def step(self, sensors: Mapping[str, Any]) -> dict[str, Any]:
        """One step: activations (R1-R3), execute or inhibited (R4), the blend (R6-R8)."""
        behaviours = self.behaviours
        t = self._t
        b = behaviours[0]
        hook = "activation"
        try:
            for i, b in enumerate(behaviours):
                b.sensors = sensors
                a = b.activation()
                if a.__class__ is not float:
                    a = _as_float(a, b)
                if a > 1.0:
                    a = 1.0
                elif not a >= 0.0:
                    if a != a:
                        raise ReactiveError(f"behaviour {self.name}.{b.name}: activation() returned NaN; "
                                            "return a number in [0, 1] (0 when a sensor is missing)")
                    a = 0.0
                b.raw_activation = a
                t[i] = a
            for i, inhibitors in self._plan:
                a = t[i]
                if a:
                    for k in inhibitors:
                        a *= 1.0 - t[k]
                    t[i] = a
            total = sum(t)  # in listed order, so dropping a factor of 1 changes no bit (R3)
            first = self.steps == 0
            self.steps += 1
            writers: dict[str, Any] = {}
            shared: Optional[dict[str, list[tuple[float, Any, Behaviour]]]] = None
            hook = "step"
            for i, b in enumerate(behaviours):
                level = t[i] / total if total > 0.0 else 0.0
                writes = b.engine_step(level, first)
                if writes:
                    for key, value in writes.items():
                        other = writers.get(key)
                        if other is None:
                            writers[key] = (level, value, b)
                        else:
                            if shared is None:
                                shared = {}
                            entries = shared.get(key)
                            if entries is None:
                                shared[key] = [other, (level, value, b)]
                            else:
                                entries.append((level, value, b))
        except BaseException as exc:
            if hook == "step":
                hook = "execute" if b.final_activation > 0.0 else "inhibited"
            exc.add_note(f"actionkit.reactive: raised in {self.name}.{b.name}.{hook}() at step "
                         f"{self.steps} of layer {self.name!r}")
            raise
        out = {key: entry[1] for key, entry in writers.items()}
        if shared is not None:
            for key, entries in shared.items():
                out[key] = _blend(self.name, key, entries)
        self.output = out
        if out:
            self.actuators.update(out)
        return out

    def __repr__(self) -> str:
        names = ", ".join(b.name for b in self.behaviours)
        return f"<Layer {self.name!r} period={self.period} [{names}]>"


def _as_float(a: Any, b: Behaviour) -> float:
    if isinstance(a, numbers.Real):  # bool, int, numpy numbers
        return float(a)
    where = f"{b.layer.name}.{b.name}" if b.layer is not None else b.name
    raise ReactiveError(f"behaviour {where}: activation() returned {a!r} ({type(a).__name__}); "
                        "return a number in [0, 1]")


def _blendable(value: Any) -> int:
    """-1: not blendable; 0: a number; n: a vector of n numbers (R6)."""
    kind = value.__class__
    if kind is float or kind is int:
        return 0
    if kind is tuple or kind is list:
        for v in value:
            if not (v.__class__ is float or v.__class__ is int):
                return -1
        return len(value) if value else -1
    return -1


def _blend(layer: str, key: str, entries: list[tuple[float, Any, Behaviour]]) -> Any:
    """The value of actuator ``key`` written by several behaviours (R6, R7)."""
    shapes = {_blendable(value) for _, value, _ in entries}
    if len(shapes) > 1:
        written = ", ".join(f"{b.name}={value!r}" for _, value, b in entries)
        raise ReactiveError(
            f"layer {layer!r}: actuator {key!r} was written with values that cannot be blended "
            f"together ({written}); write one kind of value to an actuator (numbers, vectors of one "
            "length, or non-blendable values such as flags)")
    shape = shapes.pop()
    if shape < 0:
        best = entries[0]
        for entry in entries[1:]:
            if entry[0] > best[0]:
                best = entry
        return best[1]
    # Weights relative to the largest, so tiny activations (denormal, say) cannot underflow
    # the products: the mean is the same, and its rounding stays that of numbers near 1.
    top = max(entry[0] for entry in entries)
    entries = [(w / top, value, b) for w, value, b in entries]
    weight = 0.0
    for w, _, _ in entries:
        weight += w
    if shape == 0:
        total = 0.0
        lo = hi = entries[0][1]
        for w, value, _ in entries:
            total += w * value
            if value < lo:
                lo = value
            elif value > hi:
                hi = value
        return min(max(total / weight, lo), hi)
    blended = []
    for c in range(shape):
        total = 0.0
        lo = hi = entries[0][1][c]
        for w, value, _ in entries:
            v = value[c]
            total += w * v
            if v < lo:
                lo = v
            elif v > hi:
                hi = v
        blended.append(min(max(total / weight, lo), hi))
    return tuple(blended)


class Stack:
    """Layers at their own rates, fastest first; higher actuators are lower sensors (R9).

    ``Stack([body, soccer, tactics])`` with periods 1, 2, 4 runs them as NimbRo's 83.3, 41.7
    and 20.83 Hz layers run relative to each other (seed 002 VI-VIII). ``step(sensors)`` is
    one base frame and returns the bottom layer's output.
    """

    def __init__(self, layers: Sequence[Layer], *, name: str = "stack") -> None:
        self.name = name
        members = list(layers)
        if not members:
            raise ReactiveError(f"stack {name!r}: no layers; give at least one Layer, fastest first")
        names: set[str] = set()
        for layer in members:
            if not isinstance(layer, Layer):
                raise ReactiveError(f"stack {name!r}: {layer!r} is not a Layer")
            if layer.name in names:
                raise ReactiveError(f"stack {name!r}: two layers are named {layer.name!r}; name each "
                                    "layer (Layer(..., name=...)) so traces and slots tell them apart")
            if layer.stack is not None and layer.stack is not self:
                raise ReactiveError(f"stack {name!r}: layer {layer.name!r} already belongs to stack "
                                    f"{layer.stack.name!r}")
            names.add(layer.name)
        for layer in members:
            layer.stack = self
        self.layers: tuple[Layer, ...] = tuple(members)
        self.host: Optional[ReactiveAction] = None
        self.frame = 0
        self._senses = any(layer.sense is not None for layer in members)

    def reset(self) -> None:
        """Back to before frame 1: every layer reset (``Layer.reset``)."""
        self.frame = 0
        for layer in self.layers:
            layer.reset()

    def due(self, layer: Layer) -> bool:
        """True if ``layer`` steps on the current frame: (frame - 1) % period == 0 (R9b)."""
        return (self.frame - 1) % layer.period == 0

    def step(self, sensors: Mapping[str, Any]) -> dict[str, Any]:
        """One base frame (R9): sensors up, due layers down; the bottom layer's output."""
        self.frame = f = self.frame + 1
        layers = self.layers
        views = self._views(sensors) if self._senses else None
        above: Optional[dict[str, Any]] = None
        for i in range(len(layers) - 1, -1, -1):
            layer = layers[i]
            if (f - 1) % layer.period == 0:
                view = sensors if views is None else views[i]
                if above:
                    view = {**view, **above}
                layer.step(view)
            above = layer.actuators
        return layers[0].output

    def _views(self, sensors: Mapping[str, Any]) -> list[Mapping[str, Any]]:
        """Each layer's sensors, bottom up (R9a): what ``sense`` makes of the layer below's."""
        views = []
        view = sensors
        for layer in self.layers:
            sense = layer.sense
            if sense is not None:
                view = sense(view)
                if not isinstance(view, Mapping):
                    raise ReactiveError(f"stack {self.name!r}: layer {layer.name!r}'s sense returned "
                                        f"{view!r}; return a mapping of sensor names to values")
            views.append(view)
        return views

    def __repr__(self) -> str:
        return f"<Stack {self.name!r} frame={self.frame} {[layer.name for layer in self.layers]}>"


def _percept_sensors(frame: Frame) -> Mapping[str, Any]:
    percept = frame.percept
    if not isinstance(percept, Mapping):
        raise ReactiveError(
            f"ReactiveAction at frame {frame.id}: the percept is a {type(percept).__name__}, not a "
            "mapping of sensor names; pass sensors=function(frame) -> mapping")
    return percept


def _command_update(frame: Frame, output: Mapping[str, Any]) -> None:
    command = frame.command
    if not isinstance(command, MutableMapping):
        raise ReactiveError(
            f"ReactiveAction at frame {frame.id}: the command is a {type(command).__name__}, not a "
            "dict; pass actuate=function(frame, actuators) that writes it")
    command.update(output)


class ReactiveAction(Action):
    """Runs a :class:`Stack` (or one :class:`Layer`) as an Action, one base frame a frame (R11).

    ``sensors(frame)`` turns the frame's percept into the bottom layer's sensors (default: the
    percept itself, if a mapping); ``actuate(frame, output)`` writes the bottom layer's output
    into the command (default: ``command.update(output)`` for a dict command).
    """

    def __init__(
        self,
        stack: Union[Stack, Layer],
        *,
        sensors: Callable[[Frame], Mapping[str, Any]] = _percept_sensors,
        actuate: Callable[[Frame, Mapping[str, Any]], None] = _command_update,
        name: Optional[str] = None,
    ) -> None:
        super().__init__(name)
        if isinstance(stack, Layer):
            stack = stack.stack if stack.stack is not None else Stack([stack], name=stack.name)
        if not isinstance(stack, Stack):
            raise ReactiveError(f"ReactiveAction({stack!r}): give a Stack or a Layer")
        if stack.host is not None and stack.host is not self:
            raise ReactiveError(f"ReactiveAction {self.name!r}: stack {stack.name!r} is already run by "
                                f"{stack.host.name!r}; build a second stack for a second host")
        if not callable(sensors) or not callable(actuate):
            raise ReactiveError(f"ReactiveAction {self.name!r}: sensors and actuate must be functions")
        stack.host = self
        self.stack = stack
        self._traced: dict[Behaviour, tuple[float, int]] = {}  # R12: open stretches' level, start
        self._acting: dict[Behaviour, tuple[str, Layer]] = {}  # R11: behaviours that ran an
        # action, in the stack's order, with their slot and layer
        self.sensors_of = sensors
        self.actuate = actuate

    def actionkit_children(self) -> list[Any]:
        """What :func:`actionkit.walk` looks into besides attributes: the behaviours."""
        return [b for layer in self.stack.layers for b in layer.behaviours]

    def engine_run(self, behaviour: Behaviour, action: Action) -> Optional[Done]:
        """``Behaviour.run``'s call: execute ``action`` in the behaviour's slot (R11)."""
        acting = self._acting.get(behaviour)
        if acting is None:
            layer = behaviour.layer
            assert layer is not None
            acting = (f"{layer.name}.{behaviour.name}", layer)
            known = {**self._acting, behaviour: acting}
            order = [b for layer in self.stack.layers for b in layer.behaviours]
            self._acting = {b: known[b] for b in order if b in known}
        return self.run_slot(acting[0], action)

    def beginAction(self) -> None:
        self.stack.reset()
        self._traced.clear()

    def decideNextAction(self) -> None:
        frame = self.frame
        stack = self.stack
        output = stack.step(self.sensors_of(frame))
        for b, (slot, layer) in self._acting.items():  # R11: keep active behaviours' actions running
            action = b.current_action
            if action is not None and b.final_activation > 0.0 and not stack.due(layer):
                self.run_slot(slot, action)
        self.actuate(frame, output)
        brain = self._brain
        if brain is not None and brain.tracing:
            self._trace(brain)

    def finishAction(self) -> None:
        brain = self._brain
        traced = self._traced
        if brain is not None and brain.tracing and traced:
            reason = self.finishReason.value if self.finishReason is not None else None
            path = self.path_names
            for layer in self.stack.layers:
                for b in layer.behaviours:
                    if b in traced:
                        _, since = traced[b]
                        brain.publish(TraceEvent(brain.frameID, "finish", (*path, b.name), layer.name,
                                                 self.lastFrameID - since + 1, reason, None))
        traced.clear()

    def _trace(self, brain: Any) -> None:
        """R12: begin, activation and finish events of the layers that stepped this frame."""
        stack = self.stack
        f = brain.frameID
        traced = self._traced
        path: Optional[tuple[str, ...]] = None
        for layer in stack.layers:
            if not stack.due(layer):
                continue
            for b in layer.behaviours:
                level = round(b.final_activation, 2)
                if level == 0.0 and b.final_activation > 0.0:
                    level = 0.01  # active, however little, is not 0 on the timeline
                old, since = traced.get(b, _UNTRACED)
                if level == old:
                    continue
                if path is None:
                    path = self.path_names
                where = (*path, b.name)
                if old == 0.0:
                    since = f
                    brain.publish(TraceEvent(f, "begin", where, layer.name, 0, None, None))
                if level == 0.0:
                    brain.publish(TraceEvent(f, "finish", where, layer.name, f - since, INHIBITED, None))
                    del traced[b]
                else:
                    brain.publish(TraceEvent(f, "activation", where, layer.name, f - since + 1,
                                             None, f"{level:.2f}"))
                    traced[b] = (level, since)
