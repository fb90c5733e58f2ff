"""examples/grab_and_kick.py: a pipeline of skills on field2d that writes a trace."""

import importlib.util
from pathlib import Path

from sim.trace import read_trace

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "grab_and_kick.py"


def test_grab_and_kick_runs_the_pipeline_and_writes_a_trace(tmp_path, capsys):
    spec = importlib.util.spec_from_file_location("grab_and_kick", EXAMPLE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    trace, page = tmp_path / "gk.jsonl", tmp_path / "gk.html"
    assert module.main(["--trace", str(trace), "--replay", str(page)]) == 0
    out = capsys.readouterr().out
    assert "RunToGrabBall" in out and "TurnKick" in out and "GrabBall" in out
    frames = read_trace(trace).frames
    stages = {run[2].split(">")[-1] for fr in frames for run in fr.get("runs", ())}
    assert {"RunToGrabBall", "GrabBall", "TurnKick"} <= stages
    assert page.stat().st_size > 10_000
