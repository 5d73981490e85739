"""Train the melody's meter model (music_analyzer.melody_meter): 2, 3 or 4 beats a bar for a
melody alone the bar network decodes in two, from the rhythm of its transcribed notes.

    .venv/bin/python scripts/train_meter_model.py --corpus corpus --out src/music_analyzer/music_analyzer/models/melody_meter.npz

The songs are the development part of a built evaluation corpus (python -m music_analyzer.corpus
build --out corpus) but the validation files (corpus.split.is_validation, whose songs pick
melody_meter.THRESHOLD), heard as the tracker hears them: the beats decoded, the bar network's
meter, the transcribed notes. A song trains the model when it is a melody alone decoded in two,
its decoded beats are the notated ones (four in five within a fifth of a beat of a true beat,
as many true beats as decoded ones within a tenth) and its true meter is 2, 3 or 4. A
scikit-learn logistic regression (classes weighted to balance, C 1) over standardised
melody_meter.rhythm_features learns the meter; the standardisation and weights are written
for numpy inference. The run then prints, on the validation songs decoded in two, how many
meters the model's choice puts right and how many wrong. Deterministic: songs in manifest
order, and the solver (lbfgs) has no randomness. The features are what the shipped networks
and the melody's transcription make of the songs, so the model is retrained after any of them
changes.
"""

from __future__ import annotations

import argparse
import sys
import time
from multiprocessing import Pool
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src" / "music_analyzer"))

from music_analyzer import beats as tracker  # noqa: E402
from music_analyzer.audio import ANALYSIS_SR, load_audio  # noqa: E402
from music_analyzer.corpus.build import load  # noqa: E402
from music_analyzer.corpus.split import is_validation  # noqa: E402
from music_analyzer.corpus.truth import Truth  # noqa: E402
from music_analyzer.dbn import BarDecoder  # noqa: E402
from music_analyzer.melody_meter import DECODED, MIN_BEATS, MeterModel, rhythm_features  # noqa: E402

METERS = (2, 3, 4)


def on_the_notated_beat(beats: np.ndarray, truth: Truth) -> bool:
    """Whether decoded ``beats`` (s) are the true ones: most on a true beat, at the same level.
    Stricter than corpus.score.error_kind's beats right: as many beats as the truth's, so that a
    song whose beats drop out for a stretch does not teach the model its rhythm."""
    period = float(np.median(np.diff(beats)))
    inside = beats[(beats >= truth.beats[0] - period / 2) & (beats <= truth.beats[-1] + period / 2)]
    if inside.size < MIN_BEATS:
        return False
    distance = np.abs(truth.beats[None, :] - inside[:, None]).min(axis=1)
    true_count = np.sum((truth.beats >= inside[0] - period / 2) & (truth.beats <= inside[-1] + period / 2))
    return bool(np.mean(distance < 0.2 * period) >= 0.8 and abs(true_count / inside.size - 1.0) <= 0.1)


def heard(job: tuple[Path, str, Truth]) -> tuple[np.ndarray, int, bool] | None:
    """(rhythm features, true meter, on the notated beat) of a melody alone decoded in two."""
    corpus, audio, truth = job
    act = tracker.activations(load_audio(corpus / audio, ANALYSIS_SR), ANALYSIS_SR)
    if act.notes is None or not act.notes.melody_alone or truth.beats.size < 4:
        return None
    frames = tracker.beat_frames(act)
    if frames.size < MIN_BEATS or BarDecoder().decode(tracker.bar_line_probabilities(act, frames)).beats_per_bar != DECODED:
        return None
    beats = frames / tracker.FPS
    return rhythm_features(act.notes.onsets, act.notes.pitches, beats), truth.beats_per_bar, on_the_notated_beat(beats, truth)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--corpus", type=Path, required=True, help="a built evaluation corpus")
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--jobs", type=int, default=2, help="processes hearing the songs")
    args = parser.parse_args()
    if args.jobs < 1:
        parser.error(f"--jobs takes 1 or more, got {args.jobs}")
    from sklearn.linear_model import LogisticRegression
    from sklearn.preprocessing import StandardScaler

    started = time.time()
    try:
        songs = load(args.corpus, "dev")
    except FileNotFoundError as error:
        parser.error(f"--corpus: {error}")
    with Pool(args.jobs) as pool:
        found = pool.map(heard, [(args.corpus, item.audio, truth) for item, truth in songs], chunksize=4)
    train = [f for (item, _), f in zip(songs, found) if f is not None and not is_validation(item.origin)
             and f[2] and f[1] in METERS]
    validation = [f for (item, _), f in zip(songs, found) if f is not None and is_validation(item.origin)]
    if len({f[1] for f in train}) < 2:
        parser.error(f"--corpus {args.corpus}: {len(train)} training songs that are a melody alone decoded in two, "
                     "not two meters of them to learn from (a corpus built with python -m music_analyzer.corpus build?)")
    x = np.array([f[0] for f in train])
    y = np.array([f[1] for f in train])
    scaler = StandardScaler().fit(x)
    regression = LogisticRegression(C=1.0, class_weight="balanced", max_iter=5000).fit(scaler.transform(x), y)
    model = MeterModel(mean=scaler.mean_, scale=scaler.scale_, coef=regression.coef_, intercept=regression.intercept_,
                       meters=regression.classes_.astype(int))
    args.out.parent.mkdir(parents=True, exist_ok=True)
    model.save(args.out, recipe=f"scripts/train_meter_model.py --corpus {args.corpus}",
               songs=" ".join(f"{m}:{int(np.sum(y == m))}" for m in METERS))
    model = MeterModel.load(args.out)
    right = wrong = 0
    for features, meter, _ in validation:
        chosen = model.choose(features, DECODED)
        right += chosen != DECODED and chosen == meter
        wrong += chosen != DECODED and meter == DECODED
    print(f"{len(train)} training songs ({', '.join(f'{m} beats: {int(np.sum(y == m))}' for m in METERS)}); "
          f"validation songs decoded in two: {len(validation)}, {right} put right, {wrong} put wrong; "
          f"{time.time() - started:.0f} s; wrote {args.out}")


if __name__ == "__main__":
    main()
