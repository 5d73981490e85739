"""``dance live``: dance to music as it is heard, without ROS.

Three threads: the input's (blocks of samples, stamped on the backend's clock), a worker (the
online tracker and the online choreographer: it hears each block, and hands each new
trajectory to the executor), and the control loop (this thread: the executor's safe goal to the
backend every period). The worker and the control loop share the executor under a lock held
only to submit or to step, so a slow block or a slow choice delays the dance's next bar, never
a control tick. Music time is the backend's clock less the instant the input's first sample
played (a file's time zero).
"""

from __future__ import annotations

import math
import queue
import threading
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from dance_planner.online import OnlineChoreographer
from motion_library.features import motion_beat_times
from motion_library.library import MotionLibrary
from music_analyzer.beat_features import SR
from music_analyzer.live.audio_input import BLOCK, AudioInput
from music_analyzer.live.tracker import BeatPrediction, LiveBar, OnlineBeatTracker, StreamClock, final_predictions
from servo_driver.backend import Backend, BalanceReport
from servo_driver.controller import ControlLoop, execute, slow_move
from servo_driver.executor import TrajectoryExecutor
from servo_driver.trajectory import Trajectory

CONTROL_RATE = 100.0
AT_REST = 0.05  # rad: further than this from rest, the robot first moves there slowly
SETTLE = 1.0  # s danced on after the input ends (the last bar's move to rest)
LOCK_WINDOW = 0.05  # s: a prediction within this of a true beat has locked in
HANDLING = 0.005  # s from a block's last sample to its events reaching the choreographer, as in dance live here


@dataclass
class LiveRun:
    """What happened: every prediction, the bars heard, the commands and measurements."""

    input_name: str
    start: float  # the backend clock's time of the input's first sample
    predictions: list[BeatPrediction] = field(default_factory=list)  # times in music time
    bars: list[LiveBar] = field(default_factory=list)
    times: np.ndarray = field(default_factory=lambda: np.zeros(0))  # music time of each control tick
    commanded: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    measured: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    faults: list[str] = field(default_factory=list)
    fell: bool = False
    late_blocks: int = 0  # blocks the worker took longer than their own duration to handle
    max_lag_s: float = 0.0  # the most the worker fell behind the music: a block's last sample to its handling's end
    min_margin_s: float = math.inf  # the least time from a beat reaching the choreographer to the beat itself
    choices: list[tuple[float, str]] = field(default_factory=list)  # (bar line, clip) in music time
    input_error: str = ""
    heard: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.float32))  # with keep_audio: the samples, at SR


def dance_live(audio: AudioInput, library: MotionLibrary, backend: Backend, duration: float | None = None,
               progress: Any = None, on_tick: Any = None, keep_audio: bool = False, latency_offset: float = 0.0) -> LiveRun:
    """Dance to ``audio`` on a connected, configured ``backend`` until the input ends (plus
    SETTLE) or ``duration`` s of it have played; the robot ends at rest. ``on_tick(t)`` is called
    after every control tick once the music has started (t in music time); ``keep_audio`` keeps what was heard in
    ``LiveRun.heard``. ``latency_offset`` (s, dance calibrate's) is added to every predicted beat
    time, so that the robot's motion, which lags its command, lands on the beat."""
    robot = library.robot
    executor = TrajectoryExecutor(robot.joints, CONTROL_RATE, initial=backend.read_states().position)
    backend.set_torque(True)
    if np.max(np.abs(executor.command - robot.joints.rest)) > AT_REST:
        execute(backend, executor, slow_move(robot.joints.names, executor.command, robot.joints.rest), settle=0.2)
    tracker = OnlineBeatTracker()
    choreographer = OnlineChoreographer(library.entries, robot)
    lock = threading.Lock()
    blocks: queue.Queue[tuple[np.ndarray, float] | None] = queue.Queue()
    run = LiveRun(audio.name, start=0.0)
    started = threading.Event()

    heard: list[np.ndarray] = []

    def on_block(samples: np.ndarray, stamp: float) -> None:
        if not started.is_set():
            run.start = stamp
            started.set()
        if keep_audio:
            heard.append(samples)
        blocks.put((samples, stamp))

    def worker() -> None:
        clock = StreamClock()
        try:
            while (item := blocks.get()) is not None:
                samples, stamp = item
                begun = backend.now()
                stream_start = clock.start_of(samples.size, stamp)
                for event in tracker.push(samples):
                    _handle(event, stream_start)
                done = backend.now()
                if done - begun > samples.size / SR:
                    run.late_blocks += 1
                run.max_lag_s = max(run.max_lag_s, done - stamp - samples.size / SR)
        except Exception as error:  # noqa: BLE001 - the dance stops safely and says why
            run.faults.append(f"live tracking stopped: {type(error).__name__}: {error}")
            audio.stop()

    def _handle(event: BeatPrediction | LiveBar, stream_start: float) -> None:
        if isinstance(event, LiveBar):
            run.bars.append(_shifted(event, stream_start - run.start))
            choreograph(choreographer, event, stream_start, latency_offset, 0.0, executor.command)
            return
        run.predictions.append(_shifted(event, stream_start - run.start))
        now = backend.now()
        if event.has_beat:
            run.min_margin_s = min(run.min_margin_s, event.time + stream_start + latency_offset - now)
        with lock:
            current = executor.command
        trajectory = choreograph(choreographer, event, stream_start, latency_offset, now, current)
        if trajectory is not None:
            with lock:
                executor.submit(trajectory, backend.now())

    thread = threading.Thread(target=worker, name="live-worker", daemon=True)
    thread.start()
    audio.start(on_block, lambda: blocks.put(None))
    loop = ControlLoop(backend, executor)
    times, commanded, measured = [], [], []
    tick = backend.now()
    end_at: float | None = None
    try:
        while True:
            with lock:
                state, faults = loop.tick(tick)
            run.faults += [f.message for f in faults]
            if state is not None and loop.last_goal is not None:
                times.append(tick)
                commanded.append(loop.last_goal)
                measured.append(state.position)
            if loop.stopped:
                break
            if duration is not None and started.is_set() and tick - run.start >= duration:
                audio.stop()
            if audio.finished.is_set() and end_at is None:
                end_at = tick + _after_the_end(choreographer)
                with lock:
                    trajectory = _input_ended(choreographer, tick, executor.command)
                    if trajectory is not None:
                        executor.submit(trajectory, tick)
            if end_at is not None and tick >= end_at:
                break
            if progress is not None and started.is_set():
                progress(tick - run.start)
            if on_tick is not None and started.is_set():
                on_tick(tick - run.start)
            tick += executor.dt
            backend.wait_until(tick)
    finally:
        audio.stop()
        blocks.put(None)
        thread.join(timeout=5.0)
    balance = backend.balance()
    run.fell = bool(balance.fell) if balance else False
    run.times = np.array(times) - run.start
    run.commanded, run.measured = np.array(commanded), np.array(measured)
    run.choices = [(t - run.start, clip) for t, clip in choreographer.choices]
    run.input_error = audio.error
    run.heard = np.concatenate(heard) if heard else np.zeros(0, dtype=np.float32)
    return run


def choreograph(choreographer: OnlineChoreographer, event: BeatPrediction | LiveBar, stream_start: float,
                latency_offset: float, now: float, current: np.ndarray) -> Trajectory | None:
    """One event of the tracker to the choreographer, its times from stream time to the executor's
    clock (``stream_start``: that clock's time of the stream's sample 0): a bar is heard (None),
    a beat is laid on, its command ``latency_offset`` s from the beat. The trajectory to submit."""
    if isinstance(event, LiveBar):
        choreographer.hear_bar(event.start + stream_start, event.tempo_bpm, event.features, event.loudness_db,
                               event.onsets_per_second)
        return None
    return choreographer.on_beat(event.time + stream_start + latency_offset, event.index, event.bar_position,
                                 event.beats_per_bar, event.tempo_bpm, event.has_beat, now, current)


@dataclass
class Rehearsal:
    """What the live dance commands for a recording, in stream time (s from its first sample)."""

    predictions: list[BeatPrediction]
    times: np.ndarray  # of each control tick
    commanded: np.ndarray  # (ticks, joints) the executor's safe goals


def rehearse(samples: np.ndarray, library: MotionLibrary, latency_offset: float = 0.0, handling: float = HANDLING,
             block: int = BLOCK) -> Rehearsal:
    """``dance_live``'s tracker, choreographer and executor on ``samples`` (mono, at SR), without a
    clock, a thread or a robot: each block is handled ``handling`` s after its last sample is heard,
    and the executor steps at CONTROL_RATE between; after the last block the dance goes to rest.
    The same samples give the same commands, so that benchmarks and tests can measure the live
    dance on many songs faster than they play (``bench/eval_live.py --dance``). The robot's
    motion is the commands' less ``latency_offset`` (the lag ``dance calibrate`` measured)."""
    robot = library.robot
    executor = TrajectoryExecutor(robot.joints, CONTROL_RATE, initial=robot.joints.rest)
    tracker = OnlineBeatTracker()
    choreographer = OnlineChoreographer(library.entries, robot)
    predictions: list[BeatPrediction] = []
    times: list[float] = []
    commanded: list[np.ndarray] = []
    tick = 0.0

    def step_until(t: float) -> None:
        nonlocal tick
        while tick < t:
            times.append(tick)
            commanded.append(executor.step(tick))
            tick += executor.dt

    for first in range(0, samples.size, block):
        now = min(first + block, samples.size) / SR + handling
        events = tracker.push(samples[first: first + block])
        step_until(now)
        for event in events:
            if isinstance(event, BeatPrediction):
                predictions.append(event)
            trajectory = choreograph(choreographer, event, 0.0, latency_offset, now, executor.command)
            if trajectory is not None:
                executor.submit(trajectory, now)
    end = tick
    trajectory = _input_ended(choreographer, end, executor.command)
    if trajectory is not None:
        executor.submit(trajectory, end)
    step_until(end + _after_the_end(choreographer))
    return Rehearsal(predictions, np.array(times), np.array(commanded))


def _input_ended(choreographer: OnlineChoreographer, now: float, current: np.ndarray) -> Trajectory | None:
    """The input is over: the beat is lost, and the dance goes to rest."""
    return choreographer.on_beat(0.0, 0, 0, choreographer.meter, choreographer.last_tempo, False, now, current)


def _after_the_end(choreographer: OnlineChoreographer) -> float:
    """s danced on after the input ends: SETTLE and two 4-beat bars at the last tempo (the move to rest)."""
    return SETTLE + 2 * 4 * 60.0 / choreographer.last_tempo


def played(rehearsal: Rehearsal, library: MotionLibrary) -> BalanceReport:
    """The rehearsal's commands played on the robot in MuJoCo physics, headless and as fast as it
    goes, from the rest pose: what its balance watch saw (a fall, the least torso height, the
    most tilt and foot slide)."""
    from servo_driver.mujoco_backend import MujocoBackend

    backend = MujocoBackend(robot=library.robot)
    backend.connect()
    try:
        backend.set_torque(True)
        start = backend.now()
        for t, goal in zip(rehearsal.times, rehearsal.commanded):
            backend.write_goals(goal)
            backend.wait_until(start + t + 1.0 / CONTROL_RATE)
        return backend.balance()
    finally:
        backend.close()


def _shifted(event: Any, offset: float) -> Any:
    """``event`` with its times moved by ``offset`` s (stream time to music time)."""
    from dataclasses import replace

    if isinstance(event, LiveBar):
        return replace(event, start=event.start + offset, end=event.end + offset)
    return replace(event, time=event.time + offset, issued=event.issued + offset)


def live_report(run: LiveRun, library: MotionLibrary, reference: np.ndarray | None = None) -> dict[str, Any]:
    """The figures of a live run; against the true beats (music time) when given."""
    beats = [p for p in final_predictions(run.predictions) if p.has_beat]
    predicted = np.array([p.time for p in beats])
    leads = np.array([p.time - p.issued for p in beats])
    motion = motion_beat_times(run.times, run.measured, library.kinematics) if run.times.size > 1 else np.zeros(0)
    commanded = motion_beat_times(run.times, run.commanded, library.kinematics) if run.times.size > 1 else np.zeros(0)
    report: dict[str, Any] = {
        "input": run.input_name, "fell": run.fell, "faults": run.faults, "late_blocks": run.late_blocks,
        "max_lag_ms": run.max_lag_s * 1000,
        "min_margin_ms": run.min_margin_s * 1000 if math.isfinite(run.min_margin_s) else None,
        "input_error": run.input_error,
        "predicted_beats": int(predicted.size),
        "lead_ms": {"median": float(np.median(leads) * 1000) if leads.size else None,
                    "min": float(leads.min() * 1000) if leads.size else None},
        "first_beat_s": float(predicted[0]) if predicted.size else None,
        "bars_heard": len(run.bars), "clips": sorted({c for _, c in run.choices}),
        "reference": None,
    }
    if reference is not None:
        report["reference"] = against_truth(predicted, motion, np.asarray(reference, dtype=float), commanded)
    return report


def against_truth(predicted: np.ndarray, motion: np.ndarray, truth: np.ndarray,
                  commanded: np.ndarray | None = None) -> dict[str, Any]:
    """Lock-in (the first predicted beat within LOCK_WINDOW of a true beat), beat F-measure of
    the predictions after it, and after it the measured motion beats' offsets from the true beats
    the dance accents (as the offline report measures sync: the true beats with a commanded
    motion beat within 100 ms; all true beats when ``commanded`` motion beats are not given), and
    ``dance``: the offline report's measures against the true beats (``report.against_reference``:
    bas and its chance level, hit rate, precision and density) from lock-in to the last motion beat."""
    import mir_eval

    from dance.report import against_reference, sync_offsets

    near = [t for t in predicted if truth.size and np.min(np.abs(truth - t)) <= LOCK_WINDOW]
    lock = float(near[0]) if near else None
    out: dict[str, Any] = {"lock_in_s": lock}
    if lock is None:
        return {**out, "f_measure": 0.0, "motion_offset_ms": None, "dance": None}
    after_truth = truth[truth >= lock]
    after_predicted = predicted[predicted >= lock]
    out["f_measure"] = float(mir_eval.beat.f_measure(after_truth, after_predicted)) if after_truth.size else 0.0
    moving = motion[motion >= lock - 0.1]
    if not moving.size or not after_truth.size:
        return {**out, "motion_offset_ms": None, "dance": None}
    out["dance"] = against_reference(truth, lock, float(moving[-1]) + LOCK_WINDOW, moving)
    accents = commanded[commanded >= lock - 0.1] if commanded is not None else after_truth
    offsets, _ = sync_offsets(after_truth, accents, moving)
    offsets_ms = np.abs(offsets) * 1000
    out["motion_offset_ms"] = {"median": float(np.median(offsets_ms)) if offsets_ms.size else None,
                               "p95": float(np.percentile(offsets_ms, 95)) if offsets_ms.size else None,
                               "accented_beats": float(offsets_ms.size / after_truth.size)}
    return out
