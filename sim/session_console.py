"""The session's screen and keyboard: a rich live view and one command per typed line.

Typed commands (the same as the channel's, with robot numbers or ``all``)::

    pause LEVEL [ROBOT]    legs | pause | nodna | stop      resume [ROBOT]
    hold | go | step N     reload | status | quit
    eval ROBOT EXPR        exec ROBOT CODE      (the keyboard is trusted: no token)
"""

from __future__ import annotations

import sys
import threading
import time
from typing import Any

from rich.console import Console, Group
from rich.live import Live
from rich.table import Table
from rich.text import Text

__all__ = ["parse_line", "run_console"]


def parse_line(line: str, token: str) -> dict[str, Any]:
    """A typed line as a channel message."""
    words = line.strip().split(maxsplit=2)
    if not words:
        return {"cmd": "status"}
    cmd = words[0]
    if cmd == "pause":
        return {"cmd": "pause", "level": words[1] if len(words) > 1 else "pause",
                "robot": words[2] if len(words) > 2 else "all"}
    if cmd == "resume":
        return {"cmd": "resume", "robot": words[1] if len(words) > 1 else "all"}
    if cmd == "step":
        return {"cmd": "step", "frames": int(words[1]) if len(words) > 1 else 1}
    if cmd in ("eval", "exec") and len(words) == 3:
        key = "expr" if cmd == "eval" else "code"
        return {"cmd": cmd, "robot": words[1], key: words[2], "token": token}
    return {"cmd": cmd}


def _view(session: Any, notes: list[str]) -> Group:
    status = session.status()
    table = Table(title=f"frame {status['frame']}  {status['frame_rate']:.0f} fps"
                        + ("  [held]" if status["held"] else ""), expand=True)
    for column in ("robot", "role", "level", "faults", "active path"):
        table.add_column(column)
    for r in status["robots"]:
        table.add_row(f"{r['number']} {r['name']}", r["role"] or "-", r["level"] or "-",
                      str(r["faults"]), r["path"])
    lines = [f"ball {status['ball']}", f"last reload: {status['last_reload'] or '-'}"]
    lines += status["faults"][-3:]
    lines += notes[-4:]
    return Group(table, Text("\n".join(lines)))


def run_console(session: Any, console: Console, interactive: bool = True) -> None:
    """Play the session; with ``interactive``, show it live and read typed commands."""
    if not interactive:
        session.run()
        return
    notes: list[str] = []

    def read_keys() -> None:
        for line in sys.stdin:
            reply = session.submit(parse_line(line, session.token))
            notes.append(f"> {line.strip()}: {reply}")
            if line.strip() == "quit":
                return

    threading.Thread(target=read_keys, daemon=True).start()
    loop = threading.Thread(target=session.run, daemon=True)
    loop.start()
    with Live(_view(session, notes), console=console, refresh_per_second=4) as live:
        while loop.is_alive():
            time.sleep(0.25)
            live.update(_view(session, notes))
