"""MusicAnalysis <-> dance_interfaces/MusicAnalysis."""

from __future__ import annotations

import numpy as np

from dance_interfaces.msg import MusicAnalysis as MusicAnalysisMsg
from dance_interfaces.msg import MusicSegment
from music_analyzer.analysis import MusicAnalysis, Segment


def to_msg(analysis: MusicAnalysis) -> MusicAnalysisMsg:
    msg = MusicAnalysisMsg(
        audio=analysis.audio,
        duration=analysis.duration,
        tempo_bpm=analysis.tempo_bpm,
        beats=analysis.beats,
        downbeats=analysis.downbeats,
        beats_per_bar=analysis.beats_per_bar,
        labels=analysis.labels,
        n_clusters=analysis.n_clusters,
        feature_names=analysis.feature_names,
        centroids=[float(v) for row in analysis.centroids for v in row],
    )
    msg.segments = [
        MusicSegment(index=s.index, start=s.start, end=s.end, beats=s.beats, label=s.label, cluster=s.cluster,
                     features=s.features, intensity=s.intensity)
        for s in analysis.segments
    ]
    return msg


def from_msg(msg: MusicAnalysisMsg) -> MusicAnalysis:
    width = len(msg.feature_names)
    centroids = np.asarray(msg.centroids, dtype=float).reshape(-1, width) if width else np.zeros((0, 0))
    return MusicAnalysis(
        audio=msg.audio,
        duration=msg.duration,
        tempo_bpm=msg.tempo_bpm,
        beats=list(msg.beats),
        downbeats=list(msg.downbeats),
        beats_per_bar=msg.beats_per_bar,
        labels=msg.labels,
        n_clusters=msg.n_clusters,
        feature_names=list(msg.feature_names),
        centroids=centroids.tolist(),
        segments=[
            Segment(index=s.index, start=s.start, end=s.end, beats=list(s.beats), label=s.label, cluster=s.cluster,
                    features=list(s.features), intensity=s.intensity)
            for s in msg.segments
        ],
    )
