"""Train the melody model (music_analyzer.melody): where in the bar each note of a tune falls, from
the scores of the development side's folk tunes (music21's corpus; no audio, no corpus build).

    .venv/bin/python scripts/train_melody_model.py --out src/music_analyzer/music_analyzer/models/melody_mlp.npz

Every tune file of the development side of the corpus split (corpus.build.folk_files) but the
validation ones (corpus.split.is_validation, the files whose renderings pick the melody's
settings in music_analyzer.melody) gives up to --tunes-per-file tunes (eight, as the corpus
reads a file: corpus.folk.TUNES_PER_FILE). Each note's class comes from its
tune's bar lines and notated beats (a pickup counted back from the first bar line, as the
corpus's truth is): BAR_LINE, BEAT or BETWEEN. Its features are melody.note_features of the
exact onsets (in notated beats) and pitches. A scikit-learn MLP (one hidden layer of 64,
early stopping on a tenth of the notes) over standardised features learns the classes; the
weights, the standardisation and the classes' shares are written for numpy inference. The run
prints, on the validation files' tunes, how often the true bar phase (and the true beat phase
against the grid half a beat off) scores highest under the model. Deterministic for a --seed:
the tunes are read in file order and scikit-learn's solver is seeded.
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

from music_analyzer.corpus import folk  # noqa: E402
from music_analyzer.corpus.build import folk_files, folk_unit  # noqa: E402
from music_analyzer.corpus.split import is_validation  # noqa: E402
from music_analyzer.melody import BAR_LINE, BEAT, BETWEEN, MelodyModel, note_features, shift_scores  # noqa: E402


def _read(job: tuple[Path, int]) -> list[folk.Tune]:
    path, limit = job
    return folk.read_tunes(path, limit=limit)


def note_classes(tune: folk.Tune) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(onsets in notated beats, MIDI pitches, classes) of a tune's notes."""
    full = max(b[1] for b in tune.bars)
    bar_lines = np.array([b[0] for b in tune.bars if b[1] >= full / 2])  # a short bar after a repeat is a pickup
    onsets = np.array([n[0] for n in tune.notes])
    k = np.searchsorted(bar_lines, onsets + 1e-6) - 1
    since = np.where(k >= 0, onsets - bar_lines[np.maximum(k, 0)], bar_lines[0] - onsets)
    in_beats = since / tune.beat_length
    on_beat = np.abs(in_beats - np.round(in_beats)) < 1e-3
    classes = np.where((k >= 0) & (np.abs(since) < 1e-3), BAR_LINE, np.where(on_beat, BEAT, BETWEEN))
    return onsets / tune.beat_length, np.array([n[2] for n in tune.notes]), classes


def phase_checks(model: MelodyModel, tunes: list[folk.Tune]) -> dict[str, float]:
    """On each tune: does its true bar phase score above the other phases of its meter, and its
    true beat grid above the grid half a beat off (in any bar phase)?"""
    bar_right = beat_right = 0
    for tune in tunes:
        onsets, pitches, _ = note_classes(tune)
        ratio = model.log_likelihood_ratio(note_features(onsets, pitches))
        m = tune.beats_per_bar
        first = min(b[0] for b in tune.bars if b[1] >= max(c[1] for c in tune.bars) / 2) / tune.beat_length
        beats = np.arange(first - 8 * m, onsets[-1] + 8 * m, 1.0)
        positions = np.round(beats - first).astype(int) % m
        scores = shift_scores(ratio, onsets, beats, positions, m)
        bar_right += bool(np.all(scores[1:] < scores[0]))
        beat_right += bool(scores[0] > shift_scores(ratio, onsets, beats + 0.5, positions, m).max())
    return {"tunes": len(tunes), "bar_phase_right": round(bar_right / max(len(tunes), 1), 3),
            "beat_phase_right": round(beat_right / max(len(tunes), 1), 3)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--hidden", type=int, default=64, help="units of the hidden layer (default 64, the shipped model's)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--jobs", type=int, default=2, help="processes reading the scores")
    parser.add_argument("--tunes-per-file", type=int, default=folk.TUNES_PER_FILE,
                        help=f"tunes read from each file (default {folk.TUNES_PER_FILE}; an O'Neill's or Essen file holds dozens)")
    args = parser.parse_args()
    if min(args.hidden, args.jobs, args.tunes_per_file) < 1:
        parser.error(f"--hidden, --jobs and --tunes-per-file take 1 or more, got {args.hidden}, {args.jobs} and {args.tunes_per_file}")
    from sklearn.neural_network import MLPClassifier
    from sklearn.preprocessing import StandardScaler

    started = time.time()
    files = folk_files("dev")
    with Pool(args.jobs) as pool:
        per_file = pool.map(_read, [(f, args.tunes_per_file) for f in files], chunksize=4)
    train = [t for f, tunes in zip(files, per_file) if not is_validation(folk_unit(f)) for t in tunes]
    validation = [t for f, tunes in zip(files, per_file) if is_validation(folk_unit(f)) for t in tunes]
    print(f"{len(files)} files: {len(train)} training tunes, {len(validation)} validation tunes ({time.time() - started:.0f} s)",
          flush=True)
    parts = [note_classes(t) for t in train]
    x = np.concatenate([note_features(o, p) for o, p, _ in parts])
    y = np.concatenate([c for _, _, c in parts])
    scaler = StandardScaler().fit(x)
    mlp = MLPClassifier((args.hidden,), max_iter=200, early_stopping=True, random_state=args.seed)
    mlp.fit(scaler.transform(x), y)
    prior = np.bincount(y, minlength=3) / y.size
    model = MelodyModel(mean=scaler.mean_.astype(np.float32), scale=scaler.scale_.astype(np.float32),
                        weights=tuple(w.astype(np.float32) for w in mlp.coefs_),
                        biases=tuple(b.astype(np.float32) for b in mlp.intercepts_), prior=prior)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    model.save(args.out, recipe=f"scripts/train_melody_model.py --hidden {args.hidden} --seed {args.seed} --tunes-per-file {args.tunes_per_file}",
               notes=str(y.size), tunes=str(len(train)))
    checks = phase_checks(MelodyModel.load(args.out), validation)
    print(f"{y.size} notes, {mlp.n_iter_} epochs; validation tunes: {checks}; {time.time() - started:.0f} s; wrote {args.out}")


if __name__ == "__main__":
    main()
