"""The tracker on audio whose answer is known: short files, things without a beat, concurrent
first runs, and held-out corpus songs of every meter."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import soundfile as sf

from music_analyzer.analysis import MusicAnalysis, analyze
from music_analyzer.audio import ANALYSIS_SR, load_audio
from music_analyzer.beats import Activations, activations, decode, track_beats
from music_analyzer.corpus.build import make, plan
from music_analyzer.corpus.score import score
from music_analyzer.corpus.truth import Truth
from music_analyzer.errors import AnalysisError


def click_track(seconds: float, bpm: float, sr: int = ANALYSIS_SR) -> np.ndarray:
    """librosa.clicks' clicks (1 kHz, 0.1 s, decaying 10 octaves) from time zero."""
    n = int(0.1 * sr)
    click = np.logspace(0, -10, num=n, base=2.0) * np.sin(2 * np.pi * 1000.0 * np.arange(n) / sr)
    y = np.zeros(int(seconds * sr), dtype=np.float32)
    for t in np.arange(0.0, seconds, 60.0 / bpm):
        start = int(round(t * sr))
        y[start: start + n] += click[: y.size - start].astype(np.float32)
    return y


def test_a_five_second_click_track_gets_beats_and_a_clear_message(tmp_path: Path) -> None:
    y = click_track(5.0, 120.0)
    track = track_beats(y, ANALYSIS_SR)
    assert track.beats.size >= 8
    assert np.median(np.diff(track.beats)) == pytest.approx(0.5, abs=0.01)
    path = tmp_path / "click.wav"
    sf.write(path, y, ANALYSIS_SR)
    with pytest.raises(AnalysisError, match="fewer than the 16 one segment needs") as error:
        analyze(path)
    assert str(path) in str(error.value)
    assert re.search(r"a 5\.0 s file; a beat at 120 BPM heard from 0\.\d to 4\.\d s", str(error.value)), str(error.value)


def test_speech_has_no_steady_beat(tmp_path: Path) -> None:
    espeak = shutil.which("espeak-ng")
    assert espeak, "espeak-ng is installed by the set-up (scripts/debian-packages.txt)"
    path = tmp_path / "speech.wav"
    text = ("A robot that dances must not dance to speech. This is a person talking, with pauses and no rhythm, "
            "for half a minute or so, about the weather, the news and what there is for dinner tonight. ") * 2
    subprocess.run([espeak, "-w", str(path), "-s", "150", text], check=True, capture_output=True)
    with pytest.raises(AnalysisError, match="no steady beat"):
        analyze(path)


def test_two_first_analyses_at_once_compile_nothing_into_numbas_cache(tmp_path: Path, default_song: Path) -> None:
    """A fresh numba cache and two analyses started together: both succeed, and the cache stays
    empty (the analysis calls no librosa function that numba compiles with a disk cache; two
    first runs of one corrupted that cache for every later run)."""
    cache = tmp_path / "numba"
    cache.mkdir()
    env = {**os.environ, "NUMBA_CACHE_DIR": str(cache)}
    script = ("import sys; from music_analyzer.analysis import analyze; a = analyze(sys.argv[1]); "
              "print(a.labels, 'librosa.beat' in sys.modules)")
    runs = [subprocess.Popen([sys.executable, "-c", script, str(default_song)], env=env, stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True) for _ in range(2)]
    for run in runs:
        out, err = run.communicate(timeout=300)
        assert run.returncode == 0, err[-2000:]
        labels, imported_beat = out.split()
        assert labels == "ABACABB" and imported_beat == "False"
    assert not any(cache.rglob("*")), sorted(str(p) for p in cache.rglob("*"))


def _built(part: str, pick, tmp_path: Path, fast_only: bool = True) -> tuple[Path, Truth]:  # noqa: ANN001 - a predicate
    """The first corpus song of ``part`` that ``pick`` takes, rendered into ``tmp_path``: its audio and truth."""
    item = next(i for i in plan(part, fast_only=fast_only) if pick(i))
    built = make(item, tmp_path)
    return tmp_path / built.audio, Truth.from_dict(json.loads((tmp_path / built.truth).read_text()))


def _analysed(part: str, pick, tmp_path: Path, fast_only: bool = True) -> tuple[dict, object]:  # noqa: ANN001 - a predicate
    audio, truth = _built(part, pick, tmp_path, fast_only)
    analysis = analyze(audio)
    return score(truth, np.array(analysis.beats), np.array(analysis.downbeats),
                 [(s.start, s.end, s.label) for s in analysis.segments], analysis.beats_per_bar), analysis


# development songs of the corpus (never the held-out part) of each meter and source, with
# regression floors (beat F and AMLt, meter, segment starts on bar lines) a little under what the
# tracker gets on each; the first blupi song is one of the hard ones (a validation song, music009,
# whose notes sound on the beat and halfway between alike: beat F 0.64 and AMLt 0.65, a third of
# its beats astray at every metrical level; the source's validation mean beat F is 0.77)
CASES = [("mma", "3/4", 0.9, 1.0, 0.9), ("mma", "6/8", 0.9, 1.0, 0.9), ("mma", "4/4", 0.9, 1.0, 0.9),
         ("blupi", "4/4", 0.5, 0.0, 0.0)]


@pytest.mark.parametrize("source,meter,floor,meter_floor,bars_floor", CASES)
def test_corpus_songs_of_every_meter(source: str, meter: str, floor: float, meter_floor: float, bars_floor: float,
                                     tmp_path: Path) -> None:
    result, _ = _analysed("dev", lambda i: i.meter == meter and i.source == source and i.synth == "fluidr3", tmp_path)
    assert result["beat_f"] >= floor and result["amlt"] >= floor, result
    assert result["meter"] >= meter_floor and result["starts_on_bars"] >= bars_floor, result


def test_a_jig_melody_is_heard_in_its_dotted_quarter_beat(tmp_path: Path) -> None:
    """A 6/8 jig on one instrument (development part), every eighth note sounding: without the
    beat decoder's tempo prior its beats come every two eighths, 1.5 times the tempo (beat F 0.44)."""
    result, analysis = _analysed("dev", lambda i: i.id == "folk-ryansMammoth-ExilesLamentJig", tmp_path, fast_only=False)
    assert result["beat_f"] >= 0.9 and result["cmlt"] >= 0.8, (result, analysis.tempo_bpm)  # type: ignore[attr-defined]


@pytest.mark.parametrize("song", ["folk-ryansMammoth-DanBackusFavoriteReel", "folk-ryansMammoth-HiawathaHornpipe"])
def test_a_reel_melody_gets_its_bar_lines(song: str, tmp_path: Path) -> None:
    """A reel in 2/4 and a hornpipe in 2/2 (development validation songs), one unaccented melody
    each: every bar line, heard from where in each beat the notes start (the bar features' rhythm
    pattern). Without it, a bar network trained on the same songs puts every bar line of the reel
    on the second beat (downbeat F 0). Such a melody's bar phase is a close call that the members'
    seeds can flip: the validation hornpipe MadameDelCarosHornpipe comes out half a bar off with
    the five shipped members and right with the first two alone."""
    result, _ = _analysed("dev", lambda i: i.id == song, tmp_path, fast_only=False)
    assert result["downbeat_f"] >= 0.9 and result["starts_on_bars"] >= 0.9, result


def _melody_alone(song: str, tmp_path: Path) -> tuple[dict, MusicAnalysis, Activations, Truth]:
    """A development song that is a melody alone: its analysis scored against its truth, and its activations."""
    audio, truth = _built("dev", lambda i: i.id == song, tmp_path, fast_only=False)
    analysis = analyze(audio)
    result = score(truth, np.array(analysis.beats), np.array(analysis.downbeats),
                   [(s.start, s.end, s.label) for s in analysis.segments], analysis.beats_per_bar)
    act = activations(load_audio(audio, ANALYSIS_SR), ANALYSIS_SR)
    assert act.notes is not None and act.notes.melody_alone, act.notes
    return result, analysis, act, truth


# development validation reels (a reel, a hornpipe) whose bar lines the bar network hears a beat
# late, on every bar: their melodies put them back (melody.bar_shift)
@pytest.mark.parametrize("song", ["folk-ryansMammoth-HalfPennyReel", "folk-ryansMammoth-PomonaHornpipe"])
def test_a_melody_alone_puts_back_the_bar_lines_the_bar_network_hears_a_beat_late(song: str, tmp_path: Path) -> None:
    result, analysis, act, truth = _melody_alone(song, tmp_path)
    assert result["downbeat_f"] >= 0.9 and result["starts_on_bars"] >= 0.9, result
    alone = decode(replace(act, notes=None))  # the bar network's bar lines
    assert score(truth, alone.beats, alone.downbeats)["downbeat_f"] <= 0.1
    np.testing.assert_allclose(decode(act).downbeats, analysis.downbeats)


# development validation tunes the bar network hears in two beats a bar: a strathspey (4/4) and a
# slip jig (9/8); their rhythm and phrases give the meter (melody_meter)
@pytest.mark.parametrize("song", ["folk-ryansMammoth-NealGowsWifeStrathspey", "folk-ryansMammoth-LeatherTheWigJig"])
def test_a_melody_alone_gets_the_meter_the_bar_network_hears_in_two(song: str, tmp_path: Path) -> None:
    result, analysis, act, truth = _melody_alone(song, tmp_path)
    assert truth.beats_per_bar in (3, 4) and result["meter"] == 1.0, (truth.beats_per_bar, analysis.beats_per_bar)
    assert result["downbeat_f"] >= 0.9 and result["starts_on_bars"] >= 0.9, result
    assert decode(replace(act, notes=None)).beats_per_bar == 2  # the bar network's meter


# of the development part's 33 strathspeys the three-member beat network finds this one's beats
# least well (beat F 0.78, AMLt 0.78; the 33: mean beat F 0.98); refused, it would still fail
# (AnalysisError is not the expected failure)
STRATHSPEY_MISS = pytest.mark.xfail(strict=True, raises=AssertionError, reason="beat F 0.78 on this strathspey")


@STRATHSPEY_MISS
def test_a_strathspey_with_a_dotted_wandering_pulse_is_danced_not_refused(tmp_path: Path) -> None:
    """A strathspey melody (development part), its pulse dotted and wandering: it is danced, not
    refused (steadiness 0.27, beat strength 0.26), on its true beats."""
    result, _ = _analysed("dev", lambda i: i.id == "folk-ryansMammoth-LadyMaryRamsaysStrathspey", tmp_path, fast_only=False)
    assert result["beat_f"] >= 0.9 and result["amlt"] >= 0.9, result


HYMN_MISS = pytest.mark.xfail(strict=True, raises=AnalysisError, reason=(
    "a known miss: a sustained organ hymn at 109 BPM; the tracker hears 75 BPM with jittering beats and "
    "refuses it as having no steady beat (one clear line, no crash)"))


@pytest.mark.parametrize("song", ["mma-stdlib-fastswing-0", pytest.param("mma-stdlib-hymn-0", marks=HYMN_MISS)])
def test_a_fast_swing_and_a_hymn_get_their_beats(song: str, tmp_path: Path) -> None:
    """Two held-out songs that onset-based trackers get wrong (an uneven swing bass; a sustained
    organ with few onsets), rendered as the corpus renders them: beats, and at least two segments."""
    result, analysis = _analysed("heldout", lambda i: i.id == song, tmp_path, fast_only=False)
    assert len(analysis.segments) >= 2 and result["amlt"] >= 0.9, result  # type: ignore[attr-defined]


def test_a_bar_line_the_network_is_surer_of_than_the_beat_counts_as_a_beat() -> None:
    """A network that hears a bar line at a frame (its bar-line output above its beat output there)
    has heard a beat: the decoders and the live filter observe the larger of the two."""
    from music_analyzer.beats import beat_evidence

    probabilities = np.array([[0.1, 0.9, 0.2, 0.0], [0.8, 0.1, 0.0, 0.3]])
    np.testing.assert_array_equal(beat_evidence(probabilities), [0.8, 0.9, 0.2, 0.3])


def test_activations_read_the_beat_network_they_are_given() -> None:
    from music_analyzer.beat_features import beat_features
    from music_analyzer.beat_network import Ensemble, model_paths
    from music_analyzer.beats import activations

    y = click_track(8.0, 120.0)
    features = beat_features(y, ANALYSIS_SR)
    shipped = activations(y, ANALYSIS_SR, features)
    first = Ensemble.load(model_paths("beat")[:1])
    alone = activations(y, ANALYSIS_SR, features, network=first)
    np.testing.assert_array_equal(alone.beat, first.activations(features.values)[0])
    assert not np.array_equal(alone.beat, shipped.beat), "one member is not the ensemble"
    # the shipped beats are decoded from the wide beat network, at its tempo prior weight; a beat
    # network given alone finds them too, at the beat network's
    from music_analyzer.beat_network import load_network
    from music_analyzer.beats import WIDE_TEMPO_PRIOR_WEIGHT
    from music_analyzer.dbn import TEMPO_PRIOR_WEIGHT

    wide = load_network("wide_beat").activations(features.values)
    np.testing.assert_array_equal(shipped.evidence, np.maximum(wide[0], wide[1]))
    assert shipped.tempo_prior_weight == WIDE_TEMPO_PRIOR_WEIGHT != TEMPO_PRIOR_WEIGHT
    np.testing.assert_array_equal(alone.evidence, np.maximum(alone.beat, alone.downbeat))
    assert alone.tempo_prior_weight == TEMPO_PRIOR_WEIGHT
    wide_given = activations(y, ANALYSIS_SR, features, wide_network=first)
    np.testing.assert_array_equal(wide_given.beat, shipped.beat), "the wide network given leaves the beat network's"
    np.testing.assert_array_equal(wide_given.evidence, np.maximum(alone.beat, alone.downbeat))


def test_a_bar_phase_network_moves_the_bar_lines_and_keeps_the_bar_networks_meter() -> None:
    """``decode(bar_phase_network=...)`` (bench/eval_beats.py --bar-phase-model): the bar lines
    are where those members hear them, in the meter the bar network decoded; the shipped bar
    members given as the bar phase network change nothing."""
    from music_analyzer.beat_network import load_network

    act = activations(click_track(20.0, 120.0), ANALYSIS_SR)
    shipped = decode(act)

    class SecondBeatBarLines:
        """Bar members that hear a bar line on the second beat and every fourth from it."""

        mean = load_network("bar").mean

        def activations(self, features: np.ndarray) -> np.ndarray:
            return np.where(np.arange(features.shape[1]) % 4 == 1, 0.95, 0.05)[None, :]

    moved = decode(act, bar_phase_network=SecondBeatBarLines())  # type: ignore[arg-type]
    assert moved.beats_per_bar == shipped.beats_per_bar
    np.testing.assert_array_equal(moved.beats, shipped.beats)
    assert np.all(moved.bar_positions[1::4] == 0), moved.bar_positions[:12]
    assert not np.array_equal(moved.bar_positions, shipped.bar_positions)
    again = decode(act, bar_phase_network=load_network("bar"))
    np.testing.assert_array_equal(again.bar_positions, shipped.bar_positions)
