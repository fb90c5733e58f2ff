"""The MuJoCo skill rates over more seeds than the suite runs: ``python -m tests.sim.mujoco.more_trials``.

The same trials as ``test_skills.py`` (seeds 0..N-1), printed with their Wilson 95 %
intervals: ``--chase 600 --grab 200`` gives the figures quoted in that file and the README.
``--walk learned`` runs them on ``LEARNED_WALK`` (simulator ``mujoco-learned``) instead of
the hand-set walk: the comparison that decides which walk is the default (issue 15).
"""

from __future__ import annotations

import argparse

from sim.mujoco import DEFAULT_WALK, LEARNED_WALK
from sim.runner import load_player

from ...rates import wilson
from .test_skills import _chase, _grab, _turn_kick

WALKS = {"hand-set": ("mujoco", DEFAULT_WALK), "learned": ("mujoco-learned", LEARNED_WALK)}


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--chase", type=int, default=600, help="ball-chaser trials (seeds 0..N-1)")
    parser.add_argument("--grab", type=int, default=200, help="RunToGrabBall trials (seeds 0..N-1)")
    parser.add_argument("--kick", type=int, default=0, help="TurnKick trials (seeds 0..N-1)")
    parser.add_argument("--walk", choices=sorted(WALKS), default="hand-set",
                        help="the walk (default hand-set)")
    args = parser.parse_args(argv)
    player = load_player("players.ball_chaser")
    sim, walk = WALKS[args.walk]

    def kicked(seed: int) -> bool:
        result = _turn_kick(seed, walk)[1]
        return result is not None and result[0] >= 0.3 and result[1] <= 45.0

    print(f"walk: {args.walk}")
    trials_of = (("ball chaser reaches the ball", args.chase, lambda s: _chase(player, s, sim) is not None),
                 ("RunToGrabBall holds the ball", args.grab, lambda s: _grab(s, walk)[0]),
                 ("TurnKick sends the ball toward the target", args.kick, kicked))
    for name, trials, trial in trials_of:
        if trials > 0:
            k = sum(trial(seed) for seed in range(trials))
            low, high = wilson(k, trials)
            print(f"{name}: {k}/{trials} = {100 * k / trials:.1f} % "
                  f"(95 % interval {100 * low:.1f}-{100 * high:.1f} %)")


if __name__ == "__main__":
    main()
