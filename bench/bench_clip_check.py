"""The full physics check of the default library (every clip and mirrored variant in MuJoCo at its
native tempo), as ``dance clips --check`` runs it. Prints JSON.

    .venv/bin/python bench/bench_clip_check.py [--quick]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time

from motion_library.feasibility import check_clip
from motion_library.library import MotionLibrary
from servo_driver.mujoco_backend import MujocoBackend


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--quick", action="store_true", help="two clips only")
    args = parser.parse_args()
    library = MotionLibrary()
    sim = MujocoBackend(robot=library.robot)
    sim.connect()
    entries = library.entries[:2] if args.quick else library.entries
    start = time.perf_counter()
    checks = [check_clip(e, library.robot, sim) for e in entries]
    seconds = time.perf_counter() - start
    print(json.dumps({"benchmark": "clip_check", "clips": len(checks), "passed": sum(c.passed for c in checks),
                      "failed": [c.clip for c in checks if not c.passed], "seconds": round(seconds, 1),
                      "max_tilt_deg": round(max(c.max_tilt_deg for c in checks), 2),
                      "max_foot_slide_cm": round(100 * max(c.max_foot_slide for c in checks), 3),
                      "max_peak_speed_ratio": round(max(c.peak_speed_ratio for c in checks), 3),
                      "machine": {"cpus": os.cpu_count(), "platform": platform.platform()}}))


if __name__ == "__main__":
    main()
