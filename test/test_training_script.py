"""scripts/train_beat_network.py without torch: the bar network's data and its cache."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest

import music_analyzer.bar_features as bar_features_module
from music_analyzer.bar_features import CHORD_ROWS, KEY_ROWS, N_BAR_FEATURES, SUBDIVISIONS, TONAL, BarLayout
from music_analyzer.beat_features import FPS, N_FEATURES
from music_analyzer.beat_network import model_paths

SCRIPT = Path(__file__).resolve().parents[1] / "scripts" / "train_beat_network.py"


def _script():  # noqa: ANN202 - the module loaded from its file
    spec = importlib.util.spec_from_file_location("train_beat_network", SCRIPT)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules.setdefault("train_beat_network", module)
    spec.loader.exec_module(module)
    return module


def _song(stem: str, seconds: float, rng: np.random.Generator) -> dict:
    frames = int(seconds * FPS)
    beats = np.arange(0.3, seconds - 0.5, 0.5) * FPS
    return {"features": rng.normal(size=(N_FEATURES, frames)).astype(np.float32), "beats": beats,
            "downbeats": beats[::4], "val": False, "stem": stem}


def test_bar_data_is_the_same_from_the_cache_and_named_by_what_it_comes_from(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    script = _script()
    rng = np.random.default_rng(0)
    songs = [_song("a", 12.0, rng), _song("b", 9.0, rng)]
    beat_models = model_paths("beat")
    first = script.bar_data(songs, beat_models, cache_dir=tmp_path)
    cached = sorted(tmp_path.glob("*.bar-*.npy"))
    assert [p.name.split(".")[0] for p in cached] == ["a", "b"], "one file a song"
    assert not list(tmp_path.glob("*.part")), "no partial file is left"

    # the cache is what is read the second time: a changed file changes the result
    marked = np.load(cached[0])
    marked[0, 0] = 123.0
    np.save(cached[0], marked)
    second = script.bar_data(songs, beat_models, cache_dir=tmp_path)
    assert second[0]["features"][0, 0] == 123.0
    np.testing.assert_array_equal(second[1]["features"], first[1]["features"])
    np.testing.assert_array_equal(second[0]["targets"], first[0]["targets"])
    assert first[0]["features"].shape == (N_BAR_FEATURES, songs[0]["beats"].size)
    assert first[0]["targets"][0, ::4].all() and not first[0]["targets"][0, 1::4].any(), "bar lines every fourth beat"

    # other rows or other beats are another entry, never the cached one
    tonal = script.bar_data(songs, beat_models, TONAL, cache_dir=tmp_path)
    assert tonal[0]["features"].shape[0] == N_BAR_FEATURES + KEY_ROWS + CHORD_ROWS
    np.testing.assert_array_equal(tonal[1]["features"][:-KEY_ROWS - CHORD_ROWS], first[1]["features"])
    neither = script.bar_data(songs, beat_models, BarLayout(rhythm=False), cache_dir=tmp_path)
    assert neither[0]["features"].shape[0] == N_BAR_FEATURES - SUBDIVISIONS
    songs[1]["beats"] = songs[1]["beats"][1:]
    script.bar_data(songs, beat_models, cache_dir=tmp_path)
    assert len(list(tmp_path.glob("*.bar-*.npy"))) == 7

    # so is an edit of the code that computes the features
    edited = tmp_path / "edited" / "bar_features.py"
    edited.parent.mkdir()
    edited.write_text(Path(bar_features_module.__file__).read_text() + "\n# edited\n")
    monkeypatch.setattr(bar_features_module, "__file__", str(edited))
    script.bar_data(songs, beat_models, cache_dir=tmp_path)
    assert len(list(tmp_path.glob("*.bar-*.npy"))) == 9


def test_the_bar_network_s_songs_are_drawn_by_their_beats(tmp_path: Path) -> None:
    script = _script()
    rng = np.random.default_rng(1)
    songs = [_song("a", 12.0, rng), _song("b", 6.0, rng)]
    bar_songs = script.bar_data(songs, model_paths("beat")[:1], cache_dir=tmp_path)
    assert "beats" not in bar_songs[0], "a bar network's song is its beats, with no frame beats of its own"
    counts = np.array([s["beats"].size for s in songs], dtype=float)
    beat_steps = np.array([s["features"].shape[1] for s in bar_songs], dtype=float)
    assert script.sampling_weights(bar_songs, beat_steps) == pytest.approx(counts / counts.sum())
    frames = np.array([s["features"].shape[1] for s in songs], dtype=float)
    assert script.sampling_weights(songs, frames) == pytest.approx(frames / frames.sum())
    assert script.sampling_weights(songs, frames, 1.0) == pytest.approx(script.tempo_balanced(frames, [s["beats"] for s in songs], 1.0))


def test_frame_network_noise_blurs_the_frame_network_s_probabilities_and_nothing_else() -> None:
    script = _script()
    rng = np.random.default_rng(3)
    features = rng.normal(size=(N_BAR_FEATURES, 300)).astype(np.float32)
    song = {"features": features, "targets": (rng.random((1, 300)) < 0.25).astype(np.float32)}
    plain = script.sample_bar(song, np.random.default_rng(7), True, 256)
    noisy = script.sample_bar(song, np.random.default_rng(7), True, 256, frame_network_noise=1.0)
    rows = np.zeros(N_BAR_FEATURES, bool)
    rows[bar_features_module.PROBABILITY_ROWS] = True
    frames = 400
    computed = bar_features_module.bar_features(rng.random((N_FEATURES, frames)).astype(np.float32), np.full(frames, 0.3),
                                                np.full(frames, 0.7), np.arange(10.0, 390.0, 25.0))
    assert np.allclose(computed[rows], [[0.3], [0.7]]), "the rows are the frame network's beat and bar-line probabilities"
    np.testing.assert_array_equal(noisy[0][~rows], plain[0][~rows])
    np.testing.assert_array_equal(noisy[1], plain[1])
    change = noisy[0][rows] - plain[0][rows]
    assert 0.8 < change.std() < 1.2, "one standard deviation of the standardised rows"
    held = script.sample_bar(song, np.random.default_rng(7), False, 256, frame_network_noise=1.0)
    np.testing.assert_array_equal(held[0][:, :256], features[:, :256]), "validation chunks are never blurred"


def test_stacked_bar_data_reads_each_training_song_s_frame_rows_from_the_network_that_did_not_learn_it() -> None:
    script = _script()
    rng = np.random.default_rng(5)
    shipped = model_paths("beat")
    assert len(shipped) >= 3, "three distinct networks to tell apart"
    songs = [_song("a", 10.0, rng), _song("b", 10.0, rng), _song("c", 10.0, rng)]
    songs[0]["fold"], songs[1]["fold"], songs[2]["fold"] = 0, 1, 1
    songs[2]["val"] = True
    stacked = script.bar_data(songs, shipped[:1], fold_models=[shipped[1], shipped[2]])
    rows = bar_features_module.PROBABILITY_ROWS
    for song, result, models in zip(songs, stacked, ([shipped[1]], [shipped[2]], shipped[:1])):
        alone = script.bar_data([song], models)[0]
        np.testing.assert_array_equal(result["features"], alone["features"])
    others = script.bar_data(songs, shipped[:1])
    assert not np.allclose(stacked[0]["features"][rows], others[0]["features"][rows]), "a training song's rows change"
    np.testing.assert_array_equal(stacked[2]["features"], others[2]["features"]), "a validation song reads --beat-model"


def test_training_folds_split_by_source_unit_independently_of_the_validation_set() -> None:
    from music_analyzer.corpus.split import is_validation, training_fold

    origins = [f"stdlib/groove{i}" for i in range(700)]
    folds = np.array([training_fold(o, 2) for o in origins])
    assert {training_fold(o, 2) for o in ["folk/x"] * 3} == {training_fold("folk/x", 2)}, "one unit, one fold"
    assert 0.4 < folds.mean() < 0.6
    validation = np.array([is_validation(o) for o in origins])
    assert 0.3 < folds[validation].mean() < 0.7, "the validation songs are not all of one fold"
    with pytest.raises(ValueError, match="folds must be at least 1"):
        training_fold("x", 0)


@pytest.mark.parametrize(("arguments", "message"), [
    (["--network", "beat", "--stack", "a.npz"], "--stack is for --network bar"),
    (["--network", "bar", "--folds", "3", "--stack", "a.npz", "b.npz"], "one beat network a fold: 3 folds, 2 networks"),
    (["--network", "bar", "--stack", "missing0.npz", "missing1.npz"], "no such file missing0.npz, missing1.npz"),
    (["--network", "bar", "--folds", "2", "--leave-out", "2"], "--folds 2, --leave-out 2"),
    (["--network", "beat", "--leave-out", "0"], "--leave-out takes --folds 2 or more"),
    (["--stretch", "1.2,1.5"], "argument --stretch: expected 0.25 <= LOW <= 1 <= HIGH <= 4, got '1.2,1.5'"),
    (["--stretch", "0.8"], "argument --stretch: expected LOW,HIGH such as 0.75,1.33, got '0.8'"),
    (["--network", "bar", "--stretch", "0.6,1.67"], "--stretch is for --network beat"),
    (["--tempo-balance", "1.5"], "--tempo-balance: a strength from 0 to 1, not 1.5"),
    (["--network", "bar", "--tempo-balance", "0.5"], "--tempo-balance is for --network beat"),
    (["--channels", "2"], "--channels: 4 to 256, not 2"),
    (["--network", "bar", "--channels", "48"], "--channels is for --network beat"),
    (["--network", "beat", "--tonal"], "--tonal is for --network bar, offline, with the rhythm pattern"),
    (["--network", "bar", "--causal", "--tonal"], "--tonal is for --network bar, offline, with the rhythm pattern"),
    (["--network", "bar", "--no-rhythm", "--tonal"], "--tonal is for --network bar, offline, with the rhythm pattern"),
    (["--network", "bar", "--causal", "--chords"], "--chords is for --network bar, offline, with the rhythm pattern"),
    (["--network", "bar", "--tonal", "--chords"], "argument --chords: not allowed with argument --tonal"),
])
def test_fold_options_refuse_what_they_cannot_do(arguments: list[str], message: str, tmp_path: Path) -> None:
    import subprocess

    done = subprocess.run([sys.executable, str(SCRIPT), "--corpus", str(tmp_path), "--out", str(tmp_path / "o.npz"), *arguments],
                          capture_output=True, text=True, timeout=120, cwd=tmp_path)
    assert done.returncode == 2, done.stderr
    assert message in done.stderr


def test_tempo_target_is_the_chunk_s_bpm_spread_over_its_neighbours_and_empty_without_beats() -> None:
    script = _script()
    beats = np.arange(0.0, 3000.0, 25.0)  # 120 BPM at 50 frames a second
    target = script.tempo_target(beats, 500, script.CHUNK)
    assert int(np.argmax(target)) == 120
    assert target.sum() == pytest.approx(1.0)
    assert target[119] == target[121] == pytest.approx(target[120] / 2) and target[118] > 0 and target[117] == 0
    assert not script.tempo_target(beats, 2980, script.CHUNK).any(), "one beat in the chunk: no tempo to learn"
    assert not script.tempo_target(np.array([]), 0, script.CHUNK).any()


def test_a_stretched_training_chunk_s_tempo_target_follows_its_beat_targets() -> None:
    script = _script()
    rng = np.random.default_rng(11)
    song = _song("a", 45.0, rng)
    held = script.sample(song, np.random.default_rng(0), False)
    assert int(np.argmax(held[3])) == 120, "unstretched, the song's 120 BPM"
    tempi = set()
    for seed in range(12):
        x, y, mask, tempo = script.sample(song, np.random.default_rng(seed), True)
        beat_frames = np.flatnonzero(y[0] == 1.0)
        heard = 60.0 * FPS / np.median(np.diff(beat_frames))
        assert abs(int(np.argmax(tempo)) - heard) <= 3, f"seed {seed}: tempo class {np.argmax(tempo)} against beats at {heard:.1f} BPM"
        tempi.add(int(np.argmax(tempo)))
    assert len(tempi) > 3, "the stretch moves the tempo"


def test_the_stretch_range_bounds_the_tempo_of_a_stretched_chunk() -> None:
    script = _script()
    song = _song("a", 45.0, np.random.default_rng(3))  # 120 BPM: a beat every 25 frames
    intervals = set()
    for seed in range(30):
        _, y, _, _ = script.sample(song, np.random.default_rng(seed), True, stretch_range=(1.5, 1.6))
        intervals.add(round(float(np.median(np.diff(np.flatnonzero(y[0] == 1.0)))) / 25.0, 2))
    assert all(r == 1.0 or 1.5 - 0.03 <= r <= 1.6 + 0.03 for r in intervals), intervals  # a beat target is a whole frame
    assert 1.0 in intervals and len(intervals) > 1, "4 in 10 chunks unstretched, the rest between 1.5 and 1.6 times longer"


def test_tempo_balance_draws_a_rare_tempo_more_often_and_leaves_songs_without_one_alone() -> None:
    script = _script()
    lengths = np.array([100.0, 100.0, 100.0, 100.0, 50.0])
    common, rare = np.arange(0.0, 1000.0, 25.0), np.arange(0.0, 1000.0, 15.0)  # 120 and 200 BPM
    beats = [common, common, common, rare, np.zeros(1)]
    by_length = script.tempo_balanced(lengths, beats, 0.0)
    assert by_length == pytest.approx(lengths / lengths.sum())
    balanced = script.tempo_balanced(lengths, beats, 1.0)
    assert balanced.sum() == pytest.approx(1.0)
    assert balanced[3] == pytest.approx(balanced[:3].sum()), "at strength 1 each tempo is drawn as often"
    assert balanced[4] == pytest.approx(by_length[4]), "a song without a tempo keeps its share"
    half = script.tempo_balanced(lengths, beats, 0.5)
    assert by_length[3] < half[3] < balanced[3]
