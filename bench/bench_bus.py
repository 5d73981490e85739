"""The Dynamixel control loop on the real dynamixel-sdk against the bus emulator: loop rate and
period jitter (p50, p99) with 20 servos at 1 Mbps and 4 Mbps, and the bus time used per cycle
against the theoretical byte count of the packets; and the Protocol 1.0 profile (MX-28, one read
per servo) at 50 Hz. Prints JSON.

    .venv/bin/python bench/bench_bus.py [--quick]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time

import numpy as np

from dance_description import load_robot
from servo_driver.dynamixel.backend import DynamixelBackend
from servo_driver.dynamixel.config import load_bus_config
from servo_driver.dynamixel.emulator import BusEmulator
from servo_driver.dynamixel.models import model
from servo_driver.executor import TrajectoryExecutor

RATE = 100.0


def sync_read_bytes(n: int, size: int) -> int:
    return 14 + n + n * (11 + size)


def theoretical_bytes(n: int, poll_group: int) -> float:
    """Bytes on the wire per cycle: sync write, sync read and its n replies, and the mean of the
    round-robin housekeeping reads (error status, then health, of ``poll_group`` servos)."""
    x = model("XM430-W350")
    health = x.health_block
    assert health is not None
    sync_write = 14 + n * (1 + x.entry("goal_position").size)
    groups = [min(poll_group, n - first) for first in range(0, n, poll_group)]
    polls = [sync_read_bytes(g, size) for g in groups for size in (1, health.size)]
    return sync_write + sync_read_bytes(n, x.state_block.size) + sum(polls) / len(polls)


def run(baudrate: int, seconds: float, config_name: str = "humanoid20_dynamixel", rate: float = RATE) -> dict:
    robot = load_robot()
    config = load_bus_config(config_name, baudrate=baudrate)
    with BusEmulator({s.id: s.model for s in config.servos}, baudrate=baudrate) as bus:
        backend = DynamixelBackend(robot, load_bus_config(config_name, port=bus.device, baudrate=baudrate))
        backend.connect()
        backend.configure()
        backend.set_torque(True)
        executor = TrajectoryExecutor(robot.joints, rate, initial=backend.read_states().position)
        busy_before = float(bus.stats()["bus_seconds"])  # type: ignore[arg-type]
        ticks, tick = [], time.monotonic()
        end = tick + seconds
        while tick < end:
            state = backend.read_states()
            backend.write_goals(executor.step(tick, state.position))
            ticks.append(time.monotonic())
            tick += 1.0 / rate
            backend.wait_until(tick)
        busy = float(bus.stats()["bus_seconds"]) - busy_before  # type: ignore[arg-type]
        backend.close()
    periods = np.diff(ticks)
    error = np.abs(periods - 1.0 / rate) * 1000
    cycles = len(ticks)
    if config.protocol == 1.0:  # per-servo reads: no sync-read byte count to compare with
        return {"config": config_name, "protocol": 1.0, "baudrate": baudrate, "servos": len(config.servos), "target_rate_hz": rate,
                "rate_hz": round((cycles - 1) / (ticks[-1] - ticks[0]), 2),
                "period_error_ms": {"p50": round(float(np.percentile(error, 50)), 3), "p99": round(float(np.percentile(error, 99)), 3)},
                "bus_ms_per_cycle": round(busy / cycles * 1000, 3)}
    return {"config": config_name, "protocol": 2.0, "baudrate": baudrate, "servos": len(config.servos), "cycles": cycles,
            "rate_hz": round((cycles - 1) / (ticks[-1] - ticks[0]), 2),
            "period_error_ms": {"p50": round(float(np.percentile(error, 50)), 3), "p99": round(float(np.percentile(error, 99)), 3)},
            "bus_ms_per_cycle": round(busy / cycles * 1000, 3),
            "theoretical_bus_ms_per_cycle": round(theoretical_bytes(len(config.servos), backend.poll_group) * 10 / baudrate * 1000, 3)}


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args()
    seconds = 1.0 if args.quick else 10.0
    rows = [run(b, seconds) for b in (1_000_000, 4_000_000)]
    rows.append(run(1_000_000, seconds, "humanoid20_mx28_protocol1", 50.0))
    print(json.dumps({"benchmark": "dynamixel_bus", "rows": rows, "target": {"rate_hz": 100, "p99_period_error_ms_at_1mbps": 2.0},
                      "machine": {"cpus": os.cpu_count(), "platform": platform.platform()}}))


if __name__ == "__main__":
    main()
