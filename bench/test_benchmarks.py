"""The benchmarks run and print JSON (quick mode), so they cannot rot. Figures are not asserted."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

BENCH = Path(__file__).resolve().parent


@pytest.mark.parametrize("script", ["bench_analysis.py", "bench_planner.py", "bench_mujoco.py", "bench_bus.py", "bench_clip_check.py",
                                    "bench_live.py"])
def test_benchmark_prints_json(script: str) -> None:
    result = subprocess.run([sys.executable, str(BENCH / script), "--quick"], capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout.strip().splitlines()[-1])
    assert data["benchmark"] and data["machine"]["cpus"]


@pytest.mark.parametrize("script", ["eval_beats.py", "eval_live.py"])
def test_an_evaluation_names_a_peer_it_does_not_know(script: str) -> None:
    result = subprocess.run([sys.executable, str(BENCH / script), "--peers", "madmom,beat-this"], capture_output=True,
                            text=True, timeout=120)
    assert result.returncode == 2 and "--peers: unknown beat-this; known: " in result.stderr, result.stderr
    assert "Traceback" not in result.stderr


@pytest.mark.parametrize("script", ["eval_beats.py", "eval_live.py"])
def test_an_evaluation_without_a_corpus_says_how_to_build_one(script: str, tmp_path: Path) -> None:
    result = subprocess.run([sys.executable, str(BENCH / script), "--corpus", str(tmp_path), "--peers", ""],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 2 and f"--corpus: {tmp_path}/manifest.json: no corpus here" in result.stderr, result.stderr
    assert "music_analyzer.corpus build" in result.stderr and "Traceback" not in result.stderr


def test_the_live_evaluation_scores_bar_lines_and_meter_after_lock_in() -> None:
    sys.path.insert(0, str(BENCH))
    import numpy as np
    from eval_live import Tracked, scored

    from music_analyzer.corpus.truth import Truth

    beats = np.arange(0.0, 30.0, 0.5)
    truth = Truth(beats, beats[::4], beats_per_bar=4)
    late = beats[beats >= 6.0]  # locks in at 6 s; what came before lock-in does not count
    right = scored(Tracked(late, late[::4], np.full(late.size, 4)), truth)
    assert right["lock_in_s"] == 6.0 and right["f_after_lock"] == 1.0
    assert right["downbeat_f_after_lock"] == 1.0 and right["meter"] == 1.0
    half_bar_off = scored(Tracked(late, late[2::4], np.full(late.size, 2)), truth)
    assert half_bar_off["f_after_lock"] == 1.0 and half_bar_off["downbeat_f_after_lock"] == 0.0 and half_bar_off["meter"] == 0.0
    beats_only = scored(Tracked(late), truth)
    assert beats_only["downbeat_f_after_lock"] is None and beats_only["meter"] is None
