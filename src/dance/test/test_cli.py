from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from dance.cli import main

SONG = Path(__file__).resolve().parents[1] / "dance" / "songs" / "default.ogg"


def run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "dance.cli", *args], capture_output=True, text=True, timeout=300)


def test_help_lists_the_subcommands(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as exit_code:
        main(["--help"])
    assert exit_code.value.code == 0
    out = capsys.readouterr().out
    assert all(c in out for c in ("analyze", "clips", "plan", "perform", "demo"))


def test_bad_song_is_one_clear_line_and_exit_code_one(tmp_path: Path) -> None:
    text = tmp_path / "song.wav"
    text.write_text("not audio")
    for path in (str(tmp_path / "missing.mp3"), str(text)):
        result = run("analyze", path)
        assert result.returncode == 1
        assert "Traceback" not in result.stderr
        assert result.stderr.startswith("dance analyze: error: ") and path in result.stderr


def test_bad_weights_and_robot_are_reported() -> None:
    result = run("plan", str(SONG), "--weights", "beat=-1")
    assert result.returncode == 1 and "weights must be finite and >= 0" in result.stderr
    result = run("plan", str(SONG), "--robot", "no_such_robot")
    assert result.returncode == 1 and "known robots" in result.stderr


def test_analyze_and_plan_write_their_json_contracts(tmp_path: Path) -> None:
    analysis, plan = tmp_path / "a.json", tmp_path / "p.json"
    result = run("analyze", str(SONG), "--json", str(analysis), "--plot", str(tmp_path / "a.png"))
    assert result.returncode == 0, result.stderr
    assert "ABACABB" in result.stdout and (tmp_path / "a.png").stat().st_size > 10_000
    result = run("plan", "--analysis", str(analysis), "--json", str(plan), "--plot", str(tmp_path / "p.png"))
    assert result.returncode == 0, result.stderr
    data = json.loads(plan.read_text())
    assert {"solver", "score", "weights", "criteria", "segments", "trajectory"} <= set(data)
    assert set(data["criteria"]) == {"beat", "repetition", "intensity", "transition", "connectivity"}
    assert data["score"] == pytest.approx(sum(data["weights"][c] * v for c, v in data["criteria"].items()))
    assert {"index", "label", "start", "end", "clip", "warp", "scores"} <= set(data["segments"][0])
    assert data["trajectory"]["rate_hz"] == 100.0 and len(data["trajectory"]["joint_names"]) == 20


def test_perform_in_sim_writes_the_report(tmp_path: Path) -> None:
    report = tmp_path / "r.json"
    result = run("perform", str(SONG), "--report", str(report))
    assert result.returncode == 0, result.stderr
    data = json.loads(report.read_text())
    assert data["backend"] == "mujoco" and data["fell"] is False
    assert data["limit_violations"] == 0 and data["peak_speed_ratio"] <= 0.7 + 1e-9
    assert data["bas"] > 0.3
    assert set(data["plan"]["criteria"]) == {"beat", "repetition", "intensity", "transition", "connectivity"}


def test_clips_lists_each_clips_predicted_alignment_beside_its_beats_on_beat(tmp_path: Path) -> None:
    """A clip that holds each pose for a whole beat has its motion arrive on the beats (every motion
    beat on a beat) while the bas's speed minima fall mid-hold, between them (the planner's
    alignment); a clip swinging between the same poses, turning on every beat, has both there."""
    swing = {"l_shoulder_pitch": 1.0, "r_shoulder_pitch": 1.0}
    for name, every in (("held", 2), ("swung", 1)):
        keyframes = [{"beat": b, "pose": swing if (b // every) % 2 else {}} for b in range(9)]
        clip = {"name": name, "beats": 8, "tempo_bpm": 90, "keyframes": keyframes}
        (tmp_path / f"{name}.yaml").write_text(json.dumps(clip))
    out = tmp_path / "clips.json"
    result = run("clips", "--clips", str(tmp_path), "--json", str(out))
    assert result.returncode == 0, result.stderr
    rows = {r["clip"]: r for r in json.loads(out.read_text())["clips"]}
    assert rows["held"]["beat_agreement"] == 1.0 and rows["held"]["predicted_alignment"] < 0.1
    assert rows["swung"]["beat_agreement"] == 1.0 and rows["swung"]["predicted_alignment"] > 0.8
    line = next(x for x in result.stdout.splitlines() if x.startswith("held "))
    assert line.split()[-2:] == ["100%", f"{rows['held']['predicted_alignment']:.2f}"]
