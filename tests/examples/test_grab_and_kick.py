"""examples/grab_and_kick.py: a pipeline of skills on field2d that writes a trace."""

from sim.trace import read_trace

from . import load_example


def test_grab_and_kick_runs_the_pipeline_and_writes_a_trace(tmp_path, capsys):
    module = load_example("grab_and_kick")
    trace, page = tmp_path / "gk.jsonl", tmp_path / "gk.html"
    assert module.main(["--trace", str(trace), "--replay", str(page)]) == 0
    out = capsys.readouterr().out
    assert "RunToGrabBall" in out and "TurnKick" in out and "GrabBall" in out
    frames = read_trace(trace).frames
    stages = {run[2].split(">")[-1] for fr in frames for run in fr.get("runs", ())}
    assert {"RunToGrabBall", "GrabBall", "TurnKick"} <= stages
    assert page.stat().st_size > 10_000
