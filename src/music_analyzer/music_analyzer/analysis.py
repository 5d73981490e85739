"""The whole analysis of one song, and its JSON contract (``dance analyze --json``)."""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from music_analyzer.audio import ANALYSIS_SR, load_audio
from music_analyzer.beat_network import Ensemble
from music_analyzer.beats import track_beats
from music_analyzer.errors import AnalysisError
from music_analyzer.features import FEATURE_NAMES, WINDOW, frame_features, segment_features, segment_intensity
from music_analyzer.segments import cut_segments
from music_analyzer.structure import SegmentClusterer

HOP_LENGTH = WINDOW
# a sound has no beat when the beats found are both unsteady and weakly heard: on the development
# corpus all 80 of its no-beat sounds (speech, applause, noise) get no beats or are under both
# floors (a beat strength under 0.04); of the 7 of its 1307 songs under MIN_STEADINESS (melodies
# with a dotted or wandering pulse) two reels are under both (0.10 and 0.14). A floor of 0.08
# dances them, and a held-out speech sound besides
MIN_STEADINESS = 0.1  # beats.steadiness of the beats found
MIN_BEAT_STRENGTH = 0.15  # BeatTrack.beat_strength: the median beat probability at the beats found


@dataclass
class Segment:
    index: int
    start: float
    end: float
    beats: list[float]
    label: str
    cluster: int
    features: list[float]
    intensity: float

    @property
    def tempo_bpm(self) -> float:
        periods = np.diff(self.beats)
        return float(60.0 / np.median(periods)) if periods.size else 0.0


@dataclass
class MusicAnalysis:
    audio: str
    duration: float
    tempo_bpm: float
    beats: list[float]
    downbeats: list[float]
    beats_per_bar: int
    labels: str
    n_clusters: int
    feature_names: list[str]
    centroids: list[list[float]]
    segments: list[Segment] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        out = {k: v for k, v in self.__dict__.items() if k != "segments"}
        out["segments"] = [dict(s.__dict__) for s in self.segments]
        return out

    def to_json(self, path: str | Path) -> None:
        Path(path).write_text(json.dumps(self.to_dict(), indent=1) + "\n")

    @classmethod
    def from_dict(cls, data: dict[str, Any], source: str = "analysis") -> MusicAnalysis:
        try:
            segments = [Segment(**s) for s in data["segments"]]
            fields = {k: data[k] for k in cls.__dataclass_fields__ if k != "segments"}
        except (KeyError, TypeError) as error:
            raise AnalysisError(f"{source}: not an analysis JSON (missing or bad field {error})") from None
        return cls(**fields, segments=segments)

    @classmethod
    def from_json(cls, path: str | Path) -> MusicAnalysis:
        try:
            data = json.loads(Path(path).read_text())
        except (OSError, json.JSONDecodeError) as error:
            raise AnalysisError(f"{path}: cannot read analysis JSON: {error}") from None
        return cls.from_dict(data, str(path))

    def summary(self) -> str:
        lines = [
            f"{self.audio}: {self.duration:.1f} s, {self.tempo_bpm:.1f} BPM, {self.beats_per_bar} beats per bar, "
            f"{len(self.beats)} beats, {len(self.segments)} segments, {self.n_clusters} clusters",
            f"structure: {self.labels}",
            f"{'seg':>4} {'label':>5} {'start':>8} {'end':>8} {'BPM':>7} {'intensity':>9}",
        ]
        for s in self.segments:
            lines.append(f"{s.index:>4} {s.label:>5} {s.start:>8.2f} {s.end:>8.2f} {s.tempo_bpm:>7.1f} {s.intensity:>9.2f}")
        return "\n".join(lines)


def analyze(
    path: str | Path,
    n_clusters: int = 0,
    beats_per_segment: int = 16,
    progress: Callable[[str], None] | None = None,
    beat_network: Ensemble | None = None,
    bar_network: Ensemble | None = None,
    wide_beat_network: Ensemble | None = None,
    bar_phase_network: Ensemble | None = None,
) -> MusicAnalysis:
    """Beats, segments, the 30 features, structure and intensity of the song at ``path``.

    Parameters
    ----------
    path : str or Path
        An audio file any installed decoder reads (WAV, FLAC, OGG, MP3, ...); it is decoded to
        mono at 22 050 Hz.
    n_clusters : int
        Sections the segments are clustered into; 0 chooses the count by silhouette.
    beats_per_segment : int
        Beats per segment (>= 4); segments start on bar lines where the bars allow.
    progress : callable, optional
        Called with the name of each stage as it starts.
    beat_network, bar_network, wide_beat_network, bar_phase_network : Ensemble, optional
        An evaluation's candidates: beat, bar or wide beat network members other than the
        shipped ones, and bar members for the bar phase alone (``beats.decode``);
        ``beats.activations`` says how a beat network alone is read.

    Returns
    -------
    MusicAnalysis
        Beat times (s), bar lines, meter, tempo (BPM), the segments with their features and
        labels, the structure string (such as ``ABACAB``) and each segment's intensity in [0, 1].

    Raises
    ------
    AnalysisError
        The file is missing or undecodable, ``n_clusters`` < 0 or ``beats_per_segment`` < 4, no
        steady beat is found (silence, noise, speech), or the song is shorter than one segment.
    """
    step = progress or (lambda _: None)
    if n_clusters < 0:
        raise AnalysisError(f"n_clusters must be >= 0 (0 chooses automatically), got {n_clusters}")
    if beats_per_segment < 4:
        raise AnalysisError(f"beats_per_segment must be >= 4, got {beats_per_segment}")
    step("decoding")
    y = load_audio(path, ANALYSIS_SR)
    sr = ANALYSIS_SR
    step("tracking beats")
    try:
        track = track_beats(y, sr, network=beat_network, bar_network=bar_network, wide_network=wide_beat_network,
                            bar_phase_network=bar_phase_network)
    except AnalysisError as error:
        raise AnalysisError(f"{path}: no steady beat found ({error}); is it noise, silence or speech?") from None
    if track.steadiness < MIN_STEADINESS and track.beat_strength < MIN_BEAT_STRENGTH:
        raise AnalysisError(
            f"{path}: no steady beat found (steadiness {track.steadiness:.2f} < {MIN_STEADINESS} and beat strength "
            f"{track.beat_strength:.2f} < {MIN_BEAT_STRENGTH}); is it noise, silence or speech?"
        )
    beats = track.beats
    downbeat_index = {int(i) for i in track.downbeat_index}
    bounds = cut_segments(beats, downbeat_index, beats_per_segment)
    if not bounds:
        raise AnalysisError(
            f"{path}: {beats.size} beats found, fewer than the {beats_per_segment} one segment needs "
            f"(a {len(y) / sr:.1f} s file; a beat at {track.tempo_bpm:.0f} BPM heard from {beats[0]:.1f} to {beats[-1]:.1f} s)"
        )
    step("extracting features")
    frames = frame_features(y, sr)
    spans = [(b.start, b.end) for b in bounds]
    features = segment_features(frames, spans)
    intensity = segment_intensity(frames, spans)
    step("clustering")
    structure = SegmentClusterer(n_clusters=n_clusters).fit_predict(features)
    segments = [
        Segment(
            index=i,
            start=b.start,
            end=b.end,
            beats=[float(t) for t in b.beats],
            label=structure.labels[i],
            cluster=int(structure.clusters[i]),
            features=[float(v) for v in features[i]],
            intensity=float(intensity[i]),
        )
        for i, b in enumerate(bounds)
    ]
    return MusicAnalysis(
        audio=str(path),
        duration=float(len(y) / sr),
        tempo_bpm=track.tempo_bpm,
        beats=[float(t) for t in beats],
        downbeats=[float(beats[i]) for i in sorted(downbeat_index)],
        beats_per_bar=track.beats_per_bar,
        labels=structure.labels,
        n_clusters=int(structure.centroids.shape[0]),
        feature_names=list(FEATURE_NAMES),
        centroids=[[float(v) for v in row] for row in structure.centroids],
        segments=segments,
    )
