"""dance experiment on the bundled song: our plan against the paper's baselines, danced in MuJoCo."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from dance.experiment import METHODS, repeated_motion

SONG = Path(__file__).resolve().parents[1] / "dance" / "songs" / "default.ogg"


def test_the_experiment_writes_its_table_and_ours_beats_every_baseline(tmp_path: Path) -> None:
    result = subprocess.run([sys.executable, "-m", "dance.cli", "experiment", str(SONG), "--out", str(tmp_path)],
                            capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr
    data = json.loads((tmp_path / "experiment.json").read_text())
    summary = data["summary"]
    assert list(summary) == list(METHODS)
    for baseline in ("beat-intensity", "random", "lowest"):
        assert summary["ours"]["score"] > summary[baseline]["score"], baseline
        assert summary[baseline]["ours_above"] == 1.0
    assert summary["ours"]["repeated_motion"] >= summary["random"]["repeated_motion"]
    assert all(summary[m]["fell"] == 0.0 and summary[m]["limit_violations"] == 0.0 for m in METHODS)
    assert (tmp_path / "experiment.png").stat().st_size > 10_000
    assert "| ours |" in (tmp_path / "experiment.md").read_text()


def test_repeated_motion_counts_same_label_pairs_with_the_same_clip() -> None:
    from types import SimpleNamespace

    def plan(*pairs: tuple[str, str]) -> SimpleNamespace:
        return SimpleNamespace(segments=[SimpleNamespace(label=label, clip=clip) for label, clip in pairs])

    assert repeated_motion(plan(("A", "x"), ("B", "y"), ("A", "x"), ("A", "z"))) == 1 / 3  # type: ignore[arg-type]
    assert repeated_motion(plan(("A", "x"), ("B", "y"))) == 1.0  # type: ignore[arg-type]
