"""The benchmarks run and print JSON (quick mode), so they cannot rot. Figures are not asserted."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

BENCH = Path(__file__).resolve().parent
SCRIPT_README = BENCH.parent / "README.md"


@pytest.mark.parametrize("script", ["bench_analysis.py", "bench_planner.py", "bench_mujoco.py", "bench_bus.py", "bench_clip_check.py",
                                    "bench_live.py"])
def test_benchmark_prints_json(script: str) -> None:
    result = subprocess.run([sys.executable, str(BENCH / script), "--quick"], capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout.strip().splitlines()[-1])
    assert data["benchmark"] and data["machine"]["cpus"]


@pytest.mark.parametrize("script", ["eval_beats.py", "eval_live.py"])
def test_an_evaluation_names_a_peer_it_does_not_know(script: str) -> None:
    result = subprocess.run([sys.executable, str(BENCH / script), "--peers", "madmom,beat-this"], capture_output=True,
                            text=True, timeout=120)
    assert result.returncode == 2 and "--peers: unknown beat-this; known: " in result.stderr, result.stderr
    assert "Traceback" not in result.stderr


@pytest.mark.parametrize("script", ["eval_beats.py", "eval_live.py"])
def test_an_evaluation_without_a_corpus_says_how_to_build_one(script: str, tmp_path: Path) -> None:
    result = subprocess.run([sys.executable, str(BENCH / script), "--corpus", str(tmp_path), "--peers", ""],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 2 and f"--corpus: {tmp_path}/manifest.json: no corpus here" in result.stderr, result.stderr
    assert "music_analyzer.corpus build" in result.stderr and "Traceback" not in result.stderr


def test_the_live_evaluation_scores_bar_lines_and_meter_after_lock_in() -> None:
    sys.path.insert(0, str(BENCH))
    import numpy as np
    from eval_live import Tracked, scored

    from music_analyzer.corpus.truth import Truth

    beats = np.arange(0.0, 30.0, 0.5)
    truth = Truth(beats, beats[::4], beats_per_bar=4)
    late = beats[beats >= 6.0]  # locks in at 6 s; what came before lock-in does not count
    right = scored(Tracked(late, late[::4], np.full(late.size, 4)), truth)
    assert right["lock_in_s"] == 6.0 and right["f_after_lock"] == 1.0
    assert right["downbeat_f_after_lock"] == 1.0 and right["meter"] == 1.0
    half_bar_off = scored(Tracked(late, late[2::4], np.full(late.size, 2)), truth)
    assert half_bar_off["f_after_lock"] == 1.0 and half_bar_off["downbeat_f_after_lock"] == 0.0 and half_bar_off["meter"] == 0.0
    beats_only = scored(Tracked(late), truth)
    assert beats_only["downbeat_f_after_lock"] is None and beats_only["meter"] is None


def test_the_live_dance_evaluation_scores_the_dance_against_the_true_beats() -> None:
    """A click track at 120 BPM, danced as dance live would: a stop on most true beats, far above chance."""
    sys.path.insert(0, str(BENCH))
    import numpy as np
    from eval_live import danced

    from dance.calibration import read_latency_offset
    from dance.live import HANDLING
    from motion_library.library import MotionLibrary
    from music_analyzer.beat_features import SR
    from music_analyzer.corpus.truth import Truth

    beats = np.arange(0.5, 30.0, 0.5)
    y = np.zeros(int(31 * SR), dtype=np.float32)
    noise = np.random.default_rng(0).normal(0.0, 0.3, int(0.03 * SR)).astype(np.float32)
    click = noise * np.exp(-np.arange(noise.size) / (0.005 * SR)).astype(np.float32)
    for i, beat in enumerate(beats):
        start = int(beat * SR)
        y[start: start + click.size] += (1.0 if i % 4 == 0 else 0.6) * click
    row = danced(y, Truth(beats, beats[::4], beats_per_bar=4), MotionLibrary(), read_latency_offset(), HANDLING)
    assert row["hit_rate"] >= 0.8 and row["bas"] >= row["bas_chance"] + 0.3, row
    assert 0.9 <= row["density"] <= 1.3 and row["fell"] is False, row


def test_the_live_evaluation_takes_a_handling_time_only_to_dance() -> None:
    for arguments in (["--handling-ms", "5"], ["--dance", "--handling-ms", "-1"]):
        result = subprocess.run([sys.executable, str(BENCH / "eval_live.py"), *arguments], capture_output=True, text=True,
                                timeout=120)
        assert result.returncode == 2 and "--handling-ms: expected 0 to 1000 ms with --dance" in result.stderr, result.stderr
        assert "Traceback" not in result.stderr


def _eval_bars(*arguments: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(BENCH / "eval_bars.py"), *arguments], capture_output=True, text=True, timeout=600)


def test_the_bar_comparison_without_a_corpus_or_with_a_bad_candidate_says_what_is_wrong(tmp_path: Path) -> None:
    no_corpus = _eval_bars("--corpus", str(tmp_path))
    assert no_corpus.returncode == 2 and f"--corpus: {tmp_path}/manifest.json: no corpus here" in no_corpus.stderr, no_corpus.stderr
    missing = _eval_bars("--part", "own", "--candidate", f"new={tmp_path / 'gone.npz'}")
    assert missing.returncode == 2 and f"--candidate new: {tmp_path / 'gone.npz'}: no such file" in missing.stderr
    malformed = _eval_bars("--part", "own", "--candidate", "new")
    assert malformed.returncode == 2 and "expected NAME=member.npz" in malformed.stderr
    from music_analyzer.beat_network import model_path

    beat_network = _eval_bars("--part", "own", "--candidate", f"frames={model_path('beat')}")
    assert beat_network.returncode == 2 and "--candidate frames: not a bar network" in beat_network.stderr
    from music_analyzer.beat_network import model_path as path_of

    mixed = _eval_bars("--part", "own", "--candidate", f"mixed={path_of('bar')},{path_of('bar', causal=True)}")
    assert mixed.returncode == 2 and "--candidate mixed: its members read different feature rows (52, 64)" in mixed.stderr
    not_npz = _eval_bars("--part", "own", "--candidate", f"text={SCRIPT_README}")
    assert not_npz.returncode == 2 and f"--candidate text: {SCRIPT_README}: not a network" in not_npz.stderr
    for result in (no_corpus, missing, malformed, beat_network, mixed, not_npz):
        assert "Traceback" not in result.stderr


def _deaf(member: Path, out: Path) -> None:
    """``member`` with its outputs' bias lowered by 50: a network that never hears what it listens for."""
    import numpy as np

    with np.load(member) as z:
        deaf = {k: z[k] for k in z.files}
    deaf["head.bias"] = deaf["head.bias"] - 50.0
    np.savez(out, **deaf)


def test_the_bar_comparison_scores_each_candidate_beside_the_shipped_network(tmp_path: Path) -> None:
    """On a real song (an own song, rendered and decoded): the shipped members under another name
    differ by exactly nothing; a member that never hears a bar line finds none; the beat pass is cached."""

    from music_analyzer.beat_network import model_paths

    members = model_paths("bar")
    _deaf(members[0], tmp_path / "deaf.npz")
    arguments = ("--part", "own", "--limit", "1", "--cache", str(tmp_path / "cache"),
                 "--candidate", "same=" + ",".join(str(p) for p in members), "--candidate", f"deaf={tmp_path / 'deaf.npz'}")
    result = _eval_bars(*arguments)
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout.strip().splitlines()[-1])
    assert data["benchmark"] == "bar_evaluation" and data["songs"] == 1
    assert data["mean"]["same"] == data["mean"]["shipped"]
    assert all(d == [0.0, 0.0, 0.0] for d in data["difference"]["same"].values())
    assert data["mean"]["shipped"]["downbeat_f"] > 0.5, "the regression song's bar lines are found"
    assert data["mean"]["deaf"]["downbeat_f"] < data["mean"]["shipped"]["downbeat_f"] - 0.3
    assert data["difference"]["deaf"]["downbeat_f"][2] < 0.0, "the interval of a loss on every song is below zero"
    assert len(list((tmp_path / "cache").glob("*.npz"))) == 1
    again = _eval_bars(*arguments)
    assert json.loads(again.stdout.strip().splitlines()[-1])["mean"] == data["mean"]


def test_the_bar_comparison_decodes_its_candidates_with_the_given_bar_decoder(tmp_path: Path) -> None:
    """On two real songs (an own 4/4 song and the own waltz): the shipped settings given again differ
    by nothing; a decoder that all but ignores the bar network falls back on its meter prior (four)
    and loses the waltz's meter; a setting unknown, out of range or not a number is named."""
    common = ("--part", "own", "--every", "4", "--limit", "2", "--cache", str(tmp_path / "cache"))
    same, deaf = (_eval_bars(*common, "--bar-decoder", settings) for settings in ("weight=1,prior=0.3", "weight=1e-9"))
    for result in (same, deaf):
        assert result.returncode == 0, result.stderr
    same_data, deaf_data = (json.loads(r.stdout.strip().splitlines()[-1]) for r in (same, deaf))
    assert same_data["songs"] == 2 and same_data["mean"]["weight=1,prior=0.3"] == same_data["mean"]["shipped"]
    assert deaf_data["mean"]["shipped"]["meter"] == 1.0
    assert deaf_data["mean"]["weight=1e-9"]["meter"] == 0.5, "the waltz is decoded in four"
    assert deaf_data["bar_decoders"]["weight=1e-9"]["weight"] == 1e-9 and deaf_data["bar_decoders"]["shipped"]["weight"] == 1.0
    for settings, message in (("wait=1", "--bar-decoder wait=1: expected NAME=VALUE with a NAME of meter_change, restart, weight, prior"),
                              ("prior=2", "--bar-decoder: BarDecoder prior: expected a number x with 0 < x < 1, got 2.0"),
                              ("restart=often", "--bar-decoder restart=often: 'often' is not a number")):
        wrong = _eval_bars("--part", "own", "--bar-decoder", settings)
        assert wrong.returncode == 2 and message in wrong.stderr and "Traceback" not in wrong.stderr, wrong.stderr


def test_the_beat_decoder_comparison_decodes_the_same_activations_with_each_setting(tmp_path: Path) -> None:
    """On a real song (the own 120 BPM song): the shipped settings given again differ by nothing; a
    decoder that allows no tempo above 70 BPM hears it at half tempo (beat F about 2/3, AMLt kept);
    the beat pass is cached once for every setting; a setting unknown or out of range is named."""
    arguments = ("--part", "own", "--limit", "1", "--cache", str(tmp_path / "cache"),
                 "--beat-decoder", "tempo_prior_weight=4,transition_lambda=200", "--beat-decoder", "max_bpm=70")
    result = subprocess.run([sys.executable, str(BENCH / "eval_beat_decoder.py"), *arguments], capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout.strip().splitlines()[-1])
    assert data["benchmark"] == "beat_decoder_evaluation" and data["songs"] == 1
    shipped, same, slow = (data["mean"][n] for n in ("shipped", "tempo_prior_weight=4,transition_lambda=200", "max_bpm=70"))
    assert same == shipped and shipped["beat_f"] > 0.9
    assert slow["beat_f"] < 0.75 and slow["cmlt"] < 0.1 and slow["amlt"] > 0.8, slow
    assert data["beat_decoders"]["max_bpm=70"]["max_bpm"] == 70.0 and data["beat_decoders"]["shipped"]["max_bpm"] == 230.0
    assert data["beat_decoders"]["shipped"]["tempo_prior_weight"] == 4.0, "the wide beat network's weight"
    assert data["beat_decoders"]["max_bpm=70"]["tempo_prior_weight"] == 4.0, "a setting's other fields are the shipped ones"
    assert len(list((tmp_path / "cache").glob("*.npz"))) == 1
    for settings, message in (("fps=25", "--beat-decoder fps=25: expected NAME=VALUE with a NAME of min_bpm"),
                              ("min_bpm=240", "--beat-decoder: BeatDecoder min_bpm: expected less than max_bpm 230.0, got 240.0"),
                              ("prior_octaves=-1", "BeatDecoder prior_octaves: expected a number x with x > 0, got -1.0")):
        wrong = subprocess.run([sys.executable, str(BENCH / "eval_beat_decoder.py"), "--part", "own", "--beat-decoder", settings],
                               capture_output=True, text=True, timeout=600)
        assert wrong.returncode == 2 and message in wrong.stderr and "Traceback" not in wrong.stderr, wrong.stderr


def _eval_beats(*arguments: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(BENCH / "eval_beats.py"), "--peers", "", *arguments], capture_output=True, text=True,
                          timeout=600)


def test_the_beat_evaluation_scores_other_beat_members_against_a_baseline(tmp_path: Path) -> None:
    """On a real song (an own song, rendered and decoded): the shipped beat and wide beat members
    given as files differ from the shipped tracker by exactly nothing; a wide member that never
    hears a beat loses the song, and so does a beat member that never hears one given alone (it
    then finds the beats too); the interval of that loss is below zero."""

    from music_analyzer.beat_network import model_paths

    members, wide = model_paths("beat"), model_paths("wide_beat")
    _deaf(members[0], tmp_path / "deaf.npz")
    _deaf(wide[0], tmp_path / "deaf_wide.npz")
    base = tmp_path / "base.json"
    shipped = _eval_beats("--part", "own", "--limit", "1", "--json", str(base))
    assert shipped.returncode == 0, shipped.stderr
    assert json.loads(base.read_text())["mean"]["ours"]["beat_f"] > 0.9
    same = _eval_beats("--part", "own", "--limit", "1", "--beat-model", ",".join(map(str, members)),
                       "--wide-beat-model", ",".join(map(str, wide)), "--baseline", str(base))
    assert same.returncode == 0, same.stderr
    against = json.loads(same.stdout.strip().splitlines()[-1])["against_baseline"]
    assert against["songs"] == 1 and all(d == [0.0, 0.0, 0.0] for d in against["difference"].values()), against
    for option, deaf in (("--beat-model", "deaf.npz"), ("--wide-beat-model", "deaf_wide.npz")):
        lost = _eval_beats("--part", "own", "--limit", "1", option, str(tmp_path / deaf), "--baseline", str(base))
        assert lost.returncode == 0, lost.stderr
        against = json.loads(lost.stdout.strip().splitlines()[-1])["against_baseline"]
        assert against["difference"]["beat_f"][0] < -0.9 and against["difference"]["beat_f"][2] < 0.0, (option, against)
        assert against["songs_worse"]["beat_f"] == 1 and "| difference (95 % interval) | 1 |" in lost.stdout


def test_the_beat_evaluation_scores_other_bar_members_with_the_beats_they_do_not_change(tmp_path: Path) -> None:
    """On a real song: the shipped bar members given as files differ from the shipped tracker by
    exactly nothing; a bar member that never hears a bar line loses the bar lines and leaves the
    beats as they were."""

    from music_analyzer.beat_network import model_paths

    members = model_paths("bar")
    _deaf(members[0], tmp_path / "deaf.npz")
    base = tmp_path / "base.json"
    assert _eval_beats("--part", "own", "--limit", "1", "--json", str(base)).returncode == 0
    same = _eval_beats("--part", "own", "--limit", "1", "--bar-model", ",".join(map(str, members)), "--baseline", str(base))
    assert same.returncode == 0, same.stderr
    against = json.loads(same.stdout.strip().splitlines()[-1])["against_baseline"]
    assert all(d == [0.0, 0.0, 0.0] for d in against["difference"].values()), against
    lost = _eval_beats("--part", "own", "--limit", "1", "--bar-model", str(tmp_path / "deaf.npz"), "--baseline", str(base))
    assert lost.returncode == 0, lost.stderr
    against = json.loads(lost.stdout.strip().splitlines()[-1])["against_baseline"]
    assert against["difference"]["downbeat_f"][0] < -0.5, against
    assert against["difference"]["beat_f"] == [0.0, 0.0, 0.0] and against["difference"]["amlt"] == [0.0, 0.0, 0.0], against
    beat = _eval_beats("--part", "own", "--bar-model", str(model_paths("beat")[0]))
    assert beat.returncode == 2 and "--bar-model: not a bar network (it has 2 outputs, not 1)" in beat.stderr, beat.stderr


def test_the_beat_evaluation_with_bad_members_or_a_bad_baseline_says_what_is_wrong(tmp_path: Path) -> None:
    from music_analyzer.beat_network import model_path

    missing = _eval_beats("--part", "own", "--beat-model", str(tmp_path / "gone.npz"))
    assert missing.returncode == 2 and f"--beat-model: {tmp_path / 'gone.npz'}: no such file" in missing.stderr, missing.stderr
    bar = _eval_beats("--part", "own", "--beat-model", str(model_path("bar")))
    assert bar.returncode == 2 and "--beat-model: not a beat network (it has 1 outputs, not 2)" in bar.stderr, bar.stderr
    (tmp_path / "bars.json").write_text(json.dumps({"benchmark": "bar_evaluation", "rows": []}))
    other = _eval_beats("--part", "own", "--baseline", str(tmp_path / "bars.json"))
    assert other.returncode == 2 and f"--baseline: {tmp_path / 'bars.json'}: not a result written by eval_beats.py --json" in other.stderr
    assert "'bar_evaluation'" in other.stderr
    text = _eval_beats("--part", "own", "--baseline", str(SCRIPT_README))
    assert text.returncode == 2 and f"--baseline: {SCRIPT_README}: not a result written by eval_beats.py" in text.stderr
    (tmp_path / "elsewhere.json").write_text(json.dumps({"benchmark": "beat_evaluation", "rows": [{"song": "mma-x-0", "ours": {}}]}))
    elsewhere = _eval_beats("--part", "own", "--limit", "1", "--baseline", str(tmp_path / "elsewhere.json"))
    assert elsewhere.returncode == 2 and "none of its songs is among the 1 chosen here" in elsewhere.stderr, elsewhere.stderr
    no_network = _eval_beats("--part", "dev", "--fold", "0")
    assert no_network.returncode == 2 and "--fold needs --beat-model trained without that fold" in no_network.stderr
    validation = _eval_beats("--part", "dev", "--validation", "--fold", "0", "--beat-model", str(model_path("beat")))
    assert validation.returncode == 2 and "--part dev, without --validation" in validation.stderr
    no_such_fold = _eval_beats("--part", "dev", "--fold", "2", "--beat-model", str(model_path("beat")))
    assert no_such_fold.returncode == 2 and "--folds 2, --fold 2" in no_such_fold.stderr
    for result in (missing, bar, other, text, elsewhere, no_network, validation, no_such_fold):
        assert "Traceback" not in result.stderr


def test_the_paired_interval_holds_the_mean_difference_and_is_zero_wide_for_a_constant_one() -> None:
    sys.path.insert(0, str(BENCH))
    import numpy as np
    from compare import paired_interval

    lo, hi = paired_interval(np.full((30, 3), 0.1))
    assert np.allclose(lo, 0.1) and np.allclose(hi, 0.1)
    difference = np.random.default_rng(0).normal(0.05, 0.2, size=(200, 1))
    lo, hi = paired_interval(difference)
    assert lo[0] < difference.mean() < hi[0] and 0.03 < hi[0] - lo[0] < 0.08


def test_what_each_kind_of_error_loses_adds_up_to_what_the_mean_lacks() -> None:
    sys.path.insert(0, str(BENCH))
    import numpy as np
    from eval_beats import error_kinds

    ours = [{"beat_f": 1.0, "starts_on_bars": 1.0, "error_kind": "right"},
            {"beat_f": 0.98, "starts_on_bars": 0.0, "error_kind": "bar phase flipped"},
            {"beat_f": 0.02, "starts_on_bars": 0.1, "error_kind": "off-beat"},
            {"beat_f": 0.03, "starts_on_bars": 0.4, "error_kind": "off-beat"},
            {"beat_f": 0.9, "error_kind": "meter"},  # too short for a segment
            {"error": "no steady beat", "beat_f": 0.0, "starts_on_bars": 0.0},
            {"no_beat": 1.0}]  # a sound without a beat is not a song to score
    kinds = error_kinds([{"ours": o} for o in ours])
    assert list(kinds) == ["right", "off-beat", "meter", "bar phase flipped", "refused"]
    assert kinds["off-beat"]["songs"] == 2 and kinds["off-beat"]["beat_f_lost"] == pytest.approx(1.95 / 6, abs=1e-3)
    for metric in ("beat_f", "starts_on_bars"):
        values = [o[metric] for o in ours if metric in o]
        assert sum(k[f"{metric}_lost"] for k in kinds.values()) == pytest.approx(1.0 - np.mean(values), abs=3e-3)


def test_a_fold_is_the_training_songs_of_that_fold_and_never_a_validation_song(tmp_path: Path) -> None:
    import argparse
    from dataclasses import asdict

    sys.path.insert(0, str(BENCH))
    from eval_beats import _songs

    from music_analyzer.corpus.build import Item
    from music_analyzer.corpus.split import is_validation, training_fold
    from music_analyzer.corpus.truth import Truth

    entries = []
    for k in range(60):
        origin = f"stdlib/groove{k}"
        (tmp_path / f"s{k}.json").write_text(json.dumps(Truth(beats=[0.0, 0.5], downbeats=[0.0], beats_per_bar=2).to_dict()))
        entries.append(asdict(Item(id=f"s{k}", source="mma", origin=origin, part="dev", seed=0, synth="fluidr3", effect="clean",
                                   audio=f"s{k}.wav", truth=f"s{k}.json")))
    (tmp_path / "manifest.json").write_text(json.dumps(entries))
    origins = {e["id"]: e["origin"] for e in entries}
    chosen = {}
    for fold in (0, 1):
        args = argparse.Namespace(corpus=tmp_path, part="dev", validation=False, every=1, limit=None, fold=fold, folds=2)
        chosen[fold] = {name for name, *_ in _songs(args, tmp_path)}
        assert chosen[fold] and all(training_fold(origins[n], 2) == fold and not is_validation(origins[n]) for n in chosen[fold])
    validation = {e["id"] for e in entries if is_validation(e["origin"])}
    assert validation and chosen[0] | chosen[1] | validation == set(origins) and not chosen[0] & chosen[1]


def test_the_bar_comparison_of_a_fold_takes_its_own_beat_network_and_baseline(tmp_path: Path) -> None:
    from music_analyzer.beat_network import model_paths

    beat, bar = model_paths("beat"), model_paths("bar")
    refused = {
        ("--fold", "0", "--baseline", str(bar[0])): "--fold needs --beat-model and --baseline",
        ("--fold", "0", "--validation", "--beat-model", str(beat[0]), "--baseline", str(bar[0])): "--part dev, without --validation",
        ("--fold", "2", "--beat-model", str(beat[0]), "--baseline", str(bar[0])): "--folds 2, --fold 2",
        ("--part", "own", "--beat-model", str(bar[0])): "--beat-model: not a beat network (it has 1 outputs, not 2)",
        ("--part", "own", "--baseline", str(beat[0])): "--baseline: not a bar network (it has 2 outputs, not 1)",
    }
    for arguments, message in refused.items():
        result = _eval_bars("--corpus", str(tmp_path), *arguments)
        assert result.returncode == 2 and message in result.stderr and "Traceback" not in result.stderr, (arguments, result.stderr)

    # on a real song: the shipped networks given as --beat-model and --baseline score as the default does
    common = ("--part", "own", "--limit", "1", "--cache", str(tmp_path / "cache"))
    default = _eval_bars(*common, "--candidate", f"first={bar[0]}")
    given = _eval_bars(*common, "--beat-model", ",".join(map(str, beat)), "--wide-beat-model", ",".join(map(str, model_paths("wide_beat"))),
                       "--baseline", ",".join(map(str, bar)), "--candidate", f"first={bar[0]}")
    one_member = _eval_bars(*common, "--beat-model", str(beat[1]), "--baseline", ",".join(map(str, bar)))
    for result in (default, given, one_member):
        assert result.returncode == 0, result.stderr
    default_data, given_data = (json.loads(r.stdout.strip().splitlines()[-1]) for r in (default, given))
    assert given_data["mean"]["baseline"] == default_data["mean"]["shipped"]
    assert given_data["difference"]["first"] == default_data["difference"]["first"]
    assert len(list((tmp_path / "cache").glob("*.npz"))) == 2, "another beat network is another cache entry"


def test_pooled_folds_are_scored_as_one_set_of_songs(tmp_path: Path) -> None:
    def fold(songs: int, gain: float, names: tuple[str, str] = ("baseline", "new")) -> dict:
        rows = [{"song": f"s{k}", "source": "mma", names[0]: {"downbeat_f": 0.5, "meter": 1.0, "starts_on_bars": 0.5},
                 names[1]: {"downbeat_f": 0.5 + gain, "meter": 1.0, "starts_on_bars": 0.5}} for k in range(songs)]
        return {"reference": names[0], "mean": {n: {} for n in names}, "rows": rows}

    paths = []
    for k, (songs, gain) in enumerate([(10, 0.1), (30, -0.1)]):
        paths.append(tmp_path / f"fold{k}.json")
        paths[-1].write_text(json.dumps(fold(songs, gain)))
    result = _eval_bars("--pool", *map(str, paths))
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout.strip().splitlines()[-1])
    assert data["songs"] == 40 and data["reference"] == "baseline"
    assert data["difference"]["new"]["downbeat_f"][0] == -0.05, "each song counts once, whichever fold it is in"
    (tmp_path / "other.json").write_text(json.dumps(fold(5, 0.0, ("baseline", "other"))))
    (tmp_path / "broken.json").write_text("{")
    mismatched = _eval_bars("--pool", str(paths[0]), str(tmp_path / "other.json"))
    assert mismatched.returncode == 2 and "compares baseline, other, the files before it baseline, new" in mismatched.stderr
    broken = _eval_bars("--pool", str(tmp_path / "broken.json"))
    assert broken.returncode == 2 and f"--pool: {tmp_path / 'broken.json'}: not a result written by eval_bars.py --json" in broken.stderr
    assert "Traceback" not in mismatched.stderr + broken.stderr


def test_pooled_beat_folds_are_scored_as_one_set_of_songs_beside_a_baseline_of_one_file_a_fold(tmp_path: Path) -> None:
    def fold(first: int, songs: int, beat_f: float) -> dict:
        rows = [{"song": f"s{k}", "source": "mma", "meter_true": 4,
                 "ours": {"beat_f": beat_f, "cmlt": beat_f, "amlt": 1.0, "downbeat_f": 0.5, "meter": 1.0, "starts_on_bars": 0.5,
                          "error_kind": "right"}} for k in range(first, first + songs)]
        return {"benchmark": "beat_evaluation", "mean": {"ours": {}}, "rows": rows}

    def write(name: str, data: dict) -> str:
        (tmp_path / name).write_text(json.dumps(data))
        return str(tmp_path / name)

    folds = [write("new0.json", fold(0, 10, 1.0)), write("new1.json", fold(10, 30, 0.6))]
    bases = [write("base0.json", fold(0, 10, 0.8)), write("base1.json", fold(10, 30, 0.8))]
    result = _eval_beats("--pool", *folds, "--baseline", *bases)
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout.strip().splitlines()[-1])
    assert data["songs"] == 40 and data["mean"]["ours"]["beat_f"] == 0.7, "each song counts once, whichever fold it is in"
    against = data["against_baseline"]
    assert against["songs"] == 40 and against["difference"]["beat_f"][0] == -0.1
    assert against["songs_better"]["beat_f"] == 10 and against["songs_worse"]["beat_f"] == 30
    twice = _eval_beats("--pool", folds[0], folds[0])
    assert twice.returncode == 2 and f"--pool: {folds[0]} scores s0 (and 9 more) again" in twice.stderr
    bars = write("bars.json", {"benchmark": "bar_evaluation", "rows": []})
    other = _eval_beats("--pool", folds[0], "--baseline", bars)
    assert other.returncode == 2 and f"--baseline: {bars}: not a result written by eval_beats.py --json" in other.stderr
    assert "Traceback" not in twice.stderr + other.stderr


def test_the_dance_evaluation_refuses_a_bad_alignment_term_and_a_missing_corpus(tmp_path: Path) -> None:
    bad = subprocess.run([sys.executable, str(BENCH / "eval_dance.py"), "--alignment-term", "0.5,2"], capture_output=True,
                         text=True, timeout=120)
    assert bad.returncode == 2 and "--alignment-term: expected X[,F[,M]]" in bad.stderr and "'0.5,2'" in bad.stderr, bad.stderr
    missing = subprocess.run([sys.executable, str(BENCH / "eval_dance.py"), "--corpus", str(tmp_path)], capture_output=True,
                             text=True, timeout=120)
    assert missing.returncode == 2 and f"--corpus: {tmp_path}/manifest.json: no corpus here" in missing.stderr, missing.stderr
    assert "Traceback" not in bad.stderr + missing.stderr


def test_the_dance_evaluation_compares_a_run_with_an_earlier_one_song_by_song(tmp_path: Path) -> None:
    sys.path.insert(0, str(BENCH))
    import eval_dance

    def row(song: str, true_bas: float, fell: bool = False) -> dict:
        measured = {m: 0.5 for m in eval_dance.METRICS}
        return {"song": song, "term": {**measured, "true_bas": true_bas, "fell": fell, "criteria": {c: 0.5 for c in eval_dance.CRITERIA}}}

    baseline = {r["song"]: r["term"] for r in [row("a", 0.5), row("b", 0.6), row("gone", 0.9)]}
    result: dict = {}
    lines = eval_dance.against_baseline([row("a", 0.9), row("b", 0.6, fell=True), row("new", 0.1)], "term", baseline, result)
    against = result["against_baseline"]
    assert against["songs"] == 2, "only the songs both runs danced"
    assert against["difference"]["true_bas"][0] == 0.2 and against["difference"]["C intensity"][0] == 0.0
    assert against["fell"] == 1 and "| songs up / down by more than 0.05 true bas | 1 / 0 |" in lines
    # a run of an earlier version, without the precision: no difference is made up for it
    earlier = {song: {k: v for k, v in term.items() if k != "true_precision"} for song, term in baseline.items()}
    eval_dance.against_baseline([row("a", 0.9)], "term", earlier, result)
    assert "true_precision" not in result["against_baseline"]["difference"]
    assert result["against_baseline"]["difference"]["true_bas"][0] == 0.4
    broken = tmp_path / "broken.json"
    broken.write_text('{"mean": {}}')
    bad = subprocess.run([sys.executable, str(BENCH / "eval_dance.py"), "--baseline", str(broken)], capture_output=True, text=True, timeout=120)
    assert bad.returncode == 2 and f"--baseline {broken}: not the --json of bench/eval_dance.py" in bad.stderr, bad.stderr
    nowhere = subprocess.run([sys.executable, str(BENCH / "eval_dance.py"), "--clips", str(tmp_path / "none")], capture_output=True,
                             text=True, timeout=120)
    assert nowhere.returncode == 2 and f"--clips: {tmp_path / 'none'}: clip library folder does not exist" in nowhere.stderr, nowhere.stderr
    assert "Traceback" not in bad.stderr + nowhere.stderr
