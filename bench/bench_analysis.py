"""Full analysis of a 3-minute song, cold (first call in a fresh process, numba compilation
included) and warm, as a multiple of real time. Prints JSON.

    .venv/bin/python bench/bench_analysis.py [--quick]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import tempfile
import time
from pathlib import Path

import numpy as np
import soundfile as sf

SONG = Path(__file__).resolve().parent.parent / "src" / "dance" / "dance" / "songs" / "default.ogg"


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--quick", action="store_true", help="a 20 s song, one warm run")
    args = parser.parse_args()
    audio, sr = sf.read(SONG, dtype="float32")
    seconds = 20.0 if args.quick else 180.0
    song = np.tile(audio, int(np.ceil(seconds * sr / audio.size)))[: int(seconds * sr)]
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "song.wav"
        sf.write(path, song, sr)
        start = time.perf_counter()
        from music_analyzer.analysis import analyze

        analyze(path)
        cold = time.perf_counter() - start
        warm = []
        for _ in range(1 if args.quick else 3):
            start = time.perf_counter()
            analysis = analyze(path)
            warm.append(time.perf_counter() - start)
    best = min(warm)
    print(json.dumps({
        "benchmark": "music_analysis", "song_seconds": seconds, "segments": len(analysis.segments),
        "cold_seconds": round(cold, 3), "warm_seconds": round(best, 3),
        "cold_x_realtime": round(seconds / cold, 1), "warm_x_realtime": round(seconds / best, 1),
        "target_warm_x_realtime": 100, "machine": {"cpus": os.cpu_count(), "platform": platform.platform()},
    }))


if __name__ == "__main__":
    main()
