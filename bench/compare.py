"""What the evaluations share to compare networks: members read from ``.npz`` files, a paired
bootstrap interval of a difference over songs (the songs resampled), so that a difference the
songs cannot tell apart is seen as one, and the options of a cross-validation over the training
songs."""

from __future__ import annotations

import argparse
from collections.abc import Callable
from dataclasses import fields
from pathlib import Path
from typing import Any, TypeVar

import numpy as np

from music_analyzer.bar_features import bar_layout
from music_analyzer.beat_network import BeatNetwork, Ensemble
from music_analyzer.corpus.split import PARTS, fold_error

DRAWS = 2000
Decoder = TypeVar("Decoder")


def parse_members(parser: argparse.ArgumentParser, option: str, files: str, outputs: int) -> Ensemble:
    """Comma-separated ``.npz`` files as one network of ``outputs`` outputs, or a parser error
    naming ``option`` and what is wrong."""
    paths = [Path(f) for f in files.split(",")]
    for path in paths:
        if not path.is_file():
            parser.error(f"{option}: {path}: no such file")
    members = []
    for path in paths:
        try:
            members.append(BeatNetwork.load(path))
        except (OSError, KeyError, ValueError) as error:
            parser.error(f"{option}: {path}: not a network written by scripts/train_beat_network.py ({error})")
    rows = {int(m.mean.size) for m in members}
    if len(rows) > 1:
        parser.error(f"{option}: its members read different feature rows ({', '.join(map(str, sorted(rows)))}): "
                     "members of one network are the same network trained from other seeds")
    network = Ensemble(tuple(members))
    found = network.members[0].head.weight.shape[0]
    kind = "a bar network" if outputs == 1 else "a beat network"
    if found != outputs:
        parser.error(f"{option}: not {kind} (it has {found} outputs, not {outputs})")
    if outputs == 1:
        try:
            bar_layout(int(network.mean.size))
        except ValueError as error:
            parser.error(f"{option}: not a bar network ({error})")
    return network


def paired_interval(difference: np.ndarray, draws: int = DRAWS, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """The 2.5 and 97.5 percentiles of the mean of ``difference`` ((songs, metrics)) over songs
    resampled with replacement ``draws`` times."""
    rng = np.random.default_rng(seed)
    picks = rng.integers(0, difference.shape[0], size=(draws, difference.shape[0]))
    means = difference[picks].mean(axis=1)
    return np.percentile(means, 2.5, axis=0), np.percentile(means, 97.5, axis=0)


def paired_differences(difference: np.ndarray, metrics: list[str] | tuple[str, ...]) -> dict[str, list[float]]:
    """Each metric's mean of ``difference`` ((songs, metrics)) and its paired interval, as
    ``{metric: [mean, low, high]}`` rounded to three places."""
    lo, hi = paired_interval(difference)
    return {m: [round(float(difference[:, k].mean()), 3), round(float(lo[k]), 3), round(float(hi[k]), 3)] for k, m in enumerate(metrics)}


def difference_text(mean: float, low: float, high: float) -> str:
    return f"{mean:+.3f} [{low:+.3f}, {high:+.3f}]"


def add_fold_arguments(parser: argparse.ArgumentParser, scored_with: str) -> None:
    """--folds and --fold: the training songs of one fold, ``scored_with`` networks that did not learn them."""
    parser.add_argument("--folds", type=int, default=2, metavar="N", help="with --fold: how many folds the training songs are in")
    parser.add_argument("--fold", type=int, metavar="K",
                        help=f"the training songs of fold K of the development part (cross-validation), scored with {scored_with}")


def check_fold(parser: argparse.ArgumentParser, args: argparse.Namespace) -> None:
    """A parser error if ``args.fold`` does not name a fold of the development part's training songs."""
    if args.fold is None:
        return
    if args.part != "dev" or args.validation:
        parser.error("--fold scores training songs of the development part: --part dev, without --validation")
    if error := fold_error("--fold", args.fold, args.folds):
        parser.error(error)


def settable(decoder: type, fixed: tuple[str, ...] = ()) -> list[str]:
    """The fields of a decoder dataclass that a setting may name (``fixed`` left out)."""
    return [f.name for f in fields(decoder) if f.init and f.name not in fixed]


def parse_settings(parser: argparse.ArgumentParser, option: str, text: str, decoder: Callable[..., Decoder],
                   names: list[str], **given: Any) -> Decoder:
    """``NAME=VALUE[,NAME=VALUE...]`` (each NAME one of ``names``, each VALUE a number) as
    ``decoder(**given, **settings)`` (a setting overrides what is given), its other fields the
    shipped ones, or a parser error naming ``option`` and the setting that is wrong."""
    settings: dict[str, float] = {}
    for item in text.split(","):
        name, _, value = item.partition("=")
        if name not in names:
            parser.error(f"{option} {item}: expected NAME=VALUE with a NAME of {', '.join(names)}")
        try:
            settings[name] = float(value)
        except ValueError:
            parser.error(f"{option} {item}: {value!r} is not a number")
    try:
        return decoder(**{**given, **settings})
    except ValueError as error:
        parser.error(f"{option}: {error}")


def add_song_arguments(parser: argparse.ArgumentParser, part: str = "dev") -> None:
    """The options that choose the songs an evaluation reads (``eval_beats.corpus_songs`` reads them)."""
    parser.add_argument("--corpus", type=Path, default=Path("corpus"))
    parser.add_argument("--part", choices=(*PARTS, "own"), default=part)
    parser.add_argument("--validation", action="store_true", help="with --part dev: only its validation seventh")
    parser.add_argument("--every", type=int, default=1, metavar="K", help="every K-th song only (a sample of every source)")
    parser.add_argument("--limit", type=int)
