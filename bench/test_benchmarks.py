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
