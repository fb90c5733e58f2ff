"""Our keepers on the 3 v 2 field: passes reach a keeper, the holder does not sit on the ball."""

import math

from sim.runner import build_world, load_player, play

from ...rates import check_rate


def _passes(seed, seconds=90.0, player="players.keepaway"):
    """(passes, caught by a keeper, referee releases) over one run of ``player``'s keepers."""
    keepers, takers = load_player(player), load_player("players.takers")
    world = build_world(keepers, 0, takers, 0, seed=seed, task="keepaway-3v2")
    state = {"pass": False, "passes": 0, "caught": 0, "released": 0, "held": set()}

    def observe(w):
        for r in w.robots:
            if r.team != 0:
                continue
            if r.hold_joint is not None and r.number not in state["held"] and state["pass"]:
                state["caught"] += 1
                state["pass"] = False
            if r.hold_joint is not None:
                state["held"].add(r.number)
            else:
                state["held"].discard(r.number)
            if r.kicked is not None and r.kicked[0] == "tap":
                state["passes"] += 1
                state["pass"] = True
        if any(e.startswith("episode end") for e in w.events):
            state["pass"] = False
        state["released"] += sum("released" in e for e in w.events)

    world.observers.append(observe)
    play(world, seconds)
    return state["passes"], state["caught"], state["released"]


def test_most_passes_are_caught_by_a_keeper_and_few_holds_reach_the_limit():
    passes = caught = released = 0
    for seed in (0, 1):
        p, c, r = _passes(seed)
        passes, caught, released = passes + p, caught + c, released + r
    # 56/62 = 90.3 % caught (95 % interval 80.5-95.5 %); threshold 70 %
    assert passes >= 20
    check_rate("3v2, 2 seeds x 90 s: passes caught by a keeper", caught, passes, 0.70,
               f"{released} balls taken at the 3 s hold limit")
    # The 3 s hold limit was the keepers' biggest loss (0.4 releases per pass in session 2);
    # since the hold counter runs on during passes and the supporters spread out, 2 in 947
    # passes (10 seeds x 300 s). Bound it well above that.
    assert released <= passes / 10


def test_after_each_episode_reset_the_first_keeper_is_attacker_within_a_second():
    # The first keeper starts 0.45 m from the ball; whoever held the token when the
    # episode ended hands it over (radio delay 0.2 s), so the ball is not left waiting.
    keepers, takers = load_player("players.keepaway"), load_player("players.takers")
    world = build_world(keepers, 0, takers, 0, seed=3, task="keepaway-3v2")
    resets, late, since = 0, 0, None

    def observe(w):
        nonlocal resets, late, since
        if any(e.startswith("episode end") for e in w.events):
            resets, since = resets + 1, 0
        elif since is not None:
            since += 1
            first = w.controllers[1].brain.root
            if first.role == "attacker" or w.holder() is not None:
                since = None
            elif since > 30:
                late, since = late + 1, None

    world.observers.append(observe)
    play(world, 120.0)
    print(f"3v2 seed 3, 120 s: {resets} resets, first keeper attacker within 1 s after {resets - late}")
    assert resets >= 4 and late == 0


def test_top_speed_is_the_walk_limit_along_the_direction():
    from skills.contract import RobotLimits
    from skills.keepaway.common import top_speed
    limits = RobotLimits()
    assert top_speed(1.0, 0.0, limits) == limits.max_forward
    assert top_speed(-1.0, 0.0, limits) == limits.max_backward
    assert top_speed(0.0, -1.0, limits) == limits.max_left
    s = top_speed(math.sqrt(0.5), math.sqrt(0.5), limits)  # diagonal: the sideways limit binds
    assert abs(s * math.sqrt(0.5) - limits.max_left) < 1e-12 and s * math.sqrt(0.5) <= limits.max_forward


def _dribbles(seed, seconds=300.0):
    """2 v 1: (dribbles, of them taken back by the dribbler before anyone else had it, taps)."""
    keepers, takers = load_player("players.keepaway"), load_player("players.takers")
    world = build_world(keepers, 0, takers, 0, seed=seed, task="keepaway-2v1")
    roots = {n: c.brain.root for n, c in world.controllers.items() if world.robot(n).team == 0}
    state = {"open": None, "left": False, "dribbles": 0, "back": 0, "mate": 0, "taps": 0}

    def observe(w):
        for r in w.robots:
            if r.team == 0 and r.kicked is not None and r.kicked[0] == "tap":
                state["taps"] += 1
        for number, root in roots.items():
            dribble = root.attacker.smart.dribble
            if dribble.inRun and dribble.fired and dribble.counter == dribble.fired_at:
                state["dribbles"] += 1  # this frame the dribble's tap was triggered
                state["open"], state["left"] = number, False
        if state["open"] is None:
            return
        holder = w.holder()
        if holder is None:
            state["left"] = True  # the tapped ball is loose
        elif state["left"] or holder.number != state["open"]:
            state["back"] += holder.number == state["open"]
            state["mate"] += holder.team == 0 and holder.number != state["open"]
            state["open"] = None
        if any("episode end" in e for e in w.events):
            state["open"] = None

    world.observers.append(observe)
    play(world, seconds)
    return state["dribbles"], state["back"], state["mate"], state["taps"]


def test_2v1_holders_dribble_and_take_the_ball_back_themselves():
    # A holder with one teammate and no lane open taps the ball a short way ahead and traps
    # it again: a new grab under the referee's 3 s per grab (skills.keepaway.pass_choice).
    dribbles = back = mate = taps = 0
    for seed in (0, 1):
        d, b, m, t = _dribbles(seed)
        dribbles, back, mate, taps = dribbles + d, back + b, mate + m, taps + t
    # measured (2026-12-21): 33 dribbles beside 137 passes; 16/33 = 48.5 % held next by a keeper,
    # all by the dribbler (95 % interval 32.5-64.8 %); the rest end the episode. Threshold 25 %.
    assert dribbles >= 15 and taps > 2 * dribbles  # it passes more than it dribbles
    check_rate("2v1, 2 seeds x 300 s: dribbled balls a keeper holds next", back + mate, dribbles, 0.25,
               f"{back} by the dribbler, {mate} by its teammate; {taps - dribbles} passes beside")
