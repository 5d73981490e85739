"""The online choreographer: pieces laid on predicted beats, safe trajectories, rest when lost."""

from __future__ import annotations

import numpy as np
import pytest

from dance_planner.online import LEAD_IN, LiveSections, OnlineChoreographer, pieces_of
from motion_library.library import MotionLibrary
from servo_driver.executor import TrajectoryExecutor


@pytest.fixture(scope="module")
def library() -> MotionLibrary:
    return MotionLibrary()


def _dance(choreographer: OnlineChoreographer, executor: TrajectoryExecutor, tempo: float, beats: int,
           t0: float = 1.0, lead: float = 0.3) -> list[float]:
    """Predictions of ``beats`` beats at ``tempo``, each issued ``lead`` s ahead; the executor steps
    between them. The times each beat was predicted for."""
    period = 60.0 / tempo
    times = []
    now = t0 - lead
    for i in range(beats):
        beat = t0 + i * period
        while now < beat - lead:
            executor.step(now)
            now += executor.dt
        trajectory = choreographer.on_beat(beat, i, i % 4, 4, tempo, True, now, executor.command)
        assert trajectory is not None
        assert trajectory.start_time == pytest.approx(now + LEAD_IN)
        executor.submit(trajectory, now)  # raises TrajectoryRejected on a limit, speed or acceleration breach
        times.append(beat)
    return times


def test_pieces_are_bars_of_clips(library: MotionLibrary) -> None:
    pieces, candidates = pieces_of(library.entries, 4)
    assert len(pieces) == sum(e.clip.beats // 4 for e in library.entries)
    assert all(p.beats == 4 and p.first_beat % 4 == 0 for p in pieces)
    first = pieces[0]
    assert np.allclose(candidates.start_pose[0], first.clip.pose_at(float(first.first_beat)))


def test_the_dance_is_laid_on_the_predicted_beats_and_passes_the_executor(library: MotionLibrary) -> None:
    robot = library.robot
    choreographer = OnlineChoreographer(library.entries, robot)
    executor = TrajectoryExecutor(robot.joints, 100.0, initial=robot.joints.rest)
    beats = _dance(choreographer, executor, 112.0, 16)
    # every beat of the second bar on is a knot at the clip beat the chosen piece has there
    knots = {round(k.time, 6): k for k in choreographer.knots}
    for i, beat in enumerate(beats[8:], start=8):
        knot = knots.get(round(beat, 6))
        if knot is None:
            continue  # already danced: only knots still ahead are kept
        piece = choreographer.pieces(4)[0][choreographer.bar_piece[knot.bar]]
        assert knot.u == pytest.approx(piece.first_beat + i % 4)
    assert len(choreographer.choices) >= 4
    assert choreographer.dancing


def test_out_of_every_pieces_warp_a_clip_is_danced_through_not_one_bar_repeated(library: MotionLibrary) -> None:
    robot = library.robot
    choreographer = OnlineChoreographer(library.entries, robot)
    pieces, candidates = choreographer.pieces(4)
    tempo = 1.5 * float(candidates.tempo_bpm.max())  # no piece within 10 %, at any level the live mode dances
    executor = TrajectoryExecutor(robot.joints, 100.0, initial=robot.joints.rest)
    _dance(choreographer, executor, tempo, 24)
    bars = sorted(choreographer.bar_piece)
    chosen = [pieces[choreographer.bar_piece[b]] for b in bars]
    assert len(chosen) >= 6
    for a, b in zip(chosen, chosen[1:]):
        assert b.entry is a.entry, "the clip goes on"
        assert b.first_beat == (a.first_beat + a.beats) % a.clip.beats, "to its next bar, from its first at its end"


def test_a_tempo_change_retimes_the_rest_of_the_bar(library: MotionLibrary) -> None:
    robot = library.robot
    choreographer = OnlineChoreographer(library.entries, robot)
    executor = TrajectoryExecutor(robot.joints, 100.0, initial=robot.joints.rest)
    _dance(choreographer, executor, 112.0, 6)
    later = choreographer.on_beat(1.0 + 6 * 60 / 112 + 0.02, 6, 2, 4, 116.0, True, 1.0 + 6 * 60 / 112 - 0.3, executor.command)
    assert later is not None
    ahead = [k for k in choreographer.knots if k.time > 1.0 + 6 * 60 / 112]
    gaps = np.diff([k.time for k in ahead if k.bar == ahead[0].bar])
    assert np.allclose(gaps, 60 / 116.0)


def test_a_beat_heard_after_its_bars_are_over_changes_nothing_and_the_dance_goes_on(library: MotionLibrary) -> None:
    robot = library.robot
    choreographer = OnlineChoreographer(library.entries, robot)
    executor = TrajectoryExecutor(robot.joints, 100.0, initial=robot.joints.rest)
    _dance(choreographer, executor, 112.0, 6)
    period = 60 / 112
    beat = 1.0 + 6 * period
    # the listener fell behind: the prediction reaches the choreographer three bars after its beat
    chosen = list(choreographer.choices)
    assert choreographer.on_beat(beat, 6, 2, 4, 112.0, True, beat + 12 * period, executor.command) is None
    assert choreographer.dancing and choreographer.choices == chosen, "no piece is chosen for bars already over"
    now = beat + 12 * period + 0.3
    again = choreographer.on_beat(now + 0.3, 19, 3, 4, 112.0, True, now, executor.command)
    assert again is not None
    executor.submit(again, now)


def test_a_lost_beat_brings_the_robot_to_rest_within_two_bars(library: MotionLibrary) -> None:
    robot = library.robot
    choreographer = OnlineChoreographer(library.entries, robot)
    executor = TrajectoryExecutor(robot.joints, 100.0, initial=robot.joints.rest)
    _dance(choreographer, executor, 112.0, 10)
    now = 1.0 + 10 * 60 / 112
    lost = choreographer.on_beat(0.0, 0, 0, 4, 112.0, False, now, executor.command)
    assert lost is not None
    executor.submit(lost, now)
    assert lost.end_time - now <= 1.5 * 4 * 60 / 112
    assert np.allclose(lost.positions[-1], robot.joints.rest, atol=1e-6)
    assert not choreographer.dancing
    assert choreographer.on_beat(0.0, 0, 0, 4, 112.0, False, now + 1, executor.command) is None


def test_live_sections_find_a_repeated_section() -> None:
    rng = np.random.default_rng(0)
    a, b = rng.normal(0, 1, 30), rng.normal(0, 1, 30) + 3
    sections = LiveSections()
    labels = [sections.partial_fit(x + rng.normal(0, 0.05, 30)) for x in [a] * 4 + [b] * 4 + [a] * 4]
    assert labels[4] != labels[0]
    assert labels[-1] == labels[0] and labels[5] == labels[4]
    assert sections.expected_next() == labels[0]


def test_an_empty_library_is_refused(library: MotionLibrary) -> None:
    with pytest.raises(ValueError, match="empty"):
        OnlineChoreographer([], library.robot)


def test_live_pieces_follow_a_tempo_up_to_the_live_warp_at_their_own_beat(library: MotionLibrary) -> None:
    from dance_planner.online import MAX_WARP_LIVE
    from dance_planner.problem import MAX_WARP, Problem, Segments

    choreographer = OnlineChoreographer(library.entries, library.robot)
    _, candidates = choreographer.pieces(4)
    tempo = 1.3 * float(candidates.tempo_bpm.min())  # 30 % faster than the slowest piece
    segments = Segments(tempo_bpm=np.array([tempo]), labels="A", clusters=np.array([0]), intensity=np.array([0.5]),
                        centroids=np.zeros((1, 1)))
    limit = float(library.robot.joints.velocity_limit.min())
    live = Problem(segments, candidates, {}, limit, max_warp=MAX_WARP_LIVE, levels=(1.0,))
    offline = Problem(segments, candidates, {}, limit)
    slowest = int(np.argmin(candidates.tempo_bpm))
    assert live.level[0, slowest] == 1.0 and live.warp[0, slowest] == pytest.approx(0.3)
    assert live.possible[0, slowest] and 0.0 < live.unary["beat"][0, slowest] <= 1.0 - 0.3 / MAX_WARP_LIVE + 1e-6
    assert offline.warp[0, slowest] > MAX_WARP and not offline.possible[0, slowest]


@pytest.mark.parametrize(("tempo", "meter"), [(120.0, 2), (120.0, 4), (90.0, 3), (100.0, 3), (140.0, 4)])
def test_every_beat_is_danced_when_beats_are_predicted_about_a_beat_ahead(library: MotionLibrary, tempo: float,
                                                                          meter: int) -> None:
    """The live tracker predicts the next beat as it hears one: about a beat ahead, now a little
    more, now a little less than a beat and LEAD_IN, so the bar line may still lie ahead of a new
    trajectory's start when the prediction is of the bar's second beat."""
    from motion_library.features import motion_beat_times

    robot = library.robot
    choreographer = OnlineChoreographer(library.entries, robot)
    executor = TrajectoryExecutor(robot.joints, 100.0, initial=robot.joints.rest)
    rng = np.random.default_rng(1)
    period = 60.0 / tempo
    beats = 1.0 + np.arange(12 * meter) * period
    now, times, commands = 0.0, [], []
    for i, beat in enumerate(beats):
        while now < beat - (period + LEAD_IN + rng.uniform(-0.03, 0.03)):
            executor.step(now)
            times.append(now)
            commands.append(executor.command.copy())
            now += executor.dt
        trajectory = choreographer.on_beat(float(beat), i, i % meter, meter, tempo, True, now, executor.command)
        if trajectory is not None:
            executor.submit(trajectory, now)
    motion = motion_beat_times(np.array(times), np.array(commands), library.kinematics)
    danced = beats[2 * meter: -meter]  # after the fade-in, before the predictions end
    missed = [b for b in danced if np.min(np.abs(motion - b)) > 0.035]
    assert not missed, f"{len(missed)} of {danced.size} beats without a motion beat within 35 ms"
