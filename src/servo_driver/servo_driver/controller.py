"""The control loop over any backend: tick at the executor's rate, log what was commanded and measured."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from servo_driver.backend import Backend, Fault
from servo_driver.executor import TrajectoryExecutor
from servo_driver.trajectory import Trajectory


@dataclass
class ExecutionLog:
    times: list[float] = field(default_factory=list)
    commanded: list[np.ndarray] = field(default_factory=list)
    measured: list[np.ndarray] = field(default_factory=list)
    faults: list[Fault] = field(default_factory=list)

    def arrays(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        return np.array(self.times), np.array(self.commanded), np.array(self.measured)


def execute(
    backend: Backend,
    executor: TrajectoryExecutor,
    trajectory: Trajectory,
    settle: float = 0.3,
    on_tick: Callable[[float, np.ndarray, np.ndarray], None] | None = None,
    stop_on_fatal: bool = True,
) -> ExecutionLog:
    """Run ``trajectory`` to its end plus ``settle`` seconds; returns the log.

    A trajectory whose start time is 0 starts at the backend's current time. Stops early, holding
    the pose, on a fatal fault (a fall, lost communication) when ``stop_on_fatal``.
    """
    now = backend.now()
    active = executor.submit(trajectory, now)
    end = active.end_time + settle
    log = ExecutionLog()
    tick = now
    while tick < end:
        state = backend.read_states()
        goal = executor.step(tick, state.position)
        backend.write_goals(goal)
        log.times.append(tick)
        log.commanded.append(goal)
        log.measured.append(state.position)
        if on_tick is not None:
            on_tick(tick, goal, state.position)
        faults = backend.faults()
        log.faults.extend(faults)
        if stop_on_fatal and any(f.fatal for f in faults):
            executor.stop()
            break
        tick += executor.dt
        backend.wait_until(tick)
    return log
