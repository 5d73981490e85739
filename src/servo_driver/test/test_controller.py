"""The shared control-loop rules and the action's outcome rules (a stand-in backend is enough at this level)."""

from __future__ import annotations

import numpy as np

from dance_description import load_robot
from servo_driver.backend import Fault
from servo_driver.controller import MAX_CATCH_UP, ControlLoop, PeriodPacer, execute
from servo_driver.dummy_backend import DummyBackend
from servo_driver.executor import TrajectoryExecutor
from servo_driver.goals import Goal, Outcome
from servo_driver.trajectory import Trajectory

ROBOT = load_robot()
JOINTS = ROBOT.joints


def StandIn(fail_after: int | None = None) -> DummyBackend:  # noqa: N802 - reads as the stand-in it makes
    backend = DummyBackend(ROBOT, fail_after=fail_after)
    backend.connect()
    backend.set_torque(True)
    return backend


def test_a_backend_error_stops_execution_with_a_fatal_fault() -> None:
    backend = StandIn(fail_after=10)
    trajectory = Trajectory(JOINTS.names, np.array([0.0, 2.0]), np.array([JOINTS.rest, JOINTS.rest]))
    log = execute(backend, TrajectoryExecutor(JOINTS, 100.0), trajectory)
    assert backend.writes == 10 and len(log.times) == 10
    assert log.faults and log.faults[-1].fatal and "unplugged" in log.faults[-1].message


def test_torque_goes_off_only_once_the_rest_pose_is_reached() -> None:
    backend = StandIn()
    start = JOINTS.rest.copy()
    start[JOINTS.index("l_elbow")] = 1.5
    backend.position = start.copy()
    executor = TrajectoryExecutor(JOINTS, 100.0, initial=start)
    loop = ControlLoop(backend, executor)
    loop.torque_off_at_rest(ROBOT, 0.0)
    tick = 0
    while backend.torque:
        loop.tick(tick * 0.01)
        tick += 1
        assert tick < 1000
    assert np.allclose(backend.position, JOINTS.rest, atol=1e-6)
    assert tick * 0.01 >= (1.5 - JOINTS.rest[JOINTS.index("l_elbow")]) / 0.4 - 1e-9, "the move was slow"


# -- the ExecuteTrajectory outcome rules --
def wave(seconds: float = 1.0) -> Trajectory:
    target = JOINTS.rest.copy()
    target[JOINTS.index("r_shoulder_pitch")] += 0.3
    return Trajectory(JOINTS.names, np.array([0.0, seconds]), np.array([JOINTS.rest, target]))


def run(loop: ControlLoop, goal: Goal, until: float, t: float = 0.0) -> tuple[tuple[Outcome, str] | None, float]:
    verdict = None
    while t < until and verdict is None:
        loop.tick(t)
        goal.observe(loop.status())
        t += loop.executor.dt
        verdict = goal.outcome(loop.status(), t)
    return verdict, t


def loop_on(backend: DummyBackend) -> ControlLoop:
    return ControlLoop(backend, TrajectoryExecutor(JOINTS, 100.0, initial=JOINTS.rest))


def test_a_goal_that_runs_to_its_end_succeeds_with_its_tracking_error() -> None:
    loop = loop_on(StandIn())
    goal = Goal.submitted(loop, wave(), 0.0)
    verdict, t = run(loop, goal, 5.0)
    assert verdict is not None and verdict[0] == Outcome.SUCCEEDED and t >= 1.0
    assert goal.progress(t) == 1.0 and goal.tracking_error_max < 0.05


def test_a_newer_trajectory_preempts_and_stop_or_a_fault_aborts() -> None:
    loop = loop_on(StandIn())
    first = Goal.submitted(loop, wave(), 0.0)
    run(loop, first, 0.2)
    loop.executor.submit(wave(2.0), 0.2)
    assert first.outcome(loop.status(), 0.3) == (Outcome.PREEMPTED, "replaced by a newer trajectory")

    second = Goal.submitted(loop, wave(), 0.3)
    loop.executor.stop()
    verdict = second.outcome(loop.status(), 0.4)
    assert verdict is not None and verdict[0] == Outcome.ABORTED and "dance_controller/stop" in verdict[1]

    backend = StandIn()
    loop = loop_on(backend)
    third = Goal.submitted(loop, wave(), 0.0)
    backend.report_fault(Fault("bus", "communication", "/dev/ttyUSB0: cable pulled", fatal=True))
    verdict, _ = run(loop, third, 1.0)
    assert verdict is not None and verdict[0] == Outcome.ABORTED and "cable pulled" in verdict[1]


def test_rest_and_torque_off_reaches_rest_or_keeps_torque_on_a_fault() -> None:
    from servo_driver.controller import rest_and_torque_off

    for fail_after, reaches in ((None, True), (20, False)):
        backend = StandIn(fail_after=fail_after)
        start = JOINTS.rest.copy()
        start[JOINTS.index("l_elbow")] = 1.0
        backend.position = start.copy()
        loop = ControlLoop(backend, TrajectoryExecutor(JOINTS, 100.0, initial=start))
        faults = rest_and_torque_off(loop, ROBOT, backend.now, lambda dt, b=backend: b.wait_until(b.t + dt))
        assert backend.torque is not reaches, "torque off exactly when the rest pose was reached"
        assert np.allclose(backend.position, JOINTS.rest, atol=1e-6) is reaches
        assert bool(faults) is not reaches


def test_a_late_tick_makes_up_the_periods_it_missed_and_jitter_keeps_to_the_clock() -> None:
    pacer = PeriodPacer(0.01)
    assert pacer.instants(5.0).tolist() == [5.0]
    ticks = [5.016, 5.020, 5.030, 5.046, 5.049, 5.061]  # a timer's jitter around its 10 ms grid
    assert sum(len(pacer.instants(t)) for t in ticks) == 6, "one period for each 10 ms of the clock"
    late = pacer.instants(5.361)
    assert len(late) == 30 and late[-1] == 5.361 and np.allclose(np.diff(late), 0.01)
    assert len(pacer.instants(5.371)) == 1
    stalled = pacer.instants(8.371)
    assert len(stalled) == round(MAX_CATCH_UP / 0.01), "a long stall is made up only in part"
    assert len(pacer.instants(8.381)) == 1, "then simulated time goes on from there"


def test_collection_paused_turns_the_collector_off_for_its_block_and_restores_it() -> None:
    import gc

    from servo_driver.controller import collection_paused

    assert gc.isenabled()
    with collection_paused():
        assert not gc.isenabled()
    assert gc.isenabled()
    gc.disable()
    try:
        with collection_paused():
            pass
        assert not gc.isenabled(), "a collector its caller had turned off must stay off"
    finally:
        gc.enable()
    try:
        with collection_paused():
            raise ValueError("a reading that fails")
    except ValueError:
        pass
    assert gc.isenabled(), "the collector must come back on when the block raises"
