"""The evaluation corpus: sources we did not write, a split that never mixes, exact truth."""

from __future__ import annotations

import json
import random
from pathlib import Path

import numpy as np
import pretty_midi
import pytest

from music_analyzer.corpus import blupi, folk, mma, render
from music_analyzer.corpus.build import FOLK_TUNES, PARTS, make, plan, split
from music_analyzer.corpus.truth import Truth


def test_mma_catalog_spans_the_meters() -> None:
    grooves = mma.catalog()
    assert len(grooves) >= 150
    assert {g.beats_per_bar for g in grooves} >= {2, 3, 4, 5}
    waltz = next(g for g in grooves if g.name == "stdlib/waltz")
    assert waltz.beats_per_bar == 3 and waltz.mma_beats_per_beat == 1
    jig = next(g for g in grooves if g.name == "stdlib/68swing")
    assert (jig.beats_per_bar, jig.mma_beats_per_beat, jig.meter) == (2, 3, "6/8"), "6/8 written as Time 6: a beat is 3 MMA beats"


def test_split_is_fixed_disjoint_and_holds_out_about_a_third() -> None:
    dev, held = plan("dev"), plan("heldout")
    assert plan("heldout") == held, "deterministic"
    for source in ("mma", "folk", "blupi"):
        a = {i.origin for i in dev if i.source == source}
        b = {i.origin for i in held if i.source == source}
        assert a and b and not a & b, f"{source}: a source unit is on one side only"
    grooves = {i.origin for i in dev + held if i.source == "mma"}
    share = len({i.origin for i in held if i.source == "mma"}) / len(grooves)
    assert 0.25 <= share <= 0.35
    assert split(["x"]) == {"x": "heldout"}, "a stratum of one is held out"
    moved = [Path("/elsewhere") / p.parent.name / p.name for p in folk.tune_paths()]
    assert [i.id for i in plan("heldout", folk_paths=moved) if i.source == "folk"] == \
        [i.id for i in held if i.source == "folk"], "where music21 is installed does not move a tune across the split"
    assert set(PARTS) == {"dev", "heldout", "heldout2"}
    folk_at = [k for k, i in enumerate(dev) if i.source == "folk"]
    last_other = max(k for k, i in enumerate(dev) if i.source != "folk")
    sample = len(FOLK_TUNES["dev"])
    assert len(folk_at) > sample and all(k > last_other for k in folk_at[sample:]), \
        "the dev side's other tune files come after the sample, so that a prefix of the plan is the sample"


def test_second_held_out_sample_is_new_songs_of_the_held_out_side() -> None:
    dev, held, again = plan("dev"), plan("heldout"), plan("heldout2")
    assert {i.source for i in again} == {"mma", "folk", "blupi", "nobeat"}
    assert all(i.part == "heldout2" for i in again)
    assert not {i.id for i in again} & {i.id for i in held + dev}, "every song is its own"
    assert not {i.seed for i in again} & {i.seed for i in held + dev}, "every song is rendered afresh"
    assert not {i.origin for i in again} & {i.origin for i in dev}, "nothing of the development side"
    for source in ("mma", "blupi"):
        assert {i.origin for i in again if i.source == source} == {i.origin for i in held if i.source == source}
    tunes = {i.origin for i in again if i.source == "folk"}
    assert len(tunes) == len(FOLK_TUNES["heldout2"]) and not tunes & {i.origin for i in held}, "other tunes"


def _onsets_near(truth_times: np.ndarray, notes: list[float], tolerance: float) -> float:
    notes_a = np.asarray(notes)
    return float(np.mean(np.min(np.abs(truth_times[:, None] - notes_a[None, :]), axis=1) <= tolerance))


def test_mma_truth_is_on_the_groove_grid(tmp_path: Path) -> None:
    grooves = {g.name: g for g in mma.catalog()}
    for name in ("stdlib/rock-128", "stdlib/waltz", "stdlib/68swing"):
        song = mma.compose(grooves[name], random.Random(3), tempo_change=True)
        truth = mma.render_midi(song, tmp_path / f"{name.replace('/', '-')}.mid")
        midi = pretty_midi.PrettyMIDI(str(tmp_path / f"{name.replace('/', '-')}.mid"))
        starts = [n.start for i in midi.instruments for n in i.notes]
        assert _onsets_near(truth.downbeats, starts, 0.03) > 0.9, f"{name}: notes start on the bar lines"
        per_bar = np.diff(np.searchsorted(truth.beats, truth.downbeats - 1e-6))
        assert set(per_bar) == {grooves[name].beats_per_bar}, f"{name}: {grooves[name].beats_per_bar} beats a bar"
        assert [s[2] for s in song.sections if s[2] in "ABC"] != []


def test_an_mma_song_renders_the_same_notes_every_time(tmp_path: Path) -> None:
    groove = next(g for g in mma.catalog() if g.name == "stdlib/60srock")  # it humanises: RTime, RVolume
    notes = []
    for run in ("a", "b"):
        mma.render_midi(mma.compose(groove, random.Random(7)), tmp_path / f"{run}.mid")
        midi = pretty_midi.PrettyMIDI(str(tmp_path / f"{run}.mid"))
        notes.append(sorted((n.start, n.pitch, n.velocity) for i in midi.instruments for n in i.notes))
    assert len(notes[0]) > 100 and notes[0] == notes[1], "a corpus song (and a test's) is the same on every machine and run"


def test_folk_tune_truth_counts_the_notated_beat() -> None:
    paths = [p for p in folk.tune_paths() if "Jig" in p.name][:20]
    tune = next(t for p in paths for t in folk.read_tunes(p) if t.meter == "6/8")
    midi, truth = folk.to_midi(tune, random.Random(0))
    assert truth.beats_per_bar == 2 and tune.beat_length == 1.5
    period = np.median(np.diff(truth.beats))
    assert np.median(np.diff(truth.downbeats)) == pytest.approx(2 * period, rel=0.01)
    starts = [n.start for n in midi.instruments[0].notes]
    assert _onsets_near(truth.beats, starts, 0.01) > 0.8, "a jig's notes fall on its dotted-quarter beats"


def test_folk_beats_stay_on_one_grid_through_a_repeat_with_a_pickup() -> None:
    """A 6/8 tune whose sections end in a short bar and start again with an eighth-note pickup
    (as ABC tunes are written, repeats expanded): the beats go on every dotted quarter through
    the short bar and the pickup, with no beat on the pickup itself."""
    bars = [(0.0, 0.5, 1)]  # the pickup of the first section
    offset = 0.5
    for _ in range(2):
        bars += [(offset + 3.0 * k, 3.0, 2) for k in range(7)] + [(offset + 21.0, 2.5, 2), (offset + 23.5, 0.5, 0)]
        offset += 24.0
    notes = tuple((0.5 * k, 0.5, 60 + k % 12) for k in range(int(offset / 0.5)))
    tune = folk.Tune(origin="test", collection="test", notes=notes, bars=tuple(bars), beat_length=1.5, beats_per_bar=2, meter="6/8")
    _, truth = folk.to_midi(tune, random.Random(0))
    intervals = np.diff(truth.beats)
    assert np.allclose(intervals, intervals[0]), "one beat every dotted quarter, none between"
    assert truth.beats[0] == pytest.approx(truth.downbeats[0]) and truth.beats[0] > 0, "the first beat is the first bar line, after the pickup"
    assert np.allclose(np.diff(truth.downbeats), 2 * intervals[0]), "a bar line every two beats, the short bars' included"


def test_a_repeat_that_plays_its_pickup_again_keeps_the_beats_on_one_grid() -> None:
    """Arkansas Traveller (Ryan's Mammoth Collection, 2/4): each section starts with a half-beat
    pickup and ends in a full bar, and music21's expanded repeat plays the pickup again after it.
    A player plays the pickup over the last half beat of that bar: the beats stay one grid."""
    path = next(p for p in folk.tune_paths() if p.name == "ArkansasTravellerReel.abc")
    tune = folk.read_tunes(path)[0]
    assert [b[1] for b in tune.bars[1:-1]] == [2.0] * (len(tune.bars) - 2), "every bar but the first pickup and the last is whole"
    _, truth = folk.to_midi(tune, random.Random(0))
    intervals = np.diff(truth.beats)
    assert np.allclose(intervals, intervals[0]), "one beat every quarter note, none cut short"
    assert np.allclose(np.diff(truth.downbeats), 2 * intervals[0])


def test_short_bars_between_whole_ones_are_made_whole_as_a_player_would() -> None:
    """A 2/4 tune (a bar is two quarter notes): a section ending in a bar of one and a half beats
    whose pickup the repeat leaves out gets the half beat as a rest; a pickup played again after
    a full bar takes the end of that bar; the first pickup and the last short bar stay."""
    bars = [(0.0, 0.5, 0), (0.5, 2.0, 2), (2.5, 1.5, 2), (4.0, 2.0, 2), (6.0, 0.5, 0), (6.5, 2.0, 2), (8.5, 1.0, 1)]
    notes = [(0.0, 0.5, 60), (0.5, 2.0, 62), (2.5, 1.5, 64), (4.0, 1.0, 65), (5.0, 1.0, 67), (6.0, 0.5, 69), (6.5, 2.0, 71), (8.5, 1.0, 72)]
    played_bars, played_notes = folk.as_played(bars, notes, bar_length=2.0, beat_length=1.0)
    assert played_bars == [(0.0, 0.5, 0), (0.5, 2.0, 2), (2.5, 2.0, 2), (4.5, 2.0, 2), (6.5, 2.0, 2), (8.5, 1.0, 1)]
    assert played_notes == [(0.0, 0.5, 60), (0.5, 2.0, 62), (2.5, 1.5, 64), (4.5, 1.0, 65), (5.5, 0.5, 67), (6.0, 0.5, 69),
                            (6.5, 2.0, 71), (8.5, 1.0, 72)], "a rest after the short bar; the pickup over the end of the bar before it"
    whole = [(0.0, 1.0, 1), (1.0, 3.0, 2), (4.0, 2.5, 2), (6.5, 0.5, 0), (7.0, 3.0, 2), (10.0, 3.0, 2)]
    assert folk.as_played(whole, notes, bar_length=3.0, beat_length=1.5) == (whole, notes), "short bars that add up to whole ones stay"


def test_blupi_excerpt_starts_off_the_bar_line_with_its_truth() -> None:
    midi, truth = blupi.excerpt(blupi.songs()[0], random.Random(1), seconds=20.0)
    assert truth.beats[0] >= 0 and truth.beats[-1] < 20.0
    assert truth.downbeats[0] > 0.0
    starts = [n.start for i in midi.instruments if i.is_drum for n in i.notes]
    assert _onsets_near(truth.downbeats, starts, 0.03) > 0.8


@pytest.mark.parametrize("song", [p.name for p in blupi.songs()])
def test_blupi_truth_is_where_the_notes_are_played(song: str) -> None:
    """Six of the files play every note about 20 ticks after their grid (45-68 ms): the truth is
    the beat the music is heard on, so it follows the notes, not the grid."""
    midi, truth = blupi.excerpt(blupi.FOLDER / song, random.Random(2), seconds=30.0)
    starts = np.array([n.start for i in midi.instruments for n in i.notes])
    gaps = starts[:, None] - truth.beats[None, :]
    offsets = gaps[np.arange(starts.size), np.abs(gaps).argmin(axis=1)]  # each note from its nearest beat
    offsets = offsets[np.abs(offsets) < 0.25 * float(np.median(np.diff(truth.beats)))]  # the notes on beats
    assert abs(float(np.median(offsets))) < 0.01, f"{song}: notes a median {1000 * np.median(offsets):.0f} ms from the beats"


@pytest.mark.parametrize("synth", render.FAST_SYNTHS)
def test_every_synth_and_the_codec_keep_time(synth: str, tmp_path: Path) -> None:
    midi = pretty_midi.PrettyMIDI(initial_tempo=120)
    drums = pretty_midi.Instrument(0, is_drum=True)
    for t in (1.0, 2.0, 3.0):
        drums.notes.append(pretty_midi.Note(110, 38, t, t + 0.1))
    midi.instruments = [drums]
    audio = render.synthesize(midi, tmp_path / "click.wav", synth)
    first = np.flatnonzero(np.abs(audio) > 0.05 * np.abs(audio).max())[0] / render.SR
    assert first == pytest.approx(1.0, abs=0.012)
    from music_analyzer.audio import load_audio

    mp3 = render.degrade(audio, "mp3", tmp_path / "click", np.random.default_rng(0))
    decoded = load_audio(mp3)
    first_mp3 = np.flatnonzero(np.abs(decoded) > 0.05 * np.abs(decoded).max())[0] / render.SR
    assert first_mp3 == pytest.approx(first, abs=0.003), "the decoder removes the encoder's delay"


def test_a_corpus_item_builds_with_its_truth_files(tmp_path: Path) -> None:
    item = next(i for i in plan("heldout", fast_only=True) if i.source == "mma")
    built = make(item, tmp_path)
    truth = Truth.from_dict(json.loads((tmp_path / built.truth).read_text()))
    assert (tmp_path / built.audio).is_file() and truth.beats.size > 16
    assert truth.beats_per_bar == item.beats_per_bar
    assert np.all(np.isin(np.round(truth.downbeats, 4), np.round(truth.beats, 4))), "bar lines are beats"


def test_songs_whose_names_hold_a_dot_get_files_of_their_own(tmp_path: Path) -> None:
    """MMA's groove ``yamaha/quando-g.s280``: its songs must not overwrite one another's audio and truth."""
    items = [i for i in plan("dev", fast_only=True) if i.origin == "yamaha/quando-g.s280"][:2]
    assert len(items) == 2, "the groove is in the development part"
    built = [make(item, tmp_path) for item in items]
    assert len({b.audio for b in built}) == 2 and len({b.truth for b in built}) == 2, built
    for b in built:
        assert Path(b.audio).name.startswith(b.id + ".") and Path(b.truth).name == b.id + ".json"
        assert (tmp_path / b.audio).is_file()
    kept = sorted(Path(name).name for b in built for name in (b.audio, b.truth))
    assert sorted(p.name for p in (tmp_path / "dev").iterdir()) == kept, "no intermediate file is left"


def test_a_song_mma_cannot_render_is_reported_and_leaves_no_file(tmp_path: Path) -> None:
    item = next(i for i in plan("dev", fast_only=True) if i.id == "mma-stdlib-none-0")  # a groove file with no sequence
    with pytest.raises(RuntimeError, match="mma failed on the chart of stdlib/none"):
        make(item, tmp_path)
    assert list((tmp_path / "dev").iterdir()) == [], "no chart or MIDI file is left behind"


def test_a_tempo_drift_moves_the_clicks_and_the_truth_alike() -> None:
    from music_analyzer.corpus.drift import TempoDrift

    sr = 8000
    beats = np.arange(0.5, 40.0, 0.5)
    audio = np.zeros(int(41.0 * sr))
    for b in beats:
        audio[int(round(b * sr)): int(round(b * sr)) + 40] = 1.0
    drift = TempoDrift(amplitude=0.05, period=20.0, phase=1.0)
    drifted, truth = drift.apply(audio, sr, Truth(beats, beats[::4], 4, [(0.0, 40.0, "A")]))
    clicks = np.flatnonzero(np.diff((drifted > 0.5).astype(int)) == 1) / sr
    assert clicks.size == beats.size
    assert np.max(np.abs(clicks - truth.beats)) < 2.0 / sr
    intervals = np.diff(truth.beats)
    assert intervals.max() / intervals.min() > 1.08, "the tempo wanders"
    assert np.allclose(truth.downbeats, truth.beats[::4]) and truth.sections[0][1] > 39.0
    with pytest.raises(ValueError, match="amplitude"):
        TempoDrift(amplitude=0.7, period=20.0)
