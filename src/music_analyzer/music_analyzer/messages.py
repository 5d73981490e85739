"""MusicAnalysis <-> dance_interfaces/MusicAnalysis."""

from __future__ import annotations

import numpy as np

from dance_interfaces.msg import BeatPrediction as BeatPredictionMsg
from dance_interfaces.msg import LiveBar as LiveBarMsg
from dance_interfaces.msg import MusicAnalysis as MusicAnalysisMsg
from dance_interfaces.msg import MusicSegment
from music_analyzer.analysis import MusicAnalysis, Segment
from music_analyzer.live.tracker import BeatPrediction, LiveBar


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


def prediction_msg(prediction: BeatPrediction, stamp_ns: int, issued_ns: int) -> BeatPredictionMsg:
    """/music/beat_prediction: ``prediction`` with its beat time and issue time on a clock (ns)."""
    from rclpy.time import Time

    msg = BeatPredictionMsg(index=prediction.index, bar_position=prediction.bar_position,
                            beats_per_bar=prediction.beats_per_bar, tempo_bpm=prediction.tempo_bpm,
                            confidence=prediction.confidence, has_beat=prediction.has_beat)
    msg.header.stamp = Time(nanoseconds=stamp_ns).to_msg()
    msg.issued = Time(nanoseconds=issued_ns).to_msg()
    return msg


def bar_msg(bar: LiveBar, start_ns: int, end_ns: int) -> LiveBarMsg:
    """/music/live_bar: ``bar`` with its bar lines on a clock (ns)."""
    from rclpy.time import Time

    msg = LiveBarMsg(beats=bar.beats, tempo_bpm=bar.tempo_bpm, features=[float(v) for v in bar.features],
                     loudness_db=bar.loudness_db, onsets_per_second=bar.onsets_per_second)
    msg.header.stamp = Time(nanoseconds=start_ns).to_msg()
    msg.end = Time(nanoseconds=end_ns).to_msg()
    return msg
