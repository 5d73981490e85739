"""``python -m music_analyzer.corpus build --out DIR [--part dev|heldout|heldout2] [--limit N] [--jobs J] [--fast]``"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from music_analyzer.corpus.build import PARTS, build


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m music_analyzer.corpus", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    make = sub.add_parser("build", help="render the corpus (songs already built are kept)")
    make.add_argument("--out", type=Path, required=True)
    make.add_argument("--part", choices=PARTS, action="append", help="default: all three")
    make.add_argument("--limit", type=int, help="the first N songs of each part")
    make.add_argument("--jobs", type=int, default=2)
    make.add_argument("--fast", action="store_true", help="only the synthesisers that load in under a second")
    args = parser.parse_args(argv)
    built = build(args.out, args.part or PARTS, args.limit, args.jobs, args.fast)
    print(f"{len(built)} songs in {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
