"""Beat decoder settings compared with the beat network's pass held fixed. Each song's beat
activations (kept with --cache, shared with bench/eval_bars.py) are decoded by the shipped
dbn.BeatDecoder and by each --beat-decoder, and the beats are scored against the truth (beat F,
CMLt, AMLt) with a paired bootstrap 95 % interval of each difference (the songs resampled 2000
times): a setting whose interval holds 0 is not one the songs can tell apart. Decoding is fast,
so a sweep of settings over the 210 development validation songs takes seconds once cached.

    .venv/bin/python bench/eval_beat_decoder.py --corpus corpus --part dev --validation --cache /tmp/bar-eval --beat-decoder tempo_prior_weight=6 --beat-decoder prior_octaves=1.5

With --fold K and --beat-model (a beat network trained without fold K, scripts/train_beat_network.py
--folds 2 --leave-out K), the training songs of fold K are decoded from that network's activations:
several hundred songs it never heard, where the validation seventh has 210.

    .venv/bin/python bench/eval_beat_decoder.py --corpus corpus --part dev --fold 0 --beat-model beat_fold0.npz --cache /tmp/bar-eval --beat-decoder tempo_prior_weight=6
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from compare import add_fold_arguments, add_song_arguments, check_fold, parse_settings, settable  # noqa: E402
from eval_bars import add_tracker_arguments, parse_tracker, summarise, tracked  # noqa: E402
from eval_beats import corpus_songs  # noqa: E402
from report import emit  # noqa: E402

from music_analyzer.beat_features import FPS  # noqa: E402
from music_analyzer.beats import WIDE_TEMPO_PRIOR_WEIGHT, beat_frames, reads_wide_network  # noqa: E402
from music_analyzer.corpus.score import score  # noqa: E402
from music_analyzer.dbn import TEMPO_PRIOR_WEIGHT, BeatDecoder  # noqa: E402

METRICS = ("beat_f", "cmlt", "amlt")
SHIPPED = "shipped"


def beat_settable() -> list[str]:
    """The BeatDecoder fields a setting may name (the frame rate is the features')."""
    return settable(BeatDecoder, ("fps",))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_song_arguments(parser)
    parser.add_argument("--beat-decoder", action="append", default=[], metavar="SETTINGS", required=True,
                        help=f"dbn.BeatDecoder's NAME=VALUE,... ({', '.join(beat_settable())}; the rest as shipped); "
                             "one a setting compared, the setting's text its name")
    add_fold_arguments(parser, "--beat-model trained without them")
    add_tracker_arguments(parser)
    parser.add_argument("--cache", type=Path, help="keep each song's beat network pass here")
    parser.add_argument("--json", type=Path, help="also write the result here")
    args = parser.parse_args()
    check_fold(parser, args)
    if args.fold is not None and args.beat_model is None:
        parser.error("--fold needs --beat-model trained without that fold: the shipped one learnt its songs")
    if len(set(args.beat_decoder)) != len(args.beat_decoder):
        parser.error(f"--beat-decoder: each setting once, got {', '.join(args.beat_decoder)}")
    tracker = parse_tracker(parser, args)
    # the shipped decoder's tempo prior weight is the one for the network whose evidence it reads
    wide = reads_wide_network(tracker.network, tracker.wide_network)
    shipped = {"tempo_prior_weight": WIDE_TEMPO_PRIOR_WEIGHT if wide else TEMPO_PRIOR_WEIGHT}
    decoders = {SHIPPED: BeatDecoder(fps=FPS, **shipped)}
    for text in args.beat_decoder:
        decoders[text] = parse_settings(parser, "--beat-decoder", text, BeatDecoder, beat_settable(), fps=FPS, **shipped)
    rows = []
    started = time.perf_counter()
    with corpus_songs(parser, args) as songs:
        for name, source, path, truth in songs:
            if truth.beats.size < 2:
                continue
            act, _ = tracked(path, args.cache, tracker)
            row: dict = {"song": name, "source": source}
            for label, decoder in decoders.items():
                result = score(truth, beat_frames(act, decoder) / FPS)
                row[label] = {m: result[m] for m in METRICS}
            rows.append(row)
            print(f"{name}: " + " ".join(f"{label} {row[label]['beat_f']:.2f}" for label in decoders), file=sys.stderr, flush=True)
    if not rows:
        parser.error("no song with beats to score")
    lines, result = summarise(rows, list(decoders), args.part, time.perf_counter() - started, METRICS, "beat_decoder_evaluation", "beat decoder")
    result["beat_decoders"] = {label: {name: getattr(d, name) for name in beat_settable()} for label, d in decoders.items()}
    emit(lines, result, args.json)


if __name__ == "__main__":
    main()
