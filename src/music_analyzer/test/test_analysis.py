from __future__ import annotations

import json
from pathlib import Path

import mir_eval
import numpy as np
import pytest
import soundfile as sf

from music_analyzer.analysis import MusicAnalysis, analyze
from music_analyzer.features import FEATURE_NAMES
from music_analyzer.structure import SegmentClusterer


def test_default_song_beats_downbeats_and_structure(default_analysis: MusicAnalysis, default_truth: dict) -> None:
    a = default_analysis
    assert a.tempo_bpm == pytest.approx(default_truth["tempo_bpm"], rel=0.02)
    assert a.beats_per_bar == 4
    assert mir_eval.beat.f_measure(np.array(default_truth["beats"]), np.array(a.beats)) > 0.95
    offsets = np.array(a.beats[: len(default_truth["beats"])]) - np.array(default_truth["beats"][: len(a.beats)])
    assert abs(float(np.median(offsets))) < 0.015, "beats are not late: the onset lag is compensated"
    assert mir_eval.beat.f_measure(np.array(default_truth["downbeats"]), np.array(a.downbeats)) > 0.95
    assert a.labels == default_truth["labels"]
    starts = np.array([s.start for s in a.segments])
    assert np.all(np.min(np.abs(starts[:, None] - np.array(default_truth["downbeats"])[None, :]), axis=1) < 0.07)


def test_segments_carry_thirty_features_and_intensity_follows_the_chorus(default_analysis: MusicAnalysis) -> None:
    a = default_analysis
    assert a.feature_names == list(FEATURE_NAMES) and len(FEATURE_NAMES) == 30
    assert all(len(s.features) == 30 and np.all(np.isfinite(s.features)) for s in a.segments)
    assert all(len(s.beats) == 16 for s in a.segments)
    chorus = [s.intensity for s in a.segments if s.label == "B"]
    others = [s.intensity for s in a.segments if s.label != "B"]
    assert min(chorus) > max(others)
    assert np.array(a.centroids).shape == (a.n_clusters, 30)


def test_analysis_json_round_trips(default_analysis: MusicAnalysis, tmp_path: Path) -> None:
    path = tmp_path / "a.json"
    default_analysis.to_json(path)
    data = json.loads(path.read_text())
    assert {"audio", "duration", "tempo_bpm", "beats", "downbeats", "beats_per_bar", "labels", "n_clusters",
            "feature_names", "centroids", "segments"} <= set(data)
    assert set(data["segments"][0]) == {"index", "start", "end", "beats", "label", "cluster", "features", "intensity"}
    assert MusicAnalysis.from_json(path) == default_analysis


def test_user_chosen_cluster_count(default_song: Path) -> None:
    assert analyze(default_song, n_clusters=2).n_clusters == 2


def test_letters_follow_first_appearance_and_are_deterministic() -> None:
    rng = np.random.default_rng(0)
    centres = rng.normal(size=(3, 30)) * 5
    order = [2, 2, 0, 1, 0, 2, 1]
    features = np.array([centres[c] + rng.normal(size=30) * 0.1 for c in order])
    first = SegmentClusterer(3).fit_predict(features)
    assert first.labels == "AABCBAC"
    assert SegmentClusterer(3).fit_predict(features).labels == first.labels
    assert SegmentClusterer(0).fit_predict(features).labels == "AABCBAC"


@pytest.mark.parametrize("fmt,subtype,rate,channels", [("WAV", "PCM_16", 44100, 2), ("FLAC", "PCM_24", 48000, 1), ("MP3", None, 44100, 2)])
def test_formats_rates_and_channels_decode_to_the_same_beats(song_audio: tuple[np.ndarray, int], default_analysis: MusicAnalysis,
                                                             tmp_path: Path, fmt: str, subtype: str | None, rate: int, channels: int) -> None:
    import soxr

    audio, sr = song_audio
    resampled = soxr.resample(audio, sr, rate)
    data = np.column_stack([resampled] * channels) if channels == 2 else resampled
    path = tmp_path / f"song.{fmt.lower()}"
    sf.write(path, data, rate, format=fmt, subtype=subtype)
    other = analyze(path)
    assert other.labels == default_analysis.labels
    assert mir_eval.beat.f_measure(np.array(default_analysis.beats), np.array(other.beats)) > 0.95
