"""Beats, bar lines and meter: a learned activation, decoded by two hidden Markov models.

1. ``beat_features``: a log mel spectrogram and its rise at 50 frames a second;
2. ``beat_network``: temporal convolutional networks trained on the development part of the
   evaluation corpus (music this project did not write) give, a frame, the probability of a
   beat and of a bar line: the wide beat network's (48 channels) for the beats, the beat
   network's (32 channels, the one the bar network learnt from) for the bar features;
3. ``dbn.BeatDecoder``: tempo and beat phase (50-230 BPM) by Viterbi over the bar-pointer
   model from the wide beat network's probabilities; each beat at its activation peak, between
   frames;
4. ``bar_features`` and the bar network: a bar-line probability for each beat, from what is
   heard over each beat (chords, bass, sound, accent; beat-synchronous, so a bar is a few steps
   at any tempo) and the frame network's own bar-line activation;
5. ``dbn.BarDecoder``: meter (2-7 beats a bar) and bar phase together, by Viterbi over the
   beats, from those probabilities;
6. ``melody_meter``: when the song is a melody alone decoded in two, three or four beats a bar
   where its rhythm and phrases say so (a strathspey, a slip jig), the bar phase then decoded
   again in that meter;
7. ``melody``: when the song is a melody alone, the bar phase its phrases imply, where a model
   of where notes fall in the bar is surer of another than of the decoded one.

The beat is the notated one (the dotted quarter in compound time); the planner chooses the
level a clip is danced at. librosa's ``beat_track`` with its defaults is the baseline
(``track_beats_librosa``).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from music_analyzer.bar_features import bar_features, bar_layout
from music_analyzer.beat_features import FPS, SR, BeatFeatures, beat_features
from music_analyzer.beat_network import Ensemble, load_network
from music_analyzer.dbn import TEMPO_PRIOR_WEIGHT, BarDecoder, BeatDecoder
from music_analyzer.errors import AnalysisError
from music_analyzer.melody import Notes, bar_shift, salience_rows, transcribe
from music_analyzer.melody_meter import melody_meter

AUDIBLE_DB = -50.0  # beats are kept between the first and last frame this loud against the loudest
# the beat decoder's tempo prior weight on the wide beat network's probabilities: its beats are
# surer than the beat network's, and at the weight for those (dbn.TEMPO_PRIOR_WEIGHT) it hears a
# slow 6/8 song (68 dotted quarters a minute) every two eighths, as 6 does; 4, 5 and 6 score
# alike on the validation songs, 10 a little higher
WIDE_TEMPO_PRIOR_WEIGHT = 4.0


@dataclass(frozen=True)
class BeatTrack:
    tempo_bpm: float
    beats: np.ndarray  # s
    downbeats: np.ndarray  # s
    beats_per_bar: int  # the meter most of the song is in
    bar_positions: np.ndarray  # 0-based position of every beat in its bar (0: a bar line)
    beat_strength: float  # the median beat probability at the beats found, 0..1
    steadiness: float  # ``steadiness`` of the beats found: about 0.2 or more for music, less for speech and noise

    @property
    def downbeat_index(self) -> np.ndarray:
        return np.flatnonzero(self.bar_positions == 0)


@dataclass(frozen=True)
class Activations:
    beat: np.ndarray  # (frames,) the beat network's probability of a beat a frame (the bar features read it)
    downbeat: np.ndarray  # (frames,) its probability of a bar line a frame
    level_db: np.ndarray  # (frames,) signal level
    features: np.ndarray  # (N_FEATURES, frames): what the networks heard (the bar features read it)
    evidence: np.ndarray  # (frames,) what the beat decoder reads: the probability of a beat or a bar line
    tempo_prior_weight: float = TEMPO_PRIOR_WEIGHT  # the beat decoder's, for that evidence
    notes: Notes | None = None  # the transcribed notes (melody.transcribe); None: the bar phase is the bar network's alone


def beat_evidence(probabilities: np.ndarray) -> np.ndarray:
    """What a beat decoder or filter observes at each frame of a beat network's (2, frames)
    outputs: a beat, or a bar line (which is a beat too)."""
    return probabilities.max(axis=0)


def reads_wide_network(network: Ensemble | None, wide_network: Ensemble | None) -> bool:
    """Whether ``activations(network=network, wide_network=wide_network)`` takes the beat decoder's
    evidence from a wide beat network: always but for a beat network given alone."""
    return wide_network is not None or network is None


def activations(y: np.ndarray, sr: int, features: BeatFeatures | None = None, network: Ensemble | None = None,
                wide_network: Ensemble | None = None) -> Activations:
    """The networks' beat and bar-line probabilities for mono audio ``y``.

    Parameters
    ----------
    y : np.ndarray
        Mono audio samples, float.
    sr : int
        Sample rate of ``y`` in Hz (resampled to 22 050 Hz when different).
    features : BeatFeatures, optional
        Precomputed ``beat_features(y, sr)``, to share between calls.
    network : Ensemble, optional
        Other members than the shipped beat network's. Without ``wide_network`` they also give
        the beat decoder's evidence, as one network for both (a candidate scored alone).
    wide_network : Ensemble, optional
        Other members than the shipped wide beat network's.

    Returns
    -------
    Activations
        Per 20 ms frame (50 frames a second): the beat network's beat and bar-line probabilities,
        the signal level (dB), the features the networks read, and the beat decoder's evidence
        (a beat or a bar line) with its tempo prior weight; and the song's notes.
    """
    features = beat_features(y, sr, salience_rows=salience_rows) if features is None else features
    out = (network or load_network("beat")).activations(features.values)
    if reads_wide_network(network, wide_network):
        found = (wide_network or load_network("wide_beat")).activations(features.values)
        evidence, weight = beat_evidence(found), WIDE_TEMPO_PRIOR_WEIGHT
    else:
        evidence, weight = beat_evidence(out), TEMPO_PRIOR_WEIGHT
    return Activations(beat=out[0], downbeat=out[1], level_db=features.level_db, features=features.values,
                       evidence=evidence, tempo_prior_weight=weight, notes=transcribe(y, features.values, features.salience) if sr == SR else None)


def bar_line_probabilities(act: Activations, frames: np.ndarray, network: Ensemble | None = None) -> np.ndarray:
    """The bar network's probability that each beat (at ``frames``) is a bar line; ``network``:
    other members than the shipped ones (reading the rows their layout has, bar_features.bar_layout)."""
    network = network or load_network("bar")
    layout = bar_layout(int(network.mean.size))
    return network.activations(bar_features(act.features, act.beat, act.downbeat, frames, layout))[0]


def _audible(level_db: np.ndarray) -> tuple[int, int]:
    loud = np.flatnonzero(level_db > level_db.max() + AUDIBLE_DB)
    return (int(loud[0]), int(loud[-1])) if loud.size else (0, -1)


def beat_frames(act: Activations, beat_decoder: BeatDecoder | None = None) -> np.ndarray:
    """The (fractional) frames of the beats in the audible part of the activations (decoded with
    ``beat_decoder``, or the shipped decoder at the activations' tempo prior weight)."""
    frames = (beat_decoder or BeatDecoder(fps=FPS, tempo_prior_weight=act.tempo_prior_weight)).decode(act.evidence)
    first, last = _audible(act.level_db)
    return frames[(frames >= first - 0.5) & (frames <= last + 0.5)]


def decode(act: Activations, beat_decoder: BeatDecoder | None = None, bar_decoder: BarDecoder | None = None,
           bar_network: Ensemble | None = None, bar_phase_network: Ensemble | None = None) -> BeatTrack:
    """Beats and bars from the activations (``track_beats`` without the network).

    Parameters
    ----------
    act : Activations
        The output of ``activations``.
    beat_decoder, bar_decoder : optional
        Decoders with settings other than the defaults.
    bar_network : Ensemble, optional
        Other bar network members than the shipped ones.
    bar_phase_network : Ensemble, optional
        Bar network members whose bar-line probabilities decode the bar phase, in the meter
        ``bar_network``'s give (an evaluation's candidate; by default the meter's own decoding
        gives the phase).

    Returns
    -------
    BeatTrack
        Beat times (s), bar lines (s), meter, each beat's position in its bar, tempo (BPM), the
        median beat probability at the beats and the beats' ``steadiness`` (low for speech and
        noise).

    Raises
    ------
    AnalysisError
        Fewer than two beats are found in the audible part.
    """
    bar_decoder = bar_decoder or BarDecoder()
    frames = beat_frames(act, beat_decoder)
    if frames.size < 2:
        raise AnalysisError("fewer than two beats found")
    evidence = np.maximum(act.beat, act.downbeat)
    index = np.round(frames).astype(int)
    probabilities = bar_line_probabilities(act, frames, bar_network)
    bars = bar_decoder.decode(probabilities)
    times = frames / FPS
    meter = bars.beats_per_bar if act.notes is None else melody_meter(act.notes, times, bars.beats_per_bar)
    if bar_phase_network is not None:
        bars = replace(bar_decoder, meters=(meter,)).decode(bar_line_probabilities(act, frames, bar_phase_network))
    elif meter != bars.beats_per_bar:
        bars = replace(bar_decoder, meters=(meter,)).decode(probabilities)
    positions = bars.positions
    if act.notes is not None:
        positions = (positions + bar_shift(act.notes, times, positions, bars.beats_per_bar)) % bars.beats_per_bar
    strength = float(np.median(evidence[np.clip(index, 0, evidence.size - 1)]))
    return BeatTrack(tempo_bpm=float(60.0 / np.median(np.diff(times))), beats=times, downbeats=times[positions == 0],
                     beats_per_bar=bars.beats_per_bar, bar_positions=positions, beat_strength=strength,
                     steadiness=steadiness(act.beat, times, FPS))


def regularity(activation: np.ndarray, beats: np.ndarray, fps: float) -> tuple[float, float]:
    """(periodicity, jitter) of ``beats`` (s) in ``activation``: the activation's autocorrelation
    at the beats' median interval, and the mean change from one beat interval to the next over
    the mean interval (a tempo ramp changes the intervals slowly and costs little)."""
    if beats.size < 3 or activation.size < 4:
        return 0.0, 1.0
    intervals = np.diff(beats)
    lag = int(round(float(np.median(intervals)) * fps))
    x = activation - activation.mean()
    if not 0 < lag < x.size:
        return 0.0, 1.0
    periodicity = float(np.sum(x[:-lag] * x[lag:]) / (np.sum(x * x) + 1e-12))
    return periodicity, float(np.mean(np.abs(np.diff(intervals))) / np.mean(intervals))


def steadiness(activation: np.ndarray, beats: np.ndarray, fps: float) -> float:
    """How steady a beat the activation holds: ``regularity``'s periodicity less twice its
    jitter. On the development corpus every no-beat sound (speech, applause, noise) scores
    under 0.1 and 99 % of the songs over it."""
    periodicity, jitter = regularity(activation, beats, fps)
    return periodicity - 2.0 * jitter


def track_beats(y: np.ndarray, sr: int, features: BeatFeatures | None = None, network: Ensemble | None = None,
                bar_network: Ensemble | None = None, wide_network: Ensemble | None = None,
                bar_phase_network: Ensemble | None = None) -> BeatTrack:
    """Beats, bar lines, meter and tempo of mono audio ``y``.

    Parameters
    ----------
    y : np.ndarray
        Mono audio samples, float.
    sr : int
        Sample rate of ``y`` in Hz.
    features : BeatFeatures, optional
        Precomputed ``beat_features(y, sr)``.
    network, wide_network : Ensemble, optional
        Other beat or wide beat network members than the shipped ones (``activations``).
    bar_network, bar_phase_network : Ensemble, optional
        See ``decode``.

    Returns
    -------
    BeatTrack
        See ``decode``.

    Raises
    ------
    AnalysisError
        Fewer than two beats are found.
    """
    return decode(activations(y, sr, features, network, wide_network), bar_network=bar_network,
                  bar_phase_network=bar_phase_network)


def track_beats_librosa(y: np.ndarray, sr: int, hop_length: int = 512) -> tuple[float, np.ndarray]:
    """The baseline: librosa's default beat tracker (tempo in BPM, beat times in s)."""
    import librosa

    tempo, frames = librosa.beat.beat_track(y=y, sr=sr, hop_length=hop_length)
    return float(np.atleast_1d(tempo)[0]), librosa.frames_to_time(frames, sr=sr, hop_length=hop_length)
