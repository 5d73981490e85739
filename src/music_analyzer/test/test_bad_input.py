"""Bad input gets one clear error naming the file and the problem; never a library traceback."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import soundfile as sf

from music_analyzer.analysis import analyze
from music_analyzer.errors import AnalysisError


def expect(path: Path, message: str) -> None:
    with pytest.raises(AnalysisError) as error:
        analyze(path)
    assert str(path) in str(error.value)
    assert message in str(error.value)


def test_missing_path(tmp_path: Path) -> None:
    expect(tmp_path / "nope.wav", "no such file")


def test_text_file_named_wav(tmp_path: Path) -> None:
    path = tmp_path / "notes.wav"
    path.write_text("these are not samples\n" * 50)
    expect(path, "not a decodable audio file")


def test_empty_file(tmp_path: Path) -> None:
    path = tmp_path / "empty.ogg"
    path.write_bytes(b"")
    expect(path, "the file is empty")


def test_truncated_file(tmp_path: Path, default_song: Path) -> None:
    path = tmp_path / "truncated.ogg"
    path.write_bytes(default_song.read_bytes()[:3000])
    with pytest.raises(AnalysisError) as error:
        analyze(path)
    assert str(path) in str(error.value)


def test_pure_silence(tmp_path: Path) -> None:
    path = tmp_path / "silence.wav"
    sf.write(path, np.zeros(22050 * 20, dtype=np.float32), 22050)
    expect(path, "silent")


def test_white_noise(tmp_path: Path) -> None:
    path = tmp_path / "noise.wav"
    sf.write(path, np.random.default_rng(0).uniform(-0.5, 0.5, 22050 * 30).astype(np.float32), 22050)
    expect(path, "no steady beat")


def test_five_second_clip(tmp_path: Path, song_audio: tuple[np.ndarray, int]) -> None:
    audio, sr = song_audio
    path = tmp_path / "short.wav"
    sf.write(path, audio[: 5 * sr], sr)
    expect(path, "fewer than the 16 one segment needs")


def test_bad_parameters(default_song: Path) -> None:
    with pytest.raises(AnalysisError, match="n_clusters must be >= 0"):
        analyze(default_song, n_clusters=-1)
    with pytest.raises(AnalysisError, match="beats_per_segment must be >= 4"):
        analyze(default_song, beats_per_segment=2)


def test_a_one_hour_file_finishes_in_bounded_memory(tmp_path: Path) -> None:
    """The bundled song looped to an hour: analysed, in a fresh process, under 1.5 GB at peak
    (the decoded signal alone is 0.32 GB; a whole-song spectrogram would be several)."""
    import resource
    import subprocess
    import sys

    import soundfile as sf

    song = Path(__file__).resolve().parents[2] / "dance" / "dance" / "songs" / "default.ogg"
    audio, sr = sf.read(song, dtype="float32")
    hour = tmp_path / "hour.wav"
    sf.write(hour, np.tile(audio, int(np.ceil(3600 * sr / audio.size)))[: 3600 * sr], sr, subtype="PCM_16")
    del audio
    script = ("import sys; from music_analyzer.analysis import analyze; a = analyze(sys.argv[1]); "
              "print(len(a.segments), a.labels, round(a.duration))")
    result = subprocess.run([sys.executable, "-c", script, str(hour)], capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr[-2000:]
    segments, labels, duration = result.stdout.split()
    assert int(duration) == 3600 and int(segments) > 300, "sixteen-beat segments of 112 BPM over the hour"
    assert len(labels) == int(segments) and len(set(labels)) >= 3, labels
    peak_mb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
    assert peak_mb < 1500, f"peak memory {peak_mb:.0f} MB"
