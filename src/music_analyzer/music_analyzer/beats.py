"""Beat and downbeat tracking at the metrical level a dancer would use.

librosa's ``beat_track`` with its defaults is the baseline. This tracker changes four things:
1. the dance level: among the metrical levels related to librosa's estimate (x1/3 to x3), the one
   between 60 and 200 BPM with the best onset autocorrelation times a preference for 115 BPM
   (log-normal, 0.6 octave), so 176 BPM is danced at 88 and a 3/4 bar is not taken for a beat;
2. the tempo may vary: a local tempo curve (narrow prior around the global tempo, smoothed over
   ~8 s) drives librosa's dynamic-programming tracker (beat_dp.py: the same, frame for frame,
   without its import's numba compilation), so gradual tempo changes do not drift;
3. off-beat locking is checked: the kick (energy rising below 90 Hz, where a dancer steps) decides
   when it is clearly on or between the beats; else, when the onset energy, or the bass onset
   energy, between the beats is clearly stronger than on them, the beats move half a period;
   and a level whose 3/2-longer period is better supported is the duple reading of compound
   time (6/8) and is not taken;
4. downbeats: for 4, 3, 5 and 2 beats per bar and every phase, the bar-start score is the
   contrast of bass onsets and harmonic (chroma) change on that phase against the others; the
   best (meter, phase) wins, biased 4 > 3 > 5 > 2 on near ties;
5. no trimming of beats by onset strength (librosa's trim drops a sustained last chorus): beats
   are kept from the first to the last audible frame (-50 dB).
"""

from __future__ import annotations

from dataclasses import dataclass

import librosa
import numpy as np
import scipy.ndimage
import scipy.stats

from music_analyzer import beat_dp
from music_analyzer.errors import AnalysisError
from music_analyzer.spectra import frame_rms, framewise, local

DANCE_TEMPO = 115.0
METERS = ((4, 1.15), (3, 1.05), (5, 1.0), (2, 0.9))  # beats per bar and the bias toward it on near ties
DANCE_RANGE = (70.0, 150.0)


@dataclass(frozen=True)
class BeatTrack:
    tempo_bpm: float
    beats: np.ndarray  # s
    downbeats: np.ndarray  # s
    beats_per_bar: int
    first_downbeat: int  # index into beats
    beat_strength: float  # periodicity of the onset envelope at the tempo, 0..1


BEAT_FFT = 2048
ONSET_MELS = 128  # librosa's onset_strength default
BASS_MELS, BASS_BANDS = 64, 6  # the lowest 6 of 64 mel bands up to 8 kHz: about 0-250 Hz


@dataclass(frozen=True)
class BeatSpectra:
    """What beat tracking takes from the 2048-sample power spectrogram, per frame: the onset mel
    bands, the bass bands, the energy below KICK_HZ and the chroma (tuning from the first chunk)."""

    onset_mel: np.ndarray  # (ONSET_MELS, frames) power
    bass_mel: np.ndarray  # (BASS_BANDS, frames) power
    low: np.ndarray  # (frames,) power below KICK_HZ
    chroma: np.ndarray  # (12, frames)


def beat_spectra(y: np.ndarray, sr: int, hop_length: int) -> BeatSpectra:
    """One STFT, chunk by chunk (spectra.framewise), for onsets, bass onsets, kick and chroma."""
    onset_bank = librosa.filters.mel(sr=sr, n_fft=BEAT_FFT, n_mels=ONSET_MELS)
    bass_bank = librosa.filters.mel(sr=sr, n_fft=BEAT_FFT, n_mels=BASS_MELS, fmax=8000)[:BASS_BANDS]
    freqs = librosa.fft_frequencies(sr=sr, n_fft=BEAT_FFT)
    kick_band = (freqs > 20.0) & (freqs < KICK_HZ)
    tuning: list[float] = []

    def reduce(power: np.ndarray) -> np.ndarray:
        if not tuning:  # a song's tuning from its first chunk, every 8th frame
            tuning.append(float(librosa.estimate_tuning(S=power[:, ::8], sr=sr, n_fft=BEAT_FFT)) if power.shape[1] >= 8 else 0.0)
        chroma = librosa.feature.chroma_stft(S=power, sr=sr, n_fft=BEAT_FFT, tuning=tuning[0])
        return np.vstack([onset_bank @ power, bass_bank @ power, power[kick_band].sum(axis=0, keepdims=True), chroma])

    rows = framewise(y, BEAT_FFT, hop_length, reduce)
    a, b = ONSET_MELS, ONSET_MELS + BASS_BANDS
    return BeatSpectra(onset_mel=rows[:a], bass_mel=rows[a:b], low=rows[b], chroma=rows[b + 1:])


def onset_envelope(y: np.ndarray, sr: int, hop_length: int, spectra: BeatSpectra | None = None) -> np.ndarray:
    """librosa's onset strength (median over mel bands); from ``spectra`` when given."""
    if spectra is None:
        return librosa.onset.onset_strength(y=y, sr=sr, hop_length=hop_length, aggregate=np.median)
    return librosa.onset.onset_strength(S=librosa.power_to_db(spectra.onset_mel), sr=sr, aggregate=np.median)


LEVELS = (1 / 3, 1 / 2, 2 / 3, 3 / 4, 1.0, 4 / 3, 3 / 2, 2.0, 3.0)
LEVEL_OCTAVES = 0.6  # width of the dance-tempo preference, in octaves
LONG_ENVELOPE = 8192  # onset frames (3 min) beyond which tempograms are built in pieces
KICK_HZ = 90.0
BEAT_WINDOW = 2  # frames either side of a beat where its bass onset may be
OFFBEAT_RATIO = 1.25  # how much stronger between the beats than on them means off-beat
COMPOUND_MARGIN = 1.2  # a level whose 3/2-longer period has this much more support is not a beat


def _mean_tempogram(oenv: np.ndarray, sr: int, hop_length: int, ac_size: float = 8.0) -> np.ndarray:
    """librosa's tempogram averaged over the song, (window, 1), built in pieces: the whole
    tempogram of a one-hour song would take gigabytes."""
    window = int(librosa.time_to_frames(ac_size, sr=sr, hop_length=hop_length).item())

    def column_sums(envelope: np.ndarray) -> np.ndarray:
        return librosa.feature.tempogram(onset_envelope=envelope, sr=sr, hop_length=hop_length, win_length=window)

    if oenv.size <= LONG_ENVELOPE:
        return column_sums(oenv).mean(axis=-1, keepdims=True)
    total = np.zeros(window)
    for first in range(0, oenv.size, LONG_ENVELOPE):
        last = min(oenv.size, first + LONG_ENVELOPE)
        lo, hi = max(0, first - window), min(oenv.size, last + window)
        total += column_sums(oenv[lo:hi])[:, first - lo: last - lo].sum(axis=1)
    return (total / oenv.size)[:, None]


def _global_tempo(oenv: np.ndarray, sr: int, hop_length: int) -> tuple[float, float]:
    """The dance level: among the levels related to librosa's estimate (x1/3 .. x3), the one in
    60..200 BPM with the best autocorrelation support times a log-normal preference for 115 BPM."""
    prior = scipy.stats.lognorm(loc=np.log(DANCE_TEMPO), scale=DANCE_TEMPO, s=1.0)
    estimate = float(librosa.feature.tempo(tg=_mean_tempogram(oenv, sr, hop_length), sr=sr, hop_length=hop_length,
                                           prior=prior, aggregate=None)[0])
    ac = librosa.autocorrelate(oenv - oenv.mean(), max_size=int(4.0 * sr / hop_length))
    ac = ac / (ac[0] + 1e-12)

    def support(bpm: float) -> float:
        lag = 60.0 * sr / hop_length / bpm
        i = int(round(lag))
        return float(ac[max(i - 1, 1): i + 2].max()) if 1 <= i < ac.size - 1 else 0.0

    best, best_score = estimate, -np.inf
    for level in LEVELS:
        bpm = estimate * level
        if not 60.0 <= bpm <= 200.0:
            continue
        if support(bpm * 2 / 3) > COMPOUND_MARGIN * support(bpm):
            continue  # the duple reading of compound time (6/8): its 3/2-longer period is the beat
        preference = np.exp(-0.5 * (np.log2(bpm / DANCE_TEMPO) / LEVEL_OCTAVES) ** 2)
        score = max(support(bpm), 0.0) * preference
        if score > best_score:
            best, best_score = bpm, score
    return best, max(0.0, support(best))


def _local_tempo(oenv: np.ndarray, sr: int, hop_length: int, tempo: float) -> np.ndarray:
    prior = scipy.stats.lognorm(loc=np.log(tempo), scale=tempo, s=0.12)
    ac_size = 6.0
    window = int(round(ac_size * sr / hop_length))

    def tempo_of(envelope: np.ndarray) -> np.ndarray:
        return librosa.feature.tempo(onset_envelope=envelope, sr=sr, hop_length=hop_length, aggregate=None,
                                     prior=prior, ac_size=ac_size)

    local_tempo = local(oenv, window, tempo_of, LONG_ENVELOPE)  # the tempogram in pieces: it is local
    frames = max(1, int(round(8.0 * sr / hop_length)))
    return scipy.ndimage.median_filter(local_tempo, size=frames, mode="nearest")


def _audible(y: np.ndarray, frames: np.ndarray, hop_length: int) -> np.ndarray:
    """Beats between the first and the last frame louder than -50 dB of the song's peak."""
    rms = frame_rms(y, 2 * hop_length, hop_length)
    loud = np.flatnonzero(rms > rms.max() * 10 ** (-50 / 20))
    if loud.size == 0:
        return np.zeros(frames.size, dtype=bool)
    return (frames >= loud[0]) & (frames <= loud[-1])


def _kick(spectra: BeatSpectra) -> np.ndarray:
    """Where the kick drum hits: the rise of the log energy below KICK_HZ (the snare's body and
    most bass lines are above it), over two frames."""
    low = librosa.power_to_db(spectra.low)
    rise = np.r_[0.0, np.maximum(np.diff(low), 0.0)]
    return np.maximum(rise, np.r_[rise[1:], 0.0])


def _fix_offbeat(beats: np.ndarray, oenv: np.ndarray, bass: np.ndarray, kick: np.ndarray) -> np.ndarray:
    """Move the beats half a period when the kick (where a dancer steps) is clearly between them;
    keep them when it is clearly on them (at half time the snare of 2 and 4 falls between the
    beats); otherwise move them when the onsets, or the bass onsets, are clearly stronger between
    them than on them."""
    if beats.size < 4:
        return beats
    mids = ((beats[:-1] + beats[1:]) / 2).round().astype(int)
    n = min(oenv.size, bass.size, kick.size)
    beats, mids = beats[beats < n], mids[mids < n]
    if kick[mids].mean() > OFFBEAT_RATIO * kick[beats].mean():
        return mids
    if kick[beats].mean() > OFFBEAT_RATIO * kick[mids].mean():
        return beats
    off_onsets = oenv[mids].mean() > OFFBEAT_RATIO * oenv[beats].mean()
    off_bass = bass[mids].mean() > OFFBEAT_RATIO * bass[beats].mean() and oenv[mids].mean() > 0.8 * oenv[beats].mean()
    return mids if off_onsets or off_bass else beats


def _bass_onsets(spectra: BeatSpectra, sr: int) -> np.ndarray:
    return librosa.onset.onset_strength(S=librosa.power_to_db(spectra.bass_mel), sr=sr)


def _downbeat_phase(beat_frames: np.ndarray, spectra: BeatSpectra, bass: np.ndarray) -> tuple[int, int]:
    chroma = spectra.chroma
    n = min(bass.size, chroma.shape[1])
    frames = beat_frames[beat_frames < n]
    # the bass at each beat, within a few frames of it: a max over the beat's interval would give
    # a kick tracked a frame early to the beat before
    window = np.clip(frames[:, None] + np.arange(-BEAT_WINDOW, BEAT_WINDOW + 1)[None, :], 0, n - 1)
    bass_at = bass[window].max(axis=1)
    sync_chroma = librosa.util.sync(chroma[:, :n], frames, aggregate=np.mean)
    change = np.r_[0.0, np.linalg.norm(np.diff(sync_chroma, axis=1), axis=0)]
    score = scipy.stats.zscore(bass_at, nan_policy="omit") + scipy.stats.zscore(change[1:], nan_policy="omit")
    score = np.nan_to_num(score)
    best = (4, 0, -np.inf)
    for meter, bias in METERS:
        for phase in range(meter):
            picked = np.zeros(score.size, dtype=bool)
            picked[phase::meter] = True
            if picked.all() or not picked.any():
                continue
            contrast = (score[picked].mean() - score[~picked].mean()) * bias
            if contrast > best[2]:
                best = (meter, phase, contrast)
    return best[0], best[1]


def track_beats(y: np.ndarray, sr: int, hop_length: int = 512, oenv: np.ndarray | None = None,
                spectra: BeatSpectra | None = None) -> BeatTrack:
    """Beats, downbeats and tempo of mono audio ``y`` at ``sr`` (``spectra``: its beat_spectra,
    when the caller has them already)."""
    spectra = beat_spectra(y, sr, hop_length) if spectra is None else spectra
    oenv = onset_envelope(y, sr, hop_length, spectra) if oenv is None else oenv
    if oenv.size < 8 or not np.any(oenv > 0):
        raise AnalysisError("no onsets found: the audio has no rhythm to track")
    tempo, strength = _global_tempo(oenv, sr, hop_length)
    curve = _local_tempo(oenv, sr, hop_length, tempo)
    # librosa's beat_track(trim=False) (its trimming drops a sustained last chorus), without its import
    frames = beat_dp.track(oenv, curve, sr / hop_length, tightness=200)
    bass = _bass_onsets(spectra, sr)
    frames = _fix_offbeat(np.asarray(frames, dtype=int), oenv, bass, _kick(spectra))
    frames = frames[_audible(y, frames, hop_length)]
    if frames.size < 2:
        raise AnalysisError("fewer than two beats found")
    meter, phase = _downbeat_phase(frames, spectra, bass)
    times = librosa.frames_to_time(frames, sr=sr, hop_length=hop_length)
    periods = np.diff(times)
    return BeatTrack(
        tempo_bpm=float(60.0 / np.median(periods)),
        beats=times,
        downbeats=times[phase::meter],
        beats_per_bar=meter,
        first_downbeat=phase,
        beat_strength=strength,
    )


def track_beats_librosa(y: np.ndarray, sr: int, hop_length: int = 512) -> tuple[float, np.ndarray]:
    """The baseline: librosa's default beat tracker (tempo in BPM, beat times in s)."""
    tempo, frames = librosa.beat.beat_track(y=y, sr=sr, hop_length=hop_length)
    return float(np.atleast_1d(tempo)[0]), librosa.frames_to_time(frames, sr=sr, hop_length=hop_length)
