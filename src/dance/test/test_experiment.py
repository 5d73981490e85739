"""dance experiment on the bundled song: our plan against the paper's baselines, danced in MuJoCo."""

from __future__ import annotations

import json
import subprocess
import sys
from dataclasses import asdict
from pathlib import Path

import numpy as np

from dance.experiment import METHODS, corpus_songs, repeated_motion
from music_analyzer.corpus.build import Item
from music_analyzer.corpus.truth import Truth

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


def test_the_corpus_songs_danced_take_each_source_in_turn_of_one_sample_and_no_sound_without_a_beat(tmp_path: Path) -> None:
    (tmp_path / "heldout").mkdir()
    entries = []
    for source, n in (("blupi", 3), ("folk", 1), ("mma", 3), ("nobeat", 2)):
        for k in range(n):
            name = f"{source}-{k}"
            beats = np.arange(0.0, 10.0, 0.5) if source != "nobeat" else np.zeros(0)
            truth = Truth(beats=beats, downbeats=beats[::4], beats_per_bar=4 if beats.size else 0)
            (tmp_path / "heldout" / f"{name}.json").write_text(json.dumps(truth.to_dict()))
            entries.append(asdict(Item(id=name, source=source, origin=name, part="heldout", seed=k, synth="fluidr3",
                                       effect="clean", audio=f"heldout/{name}.wav", truth=f"heldout/{name}.json")))
    (tmp_path / "heldout2").mkdir()
    beats = np.arange(0.0, 10.0, 0.5)
    (tmp_path / "heldout2" / "mma-9.json").write_text(json.dumps(Truth(beats=beats, downbeats=beats[::4], beats_per_bar=4).to_dict()))
    entries.append(asdict(Item(id="mma-9", source="mma", origin="mma-9", part="heldout2", seed=9, synth="fluidr3",
                               effect="clean", audio="heldout2/mma-9.wav", truth="heldout2/mma-9.json")))
    (tmp_path / "manifest.json").write_text(json.dumps(entries))
    chosen = [p.stem for p in corpus_songs(tmp_path, 6)]
    assert chosen == ["mma-0", "folk-0", "blupi-0", "mma-1", "blupi-1", "mma-2"]
    assert len(corpus_songs(tmp_path, 20)) == 7, "every song with a beat, none without"
    assert [p.stem for p in corpus_songs(tmp_path, 20, "heldout2")] == ["mma-9"], "the held-out sample asked for, alone"
