"""The ``actionkit`` command line: ``actionkit run PLAYER ...`` plays players on field2d."""

from __future__ import annotations

import argparse
import sys
from typing import Optional

from rich.console import Console
from rich.progress import Progress
from rich.table import Table

from .radio import RadioConfig
from .runner import PlayerError, build_world, load_player, play

__all__ = ["main"]

LONG_RUN = 60.0  # s of game time from which a progress bar is shown


def _run(args: argparse.Namespace, console: Console) -> int:
    try:
        team = load_player(args.player)
        opponents = load_player(args.opponents) if args.opponents else None
    except PlayerError as exc:
        console.print(f"[red]error:[/] {exc}")
        return 2
    for player in filter(None, (team, opponents)):
        console.print(f"[bold]{player.name}[/]: ", end="")
        console.print(player.doc or "(no docstring)", markup=False, highlight=False, soft_wrap=True)
    radio = RadioConfig(delay=args.radio_delay, loss=args.radio_loss)
    world = build_world(team, args.robots, opponents, args.opponent_robots if opponents else 0,
                        seed=args.seed, radio=radio)
    names = {n: c.name for n, c in world.controllers.items()}
    if args.seconds >= LONG_RUN and console.is_terminal:
        with Progress(console=console, transient=True) as bar:
            task = bar.add_task("playing", total=int(args.seconds * 30))
            result = play(world, args.seconds, trace=args.trace, players=names,
                          progress=lambda i, n: bar.update(task, completed=i))
    else:
        result = play(world, args.seconds, trace=args.trace, players=names)
    table = Table(title=f"field2d, seed {args.seed}: {result.seconds:.0f} s in "
                        f"{result.wall_time:.2f} s ({result.realtime_factor:.0f}x real time)")
    for column in ("robot", "team", "walked (m)"):
        table.add_column(column)
    table.add_column("active path at the end", overflow="fold")
    for r in result.robots:
        table.add_row(r["name"], str(r["team"]), f"{r['walked_m']:.1f}", r["path"])
    console.print(table)
    console.print(f"score {result.score[0]} : {result.score[1]}, events: {len(result.events)}")
    for frame, event in result.events[:10]:
        console.print(f"  frame {frame}: {event}")
    if args.trace:
        console.print(f"trace written to {args.trace}")
    return 0


def main(argv: Optional[list[str]] = None) -> int:
    parser = argparse.ArgumentParser(prog="actionkit", description="actionkit: robot behaviours as actions")
    sub = parser.add_subparsers(dest="command", required=True)
    run = sub.add_parser("run", help="play robots driven by a player module on field2d")
    run.add_argument("player", help="player module: a path (players/ball_chaser.py) or a dotted name")
    run.add_argument("--robots", type=int, default=1, help="robots of this player (default 1)")
    run.add_argument("--opponents", help="player module for the other team")
    run.add_argument("--opponent-robots", type=int, default=1, help="robots of the other team")
    run.add_argument("--seconds", type=float, default=30.0, help="game time to play (default 30)")
    run.add_argument("--seed", type=int, default=0, help="seed: the same seed gives the same run")
    run.add_argument("--trace", help="write a JSON Lines trace of the run to this file")
    run.add_argument("--radio-delay", type=int, default=2, help="radio delay in frames")
    run.add_argument("--radio-loss", type=float, default=0.05, help="radio loss probability")
    args = parser.parse_args(argv)
    console = Console()
    if args.robots < 1 or args.opponent_robots < 0 or args.seconds <= 0:
        parser.error("--robots must be >= 1, --opponent-robots >= 0 and --seconds > 0")
    try:
        RadioConfig(delay=args.radio_delay, loss=args.radio_loss)
    except ValueError as exc:
        parser.error(str(exc))
    return _run(args, console)


if __name__ == "__main__":
    sys.exit(main())
