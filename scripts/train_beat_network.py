"""Train the beat network (a frame's beat and bar line) or the bar network (a beat's bar line,
from beat-synchronous features) on the development part of the evaluation corpus.

    make train-env
    .venv/bin/python -m music_analyzer.corpus build --out corpus --part dev
    .venv-train/bin/python scripts/train_beat_network.py --corpus corpus --network beat --out src/music_analyzer/music_analyzer/models/beat_tcn.npz
    .venv-train/bin/python scripts/train_beat_network.py --corpus corpus --network beat --seed 0 --out src/music_analyzer/music_analyzer/models/beat_tcn.1.npz
    .venv-train/bin/python scripts/train_beat_network.py --corpus corpus --network beat --seed 1 --out src/music_analyzer/music_analyzer/models/beat_tcn.2.npz
    .venv-train/bin/python scripts/train_beat_network.py --corpus corpus --network beat --causal --out src/music_analyzer/music_analyzer/models/beat_tcn_causal.npz
    .venv-train/bin/python scripts/train_beat_network.py --corpus corpus --network beat --channels 48 --flush-denormal --seed 0 --out src/music_analyzer/music_analyzer/models/wide_beat_tcn.npz
    .venv-train/bin/python scripts/train_beat_network.py --corpus corpus --network beat --channels 48 --flush-denormal --seed 1 --out src/music_analyzer/music_analyzer/models/wide_beat_tcn.1.npz
    .venv-train/bin/python scripts/train_beat_network.py --corpus corpus --network bar --beat-model src/music_analyzer/music_analyzer/models/beat_tcn.npz --out src/music_analyzer/music_analyzer/models/bar_tcn.npz
    .venv-train/bin/python scripts/train_beat_network.py --corpus corpus --network bar --causal --no-rhythm --out src/music_analyzer/music_analyzer/models/bar_tcn_causal.npz
    for n in 1 2 3 4; do .venv-train/bin/python scripts/train_beat_network.py --corpus corpus --network bar --beat-model src/music_analyzer/music_analyzer/models/beat_tcn.npz --seed $n --out src/music_analyzer/music_analyzer/models/bar_tcn.$n.npz; done
    for n in 1 2 3 4; do .venv-train/bin/python scripts/train_beat_network.py --corpus corpus --network bar --causal --no-rhythm --seed $n --out src/music_analyzer/music_analyzer/models/bar_tcn_causal.$n.npz; done

The bar network is trained on the beat network's outputs: train the beat network first (the
shipped bar members read its first member's, ``--beat-model .../beat_tcn.npz``). The wide beat
network (48 channels; the tracker decodes the beats from it, and the bar features read the beat
network's probabilities at those beats) is a beat network trained with ``--channels 48``. The shipped
beat_tcn.npz comes from the first line on an earlier, smaller build of the corpus (930 training
songs). The shipped weights learnt the Blupi songs' truth on the files' own grid, a tenth of a
beat before six files' notes (corpus.blupi.played_after_grid moves it onto them); on that truth
this build's first line gives beat_tcn.1.npz's weights, and on the truth as it builds it gives
other weights, no better on the validation songs (src/music_analyzer/README.md, "blupi"). A
network's members (``<name>.npz`` and ``<name>.<n>.npz``, beat_network.model_paths) differ in
--seed (initial weights, sampling, augmentation); the tracker averages them.

The frame features of each song, and a bar network's beat-synchronous features (named by the
beat networks and the feature code they come from), are kept in --cache: a second training skips
the beat network's pass.

Reads only the ``dev`` part (the held-out part is for the evaluation alone); a seventh of it,
chosen by a hash of each song's source unit, is the validation set that picks the epoch.
Stacking: beat networks trained with ``--folds N --leave-out k`` (k = 0 .. N-1) each miss one fold
of the training songs; a bar network trained with ``--stack`` (those N networks in fold order)
reads each training song's frame probabilities from the one that did not learn it, as new songs'
are at analysis (a beat network is surer of the songs it was trained on). Cross-validation: bar
networks trained with ``--folds N --leave-out k --beat-model <the beat network without fold k>``
are compared on fold k by bench/eval_bars.py --folds N --fold k, several hundred songs a fold
instead of the 210 validation songs.
Features come from ``music_analyzer.beat_features`` (numpy, the same function the tracker
runs), so the training venv needs the workspace on its path (this script adds it). Targets:
1 on the frame of a beat (bar line), 0.5 on its two neighbours; positive frames weigh
POS_WEIGHT, and the network's outputs are mapped back to probabilities at inference. With
--tempo-loss the beat network learns, besides, each chunk's tempo (tempo_target: a class a BPM) from
the mean of its last layer over the chunk, a training aid only (export leaves the tempo head out).
Chunks are drawn from the training songs in proportion to their length; with --tempo-balance S
a song's share is divided by the share of the training songs at its tempo to the power S
(tempo_balanced), so that grooves drawn fast and slow ballads are heard more often.
Augmentation:
time stretch of the features by 0.75-1.33 (the targets stretched with them; --stretch LOW,HIGH), band shifts, band masks;
the bar network's chunks: a key change, and with --frame-network-noise, noise on the frame network's
probabilities (on the songs it was trained on it is surer of its bar lines than on new ones).
Deterministic for a given seed and --threads on one machine (torch's CPU kernels): two runs of
the wide beat network's seed-1 line here give the same losses (six epochs of the first twelve
compared, to four places). They do not give the shipped wide_beat_tcn.1.npz's weights (best
validation loss 0.3948 against its 0.3934), but a network that tracks the validation songs
alike: in its place, beat F -0.000 [-0.001, +0.000], AMLt +0.001 [+0.000, +0.002], starts on
bars +0.008 [-0.003, +0.024] (bench/eval_beats.py --part dev --validation --wide-beat-model ...
--baseline, against the shipped members).
"""

from __future__ import annotations

import argparse
import functools
import hashlib
import json
import math
import os
import sys
import time
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from dataclasses import asdict, astuple
from pathlib import Path
from typing import BinaryIO

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT / "src" / "music_analyzer")]

from music_analyzer.audio import ANALYSIS_SR, load_audio  # noqa: E402
from music_analyzer.bar_features import PROBABILITY_ROWS, SHIPPED, BarLayout  # noqa: E402
from music_analyzer.beat_features import FPS, N_FEATURES, N_MELS, beat_features  # noqa: E402
from music_analyzer.beat_network import model_paths  # noqa: E402
from music_analyzer.corpus.split import fold_error, is_validation, training_fold  # noqa: E402

CHANNELS, KERNEL, BLOCKS = 32, 5, 10
CHUNK = 1500  # frames (30 s)
POS_WEIGHT = (3.0, 8.0)  # beat, bar line: rare frames weigh more; the tracker undoes it (beat_network.py)
EPOCHS = {"beat": 40, "bar": 150}
BAR = {"kernel": 3, "blocks": 5, "chunk": 256, "pos_weight": (2.0,)}  # the bar network: a step is a beat
STRETCH = (0.75, 1.33)  # a training chunk's time stretch: 0.75 to 1.33 times as long, its tempo as much faster or slower
TEMPO_CLASSES = 300  # --tempo-loss: one class a BPM, 0-299 (Boeck, Davies and Knees 2019)
TEMPO_SMOOTHING = np.array([0.25, 0.5, 1.0, 0.5, 0.25]) / 2.5  # the neighbouring BPMs share the target


def _write_whole(path: Path, write: Callable[[BinaryIO], None]) -> None:
    """``write`` into a file of this process, then renamed to ``path``: trainings running side by
    side share the cache and never read a file half written."""
    partial = path.with_name(f"{path.name}.{os.getpid()}.part")
    with partial.open("wb") as f:
        write(f)
    partial.replace(path)


def _features(args: tuple[Path, Path]) -> str:
    audio, cache = args
    if not cache.is_file():
        values = beat_features(load_audio(audio, ANALYSIS_SR), ANALYSIS_SR).values
        _write_whole(cache, lambda f: np.savez(f, features=values))
    return str(cache)


def prepare(corpus: Path, cache_dir: Path, jobs: int) -> list[tuple[str, Path]]:
    """(cache file, truth file) of every dev song; the features are computed once (the cache holds
    only them, so a corrected truth needs no new features)."""
    cache_dir.mkdir(parents=True, exist_ok=True)
    work, truths = [], []
    for truth in sorted((corpus / "dev").glob("*.json")):
        audio = next((p for p in (truth.with_suffix(".wav"), truth.with_suffix(".mp3")) if p.is_file()), None)
        if audio is not None:
            work.append((audio, cache_dir / f"{truth.stem}.npz"))
            truths.append(truth)
    with ProcessPoolExecutor(max_workers=jobs) as pool:
        files = list(pool.map(_features, work, chunksize=4))
    return list(zip(files, truths))


def targets(frames: int, times: np.ndarray) -> np.ndarray:
    target = np.zeros(frames, dtype=np.float32)
    index = np.round(times).astype(int)
    index = index[(index >= 0) & (index < frames)]
    for offset, value in ((-1, 0.5), (1, 0.5), (0, 1.0)):
        near = np.clip(index + offset, 0, frames - 1)
        target[near] = np.maximum(target[near], value)
    return target


def tempo_target(beats: np.ndarray, start: int, frames: int) -> np.ndarray:
    """The tempo classes' target for the chunk of ``frames`` frames from ``start``: the median
    beat interval of its beats (frame times) as BPM, smoothed over the neighbouring classes; all
    zeros (no tempo to learn) where the chunk holds fewer than three beats."""
    target = np.zeros(TEMPO_CLASSES, dtype=np.float32)
    inside = beats[(beats >= start) & (beats < start + frames)]
    if inside.size < 3:
        return target
    bpm = int(round(60.0 * FPS / float(np.median(np.diff(inside)))))
    half = TEMPO_SMOOTHING.size // 2
    for offset, value in zip(range(-half, half + 1), TEMPO_SMOOTHING):
        if 0 <= bpm + offset < TEMPO_CLASSES:
            target[bpm + offset] = value
    return target


def build_model(causal: bool, inputs: int = N_FEATURES, outputs: int = 2, kernel: int = KERNEL, blocks: int = BLOCKS,  # noqa: ANN201 - torch is imported here only
                seed: int = 0, dropout: float = 0.2, tempo_classes: int = 0, channels: int = CHANNELS):
    import torch
    from torch import nn

    class Conv(nn.Module):
        def __init__(self, cin: int, cout: int, kernel: int, dilation: int = 1) -> None:
            super().__init__()
            self.conv = nn.Conv1d(cin, cout, kernel, dilation=dilation)
            self.reach = dilation * (kernel - 1)

        def forward(self, x):  # noqa: ANN001, ANN202
            left = self.reach if causal else self.reach // 2
            return self.conv(nn.functional.pad(x, (left, self.reach - left)))

    class Network(nn.Module):
        def __init__(self) -> None:
            super().__init__()
            self.front = Conv(inputs, channels, 3)
            self.convs = nn.ModuleList([Conv(channels, channels, kernel, 2**i) for i in range(blocks)])
            self.mixes = nn.ModuleList([Conv(channels, channels, 1) for _ in range(blocks)])
            self.head = Conv(channels, outputs, 1)
            self.drop = nn.Dropout1d(dropout)
            # a training aid only: export() leaves it out, and the tracker never runs it
            self.tempo = nn.Linear(channels, tempo_classes) if tempo_classes else None

        def trunk(self, x):  # noqa: ANN001, ANN202
            x = nn.functional.elu(self.front(x))
            for conv, mix in zip(self.convs, self.mixes):
                x = x + mix(self.drop(nn.functional.elu(conv(x))))
            return nn.functional.elu(x)

        def forward(self, x):  # noqa: ANN001, ANN202
            return self.head(self.trunk(x))

        def with_tempo(self, x, mask):  # noqa: ANN001, ANN202
            """The frames' logits and the chunk's tempo logits, from the trunk's mean over the unmasked frames."""
            trunk = self.trunk(x)
            pooled = (trunk * mask).sum(dim=2) / mask.sum(dim=2).clamp(min=1.0)
            return self.head(trunk), self.tempo(pooled)

    torch.manual_seed(seed)  # the members of an ensemble start apart
    return Network()


def export(model, mean: np.ndarray, std: np.ndarray, causal: bool, out: Path, info: dict,  # noqa: ANN001
           pos_weight: tuple[float, ...] = POS_WEIGHT) -> None:
    arrays = {"mean": mean.astype(np.float32), "std": std.astype(np.float32), "causal": np.array(causal),
              "n_blocks": np.array(len(model.convs)), "pos_weight": np.array(pos_weight), "front.weight": model.front.conv.weight.detach().numpy(),
              "front.bias": model.front.conv.bias.detach().numpy(), "head.weight": model.head.conv.weight.detach().numpy(),
              "head.bias": model.head.conv.bias.detach().numpy(), "info": np.array(json.dumps(info))}
    for i, (conv, mix) in enumerate(zip(model.convs, model.mixes)):
        arrays[f"block{i}.conv.weight"] = conv.conv.weight.detach().numpy()
        arrays[f"block{i}.conv.bias"] = conv.conv.bias.detach().numpy()
        arrays[f"block{i}.dilation"] = np.array(2**i)
        arrays[f"block{i}.mix.weight"] = mix.conv.weight.detach().numpy()
        arrays[f"block{i}.mix.bias"] = mix.conv.bias.detach().numpy()
    out.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(out, **{k: (v.astype(np.float32) if v.dtype == np.float64 else v) for k, v in arrays.items()})


def sample(song: dict, rng: np.random.Generator, augment: bool,
           stretch_range: tuple[float, float] = STRETCH) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """A CHUNK-frame window of one song (features, targets, mask, tempo target), augmented: 6 in 10
    chunks stretched in time by a factor drawn log-uniformly from ``stretch_range``."""
    features, beats, downbeats = song["features"], song["beats"], song["downbeats"]
    if augment and rng.random() < 0.6:
        stretch = float(np.exp(rng.uniform(np.log(stretch_range[0]), np.log(stretch_range[1]))))
        frames = int(features.shape[1] * stretch)
        source = np.arange(frames) / stretch
        lo = np.clip(np.floor(source).astype(int), 0, features.shape[1] - 1)
        hi = np.clip(lo + 1, 0, features.shape[1] - 1)
        w = (source - lo)[None, :]
        features = features[:, lo] * (1 - w) + features[:, hi] * w
        beats, downbeats = beats * stretch, downbeats * stretch
    total = features.shape[1]
    start = int(rng.integers(0, max(1, total - CHUNK)))
    x = np.zeros((N_FEATURES, CHUNK), dtype=np.float32)
    mask = np.zeros(CHUNK, dtype=np.float32)
    piece = features[:, start: start + CHUNK]
    x[:, : piece.shape[1]] = piece
    mask[: piece.shape[1]] = 1.0
    y = np.stack([targets(CHUNK, beats - start), targets(CHUNK, downbeats - start)])
    tempo = tempo_target(beats, start, piece.shape[1])
    if augment:
        mel, rise, harmony = slice(0, N_MELS), slice(N_MELS, 2 * N_MELS), slice(2 * N_MELS, N_FEATURES)
        shift = int(rng.integers(-3, 4))
        if shift:
            for part in (mel, rise):
                x[part] = np.roll(x[part], shift, axis=0)
        transpose = int(rng.integers(-4, 5))  # a key change moves every semitone band alike
        if transpose:
            x[harmony] = np.roll(x[harmony], transpose, axis=0)
        if rng.random() < 0.5:
            width, at = int(rng.integers(2, 10)), int(rng.integers(0, N_MELS - 10))
            x[at: at + width] = 0.0
            x[N_MELS + at: N_MELS + at + width] = 0.0
    return x, y, mask, tempo


def bar_data(data: list[dict], beat_models: list[Path], layout: BarLayout = SHIPPED, cache_dir: Path | None = None,
             fold_models: list[Path] | None = None) -> list[dict]:
    """Each song as beat-synchronous features of its true beats (the rows of ``layout``) and the
    bar-line flag of each beat. With ``fold_models``, a training song of
    fold k reads the k-th beat network's outputs (one trained without fold k), and the validation
    songs ``beat_models``'. With ``cache_dir``, each song's bar features are kept there, named by
    the beat networks, the feature code, the rows and the beats they come from (the beat network's
    pass over the corpus is most of a bar network's training time)."""
    import music_analyzer.bar_features as feature_code
    from music_analyzer.beat_network import Ensemble

    # the code that computes the features is part of the name: an edited bar_features.py never reads old files
    code = Path(feature_code.__file__).read_bytes()
    networks: dict[tuple[Path, ...], tuple[Ensemble, str]] = {}

    def network_of(d: dict) -> tuple[Ensemble, str]:
        models = tuple(beat_models) if fold_models is None or d["val"] else (fold_models[d["fold"]],)
        if models not in networks:
            made_by = hashlib.sha1(b"".join(p.read_bytes() for p in models) + bytes(astuple(layout)) + code).hexdigest()[:12]
            networks[models] = (Ensemble.load(list(models)), made_by)
        return networks[models]

    out = []
    for d in data:
        beats = d["beats"][d["beats"] < d["features"].shape[1] - 1]
        if beats.size < 8:
            continue
        network, made_by = network_of(d)
        key = hashlib.sha1(made_by.encode() + beats.tobytes()).hexdigest()[:16]
        cached = cache_dir / f"{d['stem']}.bar-{key}.npy" if cache_dir is not None else None
        if cached is not None and cached.is_file():
            features = np.load(cached)
        else:
            beat, downbeat = network.activations(d["features"])
            features = feature_code.bar_features(d["features"], beat, downbeat, beats, layout)
            if cached is not None:
                _write_whole(cached, lambda f, x=features: np.save(f, x))
        flags = np.min(np.abs(beats[:, None] - d["downbeats"][None, :]), axis=1) < 0.5 if d["downbeats"].size else np.zeros(beats.size, bool)
        out.append({"features": features, "targets": flags[None, :].astype(np.float32), "val": d["val"]})
    return out


def sample_bar(song: dict, rng: np.random.Generator, augment: bool, chunk: int,
               frame_network_noise: float = 0.0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    features, targets = song["features"], song["targets"]
    start = int(rng.integers(0, max(1, features.shape[1] - chunk))) if augment else 0
    x = np.zeros((features.shape[0], chunk), dtype=np.float32)
    y = np.zeros((targets.shape[0], chunk), dtype=np.float32)
    mask = np.zeros(chunk, dtype=np.float32)
    piece = features[:, start: start + chunk]
    x[:, : piece.shape[1]] = piece
    y[:, : piece.shape[1]] = targets[:, start: start + chunk]
    mask[: piece.shape[1]] = 1.0
    if augment:  # a key change moves the chroma and the bass chroma alike
        k = int(rng.integers(0, 12))
        x[0:12], x[12:24] = np.roll(x[0:12], k, axis=0), np.roll(x[12:24], k, axis=0)
        if frame_network_noise:  # the frame network is surer on the songs it was trained on than on new ones
            x[PROBABILITY_ROWS] += rng.normal(0.0, frame_network_noise, size=x[PROBABILITY_ROWS].shape).astype(np.float32)
    return x, y, mask


def tempo_balanced(weights: np.ndarray, beats: list[np.ndarray], strength: float, bins_per_octave: int = 6) -> np.ndarray:
    """The songs' sampling ``weights`` (their lengths) divided by the share of the training frames
    at each song's tempo (median beat interval, in bins of a sixth of an octave) to the power
    ``strength``: at 1 every tempo bin is drawn as often, at 0 the weights are unchanged; songs
    without two beats keep their weight. Rare tempi (grooves drawn fast, slow ballads) are where the
    beat network's tempo level goes wrong."""
    bpm = np.array([60.0 * FPS / float(np.median(np.diff(b))) if b.size >= 2 else np.nan for b in beats])
    known = np.isfinite(bpm)
    if strength == 0 or not known.any():
        return weights / weights.sum()
    bins = np.floor(np.log2(bpm[known]) * bins_per_octave).astype(int)
    share = {b: weights[known][bins == b].sum() / weights[known].sum() for b in np.unique(bins)}
    out = weights.astype(float).copy()
    out[known] = weights[known] / np.array([share[b] for b in bins]) ** strength
    out[known] *= weights[known].sum() / out[known].sum()  # the songs without a tempo keep their share
    return out / out.sum()


def sampling_weights(train: list[dict], lengths: np.ndarray, tempo_balance: float = 0.0) -> np.ndarray:
    """Each training song's chance to give a chunk: its share of the training steps (``lengths``:
    frames, or beats for the bar network, whose songs carry no frame beats), with
    ``tempo_balance`` (the beat network's --tempo-balance) drawn by tempo_balanced."""
    if not tempo_balance:
        return lengths / lengths.sum()
    return tempo_balanced(lengths, [d["beats"] for d in train], tempo_balance)


def _stretch_range(text: str) -> tuple[float, float]:
    try:
        low, high = (float(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected LOW,HIGH such as 0.75,1.33, got {text!r}") from None
    if not 0.25 <= low <= 1.0 <= high <= 4.0:
        raise argparse.ArgumentTypeError(f"expected 0.25 <= LOW <= 1 <= HIGH <= 4, got {text!r}")
    return low, high


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--corpus", type=Path, required=True)
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--network", choices=("beat", "bar"), default="beat")
    parser.add_argument("--beat-model", type=Path, nargs="+",
                        help="with --network bar: the beat network (the members of an ensemble) whose outputs the bar "
                             "network reads (default: the shipped beat_tcn*.npz, or beat_tcn_causal*.npz with --causal)")
    parser.add_argument("--cache", type=Path, default=Path("/tmp/beat_features"))
    parser.add_argument("--causal", action="store_true")
    parser.add_argument("--no-rhythm", dest="rhythm", action="store_false",
                        help="with --network bar: the bar features without each beat's rhythm pattern (what the shipped causal one reads)")
    tonal = parser.add_mutually_exclusive_group()
    tonal.add_argument("--tonal", action="store_true",
                       help="with --network bar: the bar features with each beat's key agreement and chord rows besides "
                            "(bar_features; not with --causal or --no-rhythm: they read the whole song; the shipped members: without)")
    tonal.add_argument("--chords", action="store_true", help="with --network bar: as --tonal, with the chord rows alone")
    parser.add_argument("--frame-network-noise", type=float, default=0.0, metavar="SIGMA",
                        help="with --network bar: Gaussian noise of SIGMA standard deviations on the frame network's "
                             "probabilities in each training chunk (the shipped members: none)")
    parser.add_argument("--folds", type=int, default=1, metavar="N",
                        help="split the training songs into N folds by source unit (corpus.split.training_fold)")
    parser.add_argument("--leave-out", type=int, metavar="K",
                        help="with --folds: train without fold K (a beat network for the bar network's --stack; a bar "
                             "network to be scored on fold K, bench/eval_bars.py --fold K)")
    parser.add_argument("--stack", type=Path, nargs="+", metavar="MODEL",
                        help="with --network bar: N beat networks, the k-th trained with --folds N --leave-out k; each "
                             "training song reads the outputs of the one that did not learn it (the shipped members: none)")
    parser.add_argument("--epochs", type=int, help="default: 40 for the beat network, 150 for the bar network (the shipped ones)")
    parser.add_argument("--batch", type=int, default=8)
    parser.add_argument("--channels", type=int, default=CHANNELS, help=f"of every layer (default {CHANNELS}, the shipped members')")
    parser.add_argument("--dropout", type=float, default=0.2, help="of each residual block's channels")
    parser.add_argument("--weight-decay", type=float, default=1e-3, help="AdamW's")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--threads", type=int, default=2, help="torch's threads (one leaves a core for an evaluation)")
    parser.add_argument("--tempo-loss", type=float, default=0.0, metavar="WEIGHT",
                        help="the beat network also learns each chunk's tempo (a class a BPM, from the trunk's mean) with "
                             "this weight on its cross-entropy: multi-task learning as Boeck, Davies and Knees 2019; the "
                             "exported network has no tempo head (0: none, the shipped members)")
    parser.add_argument("--stretch", type=_stretch_range, default=STRETCH, metavar="LOW,HIGH",
                        help="the beat network's time stretch of a training chunk, drawn log-uniformly between LOW and "
                             "HIGH (2: twice as long, half the tempo; the shipped members: 0.75,1.33)")
    parser.add_argument("--tempo-balance", type=float, default=0.0, metavar="STRENGTH",
                        help="draw training chunks from songs of rare tempi more often: a song's weight over the share of "
                             "the training songs at its tempo to this power, 0..1 (default 0: by length alone, the shipped way)")
    parser.add_argument("--flush-denormal", action="store_true",
                        help="treat subnormal floats as zero: a trained network's ELUs make many, and the CPU is slow on "
                             "them (the shipped members were trained without it)")
    args = parser.parse_args()
    if args.epochs is None:
        args.epochs = EPOCHS[args.network]
    if args.stack is not None:
        if args.network != "bar":
            parser.error("--stack is for --network bar")
        if args.folds == 1:
            args.folds = len(args.stack)
        if len(args.stack) != args.folds:
            parser.error(f"--stack takes one beat network a fold: {args.folds} folds, {len(args.stack)} networks")
        missing = [str(p) for p in args.stack if not p.is_file()]
        if missing:
            parser.error(f"--stack: no such file {', '.join(missing)}")
    if args.leave_out is not None and (error := fold_error("--leave-out", args.leave_out, args.folds)):
        parser.error(error)
    if args.tempo_loss < 0:
        parser.error(f"--tempo-loss: a weight of 0 or more, not {args.tempo_loss}")
    if args.tempo_loss and args.network != "beat":
        parser.error("--tempo-loss is for --network beat")
    if not 4 <= args.channels <= 256:
        parser.error(f"--channels: 4 to 256, not {args.channels}")
    if args.channels != CHANNELS and args.network != "beat":
        parser.error("--channels is for --network beat")
    if not 0.0 <= args.tempo_balance <= 1.0:
        parser.error(f"--tempo-balance: a strength from 0 to 1, not {args.tempo_balance}")
    if args.tempo_balance and args.network != "beat":
        parser.error("--tempo-balance is for --network beat")
    if args.stretch != STRETCH and args.network != "beat":
        parser.error("--stretch is for --network beat (the bar network's steps are beats)")
    layout = BarLayout(args.rhythm, key=args.tonal, chords=args.tonal or args.chords)
    if layout.chords and (args.network != "bar" or args.causal or not args.rhythm):
        parser.error(f"{'--tonal' if args.tonal else '--chords'} is for --network bar, offline, with the rhythm pattern "
                     "(not with --causal or --no-rhythm)")

    import torch

    torch.set_num_threads(args.threads)
    torch.set_flush_denormal(args.flush_denormal)
    songs = prepare(args.corpus, args.cache, args.jobs)
    data = []
    for path, truth_path in songs:
        truth = json.loads(truth_path.read_text())
        with np.load(path) as z:
            data.append({"features": z["features"], "beats": np.asarray(truth["beats"]) * FPS,
                         "downbeats": np.asarray(truth["downbeats"]) * FPS, "val": is_validation(truth["origin"]),
                         "fold": training_fold(truth["origin"], args.folds), "stem": truth_path.stem})
    if args.leave_out is not None:
        data = [d for d in data if d["val"] or d["fold"] != args.leave_out]
    bar = args.network == "bar"
    beat_models = args.beat_model or model_paths("beat", args.causal)
    if bar:
        data = bar_data(data, beat_models, layout, cache_dir=args.cache, fold_models=args.stack)
    train = [d for d in data if not d["val"]]
    val = [d for d in data if d["val"]]
    stacked = np.concatenate([d["features"] for d in train], axis=1)
    mean, std = stacked.mean(axis=1), stacked.std(axis=1) + 1e-3
    del stacked
    for d in data:
        d["features"] = ((d["features"] - mean[:, None]) / std[:, None]).astype(np.float32)
    frames = sum(d["features"].shape[1] for d in train)
    chunk = BAR["chunk"] if bar else CHUNK
    pos_weight = BAR["pos_weight"] if bar else POS_WEIGHT
    unit = "beats" if bar else "h"
    amount = frames if bar else round(frames / FPS / 3600, 2)
    print(f"{args.network} network: train {len(train)} songs ({amount} {unit}), validation {len(val)}", flush=True)

    if bar:
        model = build_model(args.causal, inputs=data[0]["features"].shape[0], outputs=1, kernel=BAR["kernel"], blocks=BAR["blocks"],
                            seed=args.seed, dropout=args.dropout)

        def draw(song: dict, rng: np.random.Generator, augment: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
            return (*sample_bar(song, rng, augment, chunk, args.frame_network_noise), np.zeros(0, np.float32))
    else:
        model = build_model(args.causal, seed=args.seed, dropout=args.dropout, tempo_classes=TEMPO_CLASSES if args.tempo_loss else 0,
                            channels=args.channels)
        draw = functools.partial(sample, stretch_range=args.stretch)
    weight_tensor = torch.tensor([[w] for w in pos_weight])
    optimiser = torch.optim.AdamW(model.parameters(), lr=2e-3, weight_decay=args.weight_decay)
    steps_per_epoch = max(1, math.ceil(frames / chunk / args.batch))
    schedule = torch.optim.lr_scheduler.OneCycleLR(optimiser, max_lr=2e-3, total_steps=args.epochs * steps_per_epoch, pct_start=0.1)
    rng = np.random.default_rng(args.seed)
    lengths = np.array([d["features"].shape[1] for d in train], dtype=float)
    weights = sampling_weights(train, lengths, args.tempo_balance)
    if args.tempo_balance:
        ratio = weights / (lengths / frames)
        print(f"tempo balance {args.tempo_balance}: a song drawn {ratio.min():.2f} to {ratio.max():.2f} times as often as by its length", flush=True)
    val_batches = [draw(d, np.random.default_rng(i), False) for i, d in enumerate(val) for _ in range(1 if bar else 2)]
    best, best_state = math.inf, None
    for epoch in range(args.epochs):
        model.train()
        started, total, tempo_total = time.time(), 0.0, 0.0
        for _ in range(steps_per_epoch):
            batch = [draw(train[int(rng.choice(len(train), p=weights))], rng, True) for _ in range(args.batch)]
            x = torch.from_numpy(np.stack([b[0] for b in batch]))
            y = torch.from_numpy(np.stack([b[1] for b in batch]))
            m = torch.from_numpy(np.stack([b[2] for b in batch]))[:, None, :]
            if args.tempo_loss:
                logits, tempo_logits = model.with_tempo(x, m)
            else:
                logits = model(x)
            loss = (torch.nn.functional.binary_cross_entropy_with_logits(logits, y, reduction="none",
                                                                          pos_weight=weight_tensor) * m).sum() / m.sum()
            if args.tempo_loss:  # the chunks without a tempo (all-zero targets) add nothing
                tempo = torch.from_numpy(np.stack([b[3] for b in batch]))
                tempo_loss = -(tempo * torch.log_softmax(tempo_logits, dim=1)).sum() / tempo.sum().clamp(min=1.0)
                tempo_total += float(tempo_loss.detach())
                loss = loss + args.tempo_loss * tempo_loss
            optimiser.zero_grad()
            loss.backward()
            optimiser.step()
            schedule.step()
            total += float(loss.detach())
        model.eval()
        with torch.no_grad():
            vloss = 0.0
            for x, y, m, _ in val_batches:
                logits = model(torch.from_numpy(x[None]))
                vloss += float((torch.nn.functional.binary_cross_entropy_with_logits(
                    logits, torch.from_numpy(y[None]), reduction="none", pos_weight=weight_tensor)
                    * torch.from_numpy(m)[None, None]).sum() / m.sum())
            vloss /= max(len(val_batches), 1)
        tempo_text = f" (tempo {tempo_total / steps_per_epoch:.4f})" if args.tempo_loss else ""
        print(f"epoch {epoch + 1}/{args.epochs}: train {total / steps_per_epoch:.4f}{tempo_text} validation {vloss:.4f} "
              f"({time.time() - started:.0f} s)", flush=True)
        if vloss < best:
            best = vloss
            best_state = {k: v.clone() for k, v in model.state_dict().items()}
    assert best_state is not None
    model.load_state_dict(best_state)
    info = {"epochs": args.epochs, "best_validation_loss": round(best, 5), "train_songs": len(train), "validation_songs": len(val),
            "train_amount": f"{amount} {unit}", "folds": args.folds, "leave_out": args.leave_out, "causal": args.causal, "seed": args.seed,
            "network": args.network, "channels": args.channels, "kernel": BAR["kernel"] if bar else KERNEL,
            "blocks": BAR["blocks"] if bar else BLOCKS, "pos_weight": list(pos_weight), "dropout": args.dropout, "weight_decay": args.weight_decay,
            **({"tempo_loss": args.tempo_loss} if args.tempo_loss else {}),
            **({"stretch": list(args.stretch)} if args.stretch != STRETCH else {}),
            **({"tempo_balance": args.tempo_balance} if args.tempo_balance else {}),
            **({"beat_model": [p.name for p in beat_models], **asdict(layout), "frame_network_noise": args.frame_network_noise,
                "stack": [p.name for p in args.stack or []]} if bar else {})}
    export(model, mean, std, args.causal, args.out, info, pos_weight)
    print(json.dumps(info))


if __name__ == "__main__":
    main()
