"""CPU share of the live pipeline: the online tracker and the online choreographer on a song at
22 050 Hz, fed as fast as they take it, with the CPU time they used divided by the audio's
duration (1.0 = one core busy in real time). Also the worst time a block took (it must stay
under the block's own 46 ms, or the input falls behind). Prints JSON.

    .venv/bin/python bench/bench_live.py [--quick] [--song FILE]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time
from pathlib import Path

import numpy as np

SONG = Path(__file__).resolve().parent.parent / "src" / "dance" / "dance" / "songs" / "default.ogg"


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--quick", action="store_true", help="the first 20 s of the song")
    parser.add_argument("--song", type=Path, default=SONG)
    args = parser.parse_args()
    from dance_planner.online import OnlineChoreographer
    from motion_library.library import MotionLibrary
    from music_analyzer.audio import load_audio
    from music_analyzer.beat_features import SR
    from music_analyzer.live.audio_input import BLOCK
    from music_analyzer.live.tracker import LiveBar, OnlineBeatTracker

    y = load_audio(args.song, SR)
    if args.quick:
        y = y[: 20 * SR]
    library = MotionLibrary()
    tracker = OnlineBeatTracker()
    choreographer = OnlineChoreographer(library.entries, library.robot)
    current = library.robot.joints.rest.copy()
    block_seconds = []
    trajectories = 0
    cpu = time.process_time()
    wall = time.perf_counter()
    for first in range(0, y.size, BLOCK):
        begun = time.perf_counter()
        now = (first + BLOCK) / SR
        for event in tracker.push(y[first: first + BLOCK]):
            if isinstance(event, LiveBar):
                choreographer.hear_bar(event.start, event.tempo_bpm, event.features, event.loudness_db, event.onsets_per_second)
            elif choreographer.on_beat(event.time, event.index, event.bar_position, event.beats_per_bar, event.tempo_bpm,
                                       event.has_beat, now, current) is not None:
                trajectories += 1
        block_seconds.append(time.perf_counter() - begun)
    cpu = time.process_time() - cpu
    wall = time.perf_counter() - wall
    seconds = y.size / SR
    blocks = np.array(block_seconds)
    print(json.dumps({
        "benchmark": "live_pipeline", "song": args.song.name, "song_seconds": round(seconds, 1), "sample_rate": SR,
        "cpu_share_of_one_core": round(cpu / seconds, 3), "target_cpu_share": 0.5,
        "wall_x_realtime": round(seconds / wall, 1), "trajectories": trajectories,
        "block_ms": {"median": round(float(np.median(blocks)) * 1000, 2), "p99": round(float(np.percentile(blocks, 99)) * 1000, 2),
                     "max": round(float(blocks.max()) * 1000, 2), "budget": round(BLOCK / SR * 1000, 1)},
        "machine": {"cpus": os.cpu_count(), "platform": platform.platform()},
    }))


if __name__ == "__main__":
    main()
