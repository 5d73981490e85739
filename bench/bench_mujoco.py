"""The MuJoCo backend's real-time factor, executor and safety filter included, headless, and
MuJoCo alone for scale. Prints JSON.

    .venv/bin/python bench/bench_mujoco.py [--quick]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time

import mujoco
import numpy as np

from dance_description import load_robot
from motion_library.feasibility import clip_trajectory
from motion_library.library import MotionLibrary
from servo_driver.controller import execute
from servo_driver.executor import TrajectoryExecutor
from servo_driver.mujoco_backend import MujocoBackend


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args()
    robot = load_robot()
    library = MotionLibrary(robot=robot)
    trajectory = clip_trajectory(library.get("party_mix"))
    sim = MujocoBackend(robot=robot)
    sim.connect()
    factors = []
    for _ in range(1 if args.quick else 5):  # the median of repeats: this machine's load varies
        sim.reset(trajectory.positions[0])
        start = time.perf_counter()
        log = execute(sim, TrajectoryExecutor(robot.joints, 100.0, initial=trajectory.positions[0]), trajectory, settle=0.0)
        wall = time.perf_counter() - start
        simulated = log.times[-1] - log.times[0]
        factors.append(simulated / wall)
    steps = 2000 if args.quick else 20000
    model, data = sim.model, sim.data
    start = time.perf_counter()
    mujoco.mj_step(model, data, nstep=steps)
    raw = steps * model.opt.timestep / (time.perf_counter() - start)
    print(json.dumps({"benchmark": "mujoco_backend", "simulated_seconds": round(simulated, 2),
                      "x_realtime_with_executor": round(float(np.median(factors)), 1), "repeats": [round(f, 1) for f in factors], "x_realtime_mujoco_alone": round(raw, 1),
                      "timestep": model.opt.timestep, "actuators": int(model.nu), "target_x_realtime_with_executor": 30,
                      "fell": sim.balance().fell, "tracking_rmse_rad": float(np.sqrt(np.mean((np.array(log.measured) - np.array(log.commanded)) ** 2))),
                      "machine": {"cpus": os.cpu_count(), "platform": platform.platform()}}))


if __name__ == "__main__":
    main()
