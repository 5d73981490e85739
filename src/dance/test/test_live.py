"""``dance live`` in real MuJoCo physics, the song streamed at real-time speed: a development
corpus groove with a tempo ramp, stopped in the middle and started again; and its rehearsal,
the same tracker, choreographer and executor on the same song without a clock."""

from __future__ import annotations

import random
from pathlib import Path

import numpy as np
import pytest
import soundfile as sf

from dance.calibration import read_latency_offset
from dance.live import Rehearsal, against_truth, dance_live, played, rehearse
from motion_library.features import motion_beat_times
from motion_library.library import MotionLibrary
from music_analyzer.beat_features import SR
from music_analyzer.corpus import mma, render
from music_analyzer.corpus.split import split
from music_analyzer.live.audio_input import FileInput
from music_analyzer.live.tracker import final_predictions
from servo_driver.mujoco_backend import MujocoBackend

FIRST = (36.0, 56.0)  # s of the rendered song: 105 BPM ramping to 118 BPM from about 45.7 s
SECOND = (56.0, 68.0)
STOP = 6.0  # s of silence between them (more than two bars)


@pytest.fixture(scope="module")
def stopped_song(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, np.ndarray, float, float]:
    """The spliced song, its true beats (s, in the file's time), the stop and the restart."""
    folder = tmp_path_factory.mktemp("live")
    grooves = mma.catalog()
    parts = split([g.name for g in grooves], {g.name: g.meter for g in grooves})
    groove = next(g for g in grooves if parts[g.name] == "dev" and g.name == "stdlib/60srock")
    song = mma.compose(groove, random.Random(7), tempo_change=True)
    truth = mma.render_midi(song, folder / "song.mid")
    audio = render.synthesize(folder / "song.mid", folder / "song.render.wav", "fluidr3", sr=SR)
    ibi = np.diff(truth.beats)
    assert 60 / ibi[0] < 110 and 60 / ibi[-1] > 114, "the groove ramps its tempo up"
    a, b = (int(t * SR) for t in FIRST)
    c, d = (int(t * SR) for t in SECOND)
    spliced = np.concatenate([audio[a:b], np.zeros(int(STOP * SR), dtype=np.float32), audio[c:d]])
    stop, restart = FIRST[1] - FIRST[0], FIRST[1] - FIRST[0] + STOP
    beats = np.concatenate([truth.beats[(truth.beats >= FIRST[0]) & (truth.beats < FIRST[1])] - FIRST[0],
                            truth.beats[(truth.beats >= SECOND[0]) & (truth.beats < SECOND[1])] - SECOND[0] + restart])
    path = folder / "stopped.wav"
    sf.write(path, spliced, SR)
    return path, beats, stop, restart


def test_it_dances_on_the_beat_and_rests_in_the_stop(stopped_song: tuple[Path, np.ndarray, float, float]) -> None:
    path, true_beats, stop, restart = stopped_song
    library = MotionLibrary()
    backend = MujocoBackend(robot=library.robot, realtime=True)
    backend.connect()
    try:
        audio = FileInput(path, clock=backend.now)
        run = dance_live(audio, library, backend, latency_offset=read_latency_offset())
    finally:
        backend.close()
    assert not run.fell, run.faults
    assert not [f for f in run.faults if " slid " not in f], run.faults  # a sole may slide up to the library's bound
    # a block may take longer than its own duration to handle (a bar's analysis): what must hold is that
    # the worker catches up, so that every beat reaches the choreographer before its command is due
    assert run.min_margin_s > 0.0, (run.min_margin_s, run.max_lag_s, run.late_blocks)
    assert run.max_lag_s < 0.5, (run.max_lag_s, run.late_blocks)

    beats = [p for p in final_predictions(run.predictions) if p.has_beat]
    predicted = np.array([p.time for p in beats])
    assert all(p.time - p.issued >= 0.1 for p in beats), "every beat published at least 100 ms ahead"
    motion = motion_beat_times(run.times, run.measured, library.kinematics)
    commanded = motion_beat_times(run.times, run.commanded, library.kinematics)

    first = true_beats[true_beats < stop]
    before = against_truth(predicted[predicted < stop], motion[motion < stop], first, commanded[commanded < stop])
    assert before["lock_in_s"] is not None and before["lock_in_s"] <= 8.0, before  # the 5 s median is bench/eval_live.py's
    assert before["f_measure"] >= 0.8, before
    # at the true beats the dance accents (a commanded motion beat within 100 ms), as the offline report measures
    assert before["motion_offset_ms"]["median"] <= 50.0 and before["motion_offset_ms"]["accented_beats"] >= 0.85, before
    # and as the offline report scores a dance against the truth: a stop on nearly every true beat, well above chance
    dance = before["dance"]
    assert dance["hit_rate"] >= 0.85 and dance["bas"] >= max(0.65, dance["bas_chance"] + 0.3), dance
    assert dance["precision"] >= dance["precision_chance"] + 0.3, dance

    rest = library.robot.joints.rest
    away = np.abs(run.measured - rest[None, :]).max(axis=1)
    tempo = 60.0 / np.median(np.diff(first[-8:]))
    two_bars = 2 * 4 * 60.0 / tempo
    resting = (run.times >= stop + two_bars) & (run.times < restart)
    assert resting.any(), "the stop is longer than two bars"
    assert away[resting].max() < 0.05, f"at rest within two bars of the stop: {away[resting].max():.3f} rad"
    after = true_beats[true_beats >= restart]
    again = against_truth(predicted[predicted >= restart], motion[motion >= restart], after,
                          commanded[commanded >= restart])
    assert again["lock_in_s"] is not None and again["lock_in_s"] - restart <= 5.0, again
    assert again["f_measure"] >= 0.8, again
    moving = (run.times >= restart) & (run.times < restart + 5.0) & (away > 0.05)
    assert moving.any(), "moving again within 5 s of the restart"


def test_a_rehearsal_commands_what_the_live_dance_would_and_the_same_every_time(
        stopped_song: tuple[Path, np.ndarray, float, float]) -> None:
    path, true_beats, stop, restart = stopped_song
    library = MotionLibrary()
    samples, _ = sf.read(path, dtype="float32")
    lag = read_latency_offset()
    rehearsal = rehearse(samples, library, latency_offset=lag)
    commanded = motion_beat_times(rehearsal.times, rehearsal.commanded, library.kinematics)
    beats = np.array([p.time for p in final_predictions(rehearsal.predictions) if p.has_beat])
    first = true_beats[true_beats < stop]
    before = against_truth(beats[beats < stop], commanded[commanded < stop] - lag, first, commanded[commanded < stop])
    dance = before["dance"]
    assert before["f_measure"] >= 0.8 and dance["hit_rate"] >= 0.9, before
    assert dance["bas"] >= max(0.7, dance["bas_chance"] + 0.3), dance
    away = np.abs(rehearsal.commanded - library.robot.joints.rest[None, :]).max(axis=1)
    two_bars = 2 * 4 * 60.0 / (60.0 / np.median(np.diff(first[-8:])))
    assert away[(rehearsal.times >= stop + two_bars) & (rehearsal.times < restart)].max() < 0.05, "at rest in the stop"
    assert away[rehearsal.times >= rehearsal.times[-1] - 0.5].max() < 0.05, "at rest after the song"
    again = rehearse(samples, library, latency_offset=lag)
    assert np.array_equal(again.commanded, rehearsal.commanded)
    balance = played(rehearsal, library)
    assert not balance.fell and balance.max_foot_slide < 0.02, balance


def test_a_rehearsal_that_topples_the_robot_is_played_as_a_fall() -> None:
    library = MotionLibrary()
    joints = library.robot.joints
    lean = joints.rest.copy()
    for name, value in {"l_hip_roll": 0.7, "r_hip_roll": 0.4, "l_ankle_roll": -0.5, "r_ankle_roll": -0.5,
                        "l_hip_pitch": -0.9, "r_hip_pitch": -0.9, "l_knee": 0.0, "r_knee": 0.0}.items():
        lean[joints.index(name)] = value
    times = np.arange(0.0, 3.0, 0.01)
    share = np.clip(times, 0.0, 1.0)[:, None]
    balance = played(Rehearsal([], times, (1 - share) * joints.rest + share * lean), library)
    assert balance.fell and balance.fall_time is not None
