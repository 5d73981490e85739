"""Choreography as the music plays: a receding horizon of one bar.

The offline planner fits whole clips to the segments of a song it has heard in full. Live, the
unit is the bar: the candidates are pieces, one bar of a clip each (a clip of 16 beats gives
four pieces of a 4/4 bar), and each bar the next bar's piece is chosen by the same objective
(objective.py) over a short problem: the last BAR_WINDOW bars heard, with the pieces danced in
them fixed, and the next bar, with every piece tried. So the criteria are the offline ones:
beat (within MAX_WARP_LIVE of the piece's tempo, a bar's beats its beats), intensity (the bar's loudness and onset activity
against the bars heard so far), repetition (a bar that belongs to an earlier section, as
LiveSections finds, is expected to go on as that section did, and the piece danced then is
favoured), transition and connectivity (from the piece danced now: the next piece of the
same clip joins exactly).

Live, the beat is predicted, not known, and a prediction can move by a frame or two; so the
pieces are those of clips whose leg joints move less than LEG_RANGE in every bar (arms, head,
torso and gentle knee bends), the footwork left to the planned dance of a file.

The pieces are laid onto the predicted beats: clip beat u is a piecewise-linear function of
time through the beats, and every new prediction re-times the rest of the current bar and the
next from a moment just ahead (the executor replaces only the tail), so the dance keeps phase
with the music as the tempo drifts. A new piece cross-fades in over its first beat unless it
goes on from the last one (OnlineChoreographer._joins). When the
beat is lost, half a bar of the gentlest piece goes on at the last tempo, then a move to the
rest pose: at rest within two bars of the music's stop.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from dance_description import RobotDescription
from dance_planner.objective import Objective
from dance_planner.problem import Candidates, Problem, Segments
from motion_library.clip import Clip
from motion_library.features import PROFILE_FRAMES_PER_BEAT
from motion_library.library import ClipEntry
from music_analyzer.features import intensity_of
from servo_driver.trajectory import Trajectory

BAR_WINDOW = 8
PRIOR_BARS = 4
SAME_SECTION = 1.2  # RMS distance (in the bars' standard deviations) within which a bar joins a section
LOSE_BARS = 1.25  # bars from a lost beat to rest
LEAD_IN = 0.06  # s from now a new trajectory starts: the running one is danced until then
RATE_HZ = 50.0
LEG_RANGE = 0.15  # rad: live, only pieces whose leg joints move less than this (see OnlineChoreographer)
# live, a bar's beats are a piece's beats (level 1), and the calm pieces' tempi (84-108 BPM in the
# bundled library) fit songs of 76-119 BPM within the offline 10 %; this warp lets them follow
# songs of about 50-150 BPM, the servos' speed limit checked as offline
MAX_WARP_LIVE = 0.4
JOIN_POSE = 0.01  # rad: a piece that starts this near where the last one ends (and at its speed) goes on without a cross-fade
JOIN_VELOCITY = 0.05  # rad a clip beat


@dataclass(frozen=True)
class Piece:
    entry: ClipEntry
    first_beat: int  # the clip beat it starts on
    beats: int

    @property
    def clip(self) -> Clip:
        return self.entry.clip

    def pose_at(self, u: np.ndarray) -> np.ndarray:
        """Poses at clip beats ``u`` (held at the clip's ends)."""
        return self.clip.pose_at(np.clip(u, 0.0, float(self.clip.beats)))


def pieces_of(entries: Sequence[ClipEntry], beats_per_bar: int) -> tuple[list[Piece], Candidates]:
    """Every bar-long piece of every clip, and the planner's view of them."""
    pieces = [Piece(e, b * beats_per_bar, beats_per_bar) for e in entries for b in range(e.clip.beats // beats_per_bar)]
    start, end, v0, v1, peak, profiles = [], [], [], [], [], []
    for piece in pieces:
        profile = piece.entry.speed_profile
        if profile is not None:  # the piece's stretch of its clip's speed profile (PROFILE_FRAMES_PER_BEAT a beat)
            first = piece.first_beat * PROFILE_FRAMES_PER_BEAT
            profiles.append(profile[first: first + piece.beats * PROFILE_FRAMES_PER_BEAT + 1])
        clip = piece.clip
        a, b = float(piece.first_beat), float(piece.first_beat + piece.beats)
        start.append(clip.pose_at(a))
        end.append(clip.pose_at(b))
        v0.append(clip.velocity_at(a))
        v1.append(clip.velocity_at(b))
        fine = np.linspace(a, b, piece.beats * 16 + 1)
        peak.append(float(np.abs(clip.velocity_at(fine)).max() * clip.tempo_bpm / 60.0))
    candidates = Candidates(
        keys=[f"{p.entry.key}@{p.first_beat}" for p in pieces],
        tempo_bpm=np.array([p.clip.tempo_bpm for p in pieces]),
        features=np.array([[p.entry.features.intensity, p.entry.features.span, p.entry.features.density] for p in pieces]),
        peak_speed=np.array(peak), start_pose=np.array(start), end_pose=np.array(end),
        start_velocity=np.array(v0), end_velocity=np.array(v1), base=[p.entry.key for p in pieces],
        speed_profile=profiles if len(profiles) == len(pieces) else None)
    return pieces, candidates


class LiveSections:
    """Sections of the bars heard so far, found online: a bar joins the section whose centroid
    is nearest if within SAME_SECTION (features standardised over the bars so far), else starts
    a new one (``partial_fit``, in scikit-learn's manner)."""

    def __init__(self, threshold: float = SAME_SECTION) -> None:
        self.threshold = threshold
        self.features: list[np.ndarray] = []
        self.labels_: list[int] = []

    def _standardised(self) -> np.ndarray:
        """The bars' features over their spread, the spread shrunk towards a prior of a quarter
        of each feature's size (as if PRIOR_BARS bars had it), so that a few bars of one section
        do not make their own small differences look like a change of section."""
        x = np.array(self.features)
        mean = x.mean(axis=0)
        prior = (0.25 * np.abs(mean) + 0.05) ** 2
        spread = np.sqrt((len(x) * x.var(axis=0) + PRIOR_BARS * prior) / (len(x) + PRIOR_BARS))
        return (x - mean) / spread

    def centroids_(self) -> np.ndarray:
        if not self.features:
            return np.zeros((1, 1))
        z, labels = self._standardised(), np.array(self.labels_)
        return np.array([z[labels == c].mean(axis=0) for c in range(max(labels) + 1)])

    def partial_fit(self, features: np.ndarray) -> int:
        """The section of a new bar's ``features`` (30,)."""
        self.features.append(np.nan_to_num(np.asarray(features, dtype=float)))
        if len(self.features) == 1:
            self.labels_.append(0)
            return 0
        z = self._standardised()
        labels = np.array(self.labels_)
        distances = [float(np.sqrt(np.mean((z[-1] - z[:-1][labels == c].mean(axis=0)) ** 2))) for c in range(max(labels) + 1)]
        best = int(np.argmin(distances))
        label = best if distances[best] <= self.threshold else max(labels) + 1
        self.labels_.append(label)
        return label

    def expected_next(self) -> int:
        """The section the next bar is expected to be in: what followed this section's last
        earlier bar, else this section."""
        if not self.labels_:
            return 0
        now = self.labels_[-1]
        earlier = [k for k in range(len(self.labels_) - 1) if self.labels_[k] == now]
        return self.labels_[earlier[-1] + 1] if earlier else now


@dataclass
class HeardBar:
    start: float
    tempo_bpm: float
    loudness_db: float
    onsets_per_second: float
    section: int
    bar: int  # its number among the bars danced, -1 if none was


@dataclass(frozen=True)
class Knot:
    time: float
    bar: int
    u: float  # clip beat of that bar's piece


class OnlineChoreographer:
    """Chooses and times the pieces; ``on_beat`` returns the trajectory to hand the executor."""

    def __init__(self, entries: Sequence[ClipEntry], robot: RobotDescription, weights: dict[str, float] | None = None,
                 rate_hz: float = RATE_HZ, leg_range: float = LEG_RANGE) -> None:
        if not entries:
            raise ValueError("the motion library is empty")
        self.entries = list(entries)
        self.robot = robot
        self.joints = robot.joints
        self.weights = weights or {}
        self.rate_hz = rate_hz
        self.leg_range = leg_range
        self.sections = LiveSections()
        self.heard: list[HeardBar] = []
        self._by_meter: dict[int, tuple[list[Piece], Candidates]] = {}
        self.meter = 4
        self.bar_first_beat: dict[int, int] = {}  # bar number: the index of its first beat
        self.bar_piece: dict[int, int] = {}  # bar number: piece index (of the current meter's pieces)
        self.knots: list[Knot] = []
        self.dancing = False
        self.resting = True
        self.last_tempo = 100.0
        self.choices: list[tuple[float, str]] = []  # (bar line time, piece key), for the report
        self.pieces(self.meter)  # before the music: the first beat must not wait for them

    def pieces(self, meter: int) -> tuple[list[Piece], Candidates]:
        if meter not in self._by_meter:
            legs = leg_joints(self.robot)
            calm = [e for e in self.entries if _leg_range(e, legs, meter) <= self.leg_range]
            self._by_meter[meter] = pieces_of(calm or self.entries, meter)
        return self._by_meter[meter]

    # -- what is heard --
    def hear_bar(self, start: float, tempo_bpm: float, features: np.ndarray, loudness_db: float,
                 onsets_per_second: float) -> None:
        section = self.sections.partial_fit(features)
        self.heard.append(HeardBar(start, tempo_bpm, loudness_db, onsets_per_second, section, self._bar_at(start + 0.05)))

    def _bar_at(self, t: float) -> int:
        knots = [k for k in self.knots if k.time <= t]
        return knots[-1].bar if knots else -1

    # -- the choice --
    def choose(self, meter: int, tempo_bpm: float, planned: Sequence[int] = ()) -> int:
        """The piece for the next bar, by the objective over the last bars heard (with the pieces
        danced in them), the bars ``planned`` but not yet heard (their pieces), and the next."""
        pieces, candidates = self.pieces(meter)
        history = [h for h in self.heard[-BAR_WINDOW:] if h.bar in self.bar_piece]
        expected = self.sections.expected_next()
        last = self.heard[-1] if self.heard else None
        ahead = len(planned) + 1
        n = len(history) + ahead
        loudness = [h.loudness_db for h in self.heard] + [last.loudness_db if last else 0.0] * ahead
        activity = [h.onsets_per_second for h in self.heard] + [last.onsets_per_second if last else 0.0] * ahead
        intensity = intensity_of(np.array(loudness), np.array(activity))[-n:]
        clusters = np.array([h.section for h in history] + [expected] * ahead)
        centroids = self.sections.centroids_()
        if centroids.shape[0] <= clusters.max():
            centroids = np.vstack([centroids, np.zeros((clusters.max() + 1 - centroids.shape[0], centroids.shape[1]))])
        segments = Segments(tempo_bpm=np.array([h.tempo_bpm for h in history] + [tempo_bpm] * ahead),
                            labels="".join(chr(ord("A") + int(c) % 26) for c in clusters), clusters=clusters,
                            intensity=intensity, centroids=centroids)
        problem = Problem(segments, candidates, self.weights, float(self.joints.velocity_limit.min()),
                          max_warp=MAX_WARP_LIVE, levels=(1.0,))  # a bar's beats are a piece's beats
        danced = [self.bar_piece[h.bar] for h in history] + list(planned)
        xs = np.tile(np.array(danced + [0]), (len(pieces), 1))
        xs[:, -1] = np.arange(len(pieces))
        values = Objective.of(problem).values(xs)
        if np.isfinite(values).any():
            return int(np.argmax(values))
        return self._out_of_warp(pieces, candidates, tempo_bpm, danced)

    def _out_of_warp(self, pieces: list[Piece], candidates: Candidates, tempo_bpm: float, danced: list[int]) -> int:
        """The next bar's piece where none is within the warp at ``tempo_bpm``: the clip being danced
        goes on to its next bar (from its first at its end), so its moves keep their stops on the
        counts, if the servos can follow it at this tempo; else the piece that moves least at it.
        (One bar repeated would cross-fade into itself at every bar line.)"""
        speed = candidates.peak_speed * tempo_bpm / candidates.tempo_bpm
        least = int(np.argmin(speed))
        if not danced:
            return least
        last = pieces[danced[-1]]
        same = [j for j, q in enumerate(pieces) if q.entry is last.entry]
        following = [j for j in same if pieces[j].first_beat == last.first_beat + last.beats]
        going_on = following[0] if following else min(same, key=lambda j: pieces[j].first_beat)
        return going_on if speed[going_on] <= float(self.joints.velocity_limit.min()) else least

    def _joins(self, a: int, b: int) -> bool:
        """Piece ``b`` goes on from piece ``a`` as it ends, with no cross-fade: the next bar of the
        same clip, or any piece that starts in the pose and at the speed ``a`` ends (a clip that
        loops, from its last bar to its first; a bar of a clip that repeats itself). A cross-fade
        where none is needed would move the stops of its first beat off the counts."""
        pieces, candidates = self.pieces(self.meter)
        if pieces[a].entry is pieces[b].entry and pieces[b].first_beat == pieces[a].first_beat + pieces[a].beats:
            return True
        return bool(np.abs(candidates.end_pose[a] - candidates.start_pose[b]).max() <= JOIN_POSE
                    and np.abs(candidates.end_velocity[a] - candidates.start_velocity[b]).max() <= JOIN_VELOCITY)

    def gentlest(self, meter: int) -> int:
        pieces, candidates = self.pieces(meter)
        return int(np.argmin(candidates.features[:, 0]))

    # -- the timing --
    def on_beat(self, time: float, index: int, bar_position: int, beats_per_bar: int, tempo_bpm: float, has_beat: bool,
                now: float, current: np.ndarray) -> Trajectory | None:
        """A beat predicted at ``time`` (s, the executor's clock); ``current`` the commanded pose.
        The trajectory to submit, or None when nothing changes."""
        if not has_beat:
            return self._lose(now, current) if self.dancing else None
        if beats_per_bar != self.meter:  # another meter: other pieces, and the bars start afresh
            self.meter, self.bar_piece, self.bar_first_beat, self.knots = beats_per_bar, {}, {}, []
        period = 60.0 / tempo_bpm
        self.last_tempo = tempo_bpm
        start = now + LEAD_IN
        if time + (2 * self.meter - bar_position) * period < start + 2.0 / self.rate_hz:
            return None  # heard after this bar and the next are over: nothing to dance, the running trajectory stands
        first = index - bar_position
        bar = next((b for b, f in self.bar_first_beat.items() if f == first), None)
        if bar is None:
            bar = max(self.bar_first_beat, default=-1) + 1
            self.bar_first_beat[bar] = first
        heard = max((h.bar for h in self.heard), default=-1)
        for b in (bar, bar + 1):  # this bar's piece and, one bar ahead, the next
            if b not in self.bar_piece:
                planned = [self.bar_piece[k] for k in sorted(self.bar_piece) if heard < k < b]
                self.bar_piece[b] = self.choose(self.meter, tempo_bpm, planned)
                line = time + ((b - bar) * self.meter - bar_position) * period
                self.choices.append((line, self.pieces(self.meter)[0][self.bar_piece[b]].clip.name))
        knots = self._knots(time, bar, bar_position, period, start)
        return self._trajectory(knots, start, current, fade_in=not self.dancing)

    def _knots(self, time: float, bar: int, position: int, period: float, start: float) -> list[Knot]:
        pieces = self.pieces(self.meter)[0]
        meter = self.meter
        old = self._u_at(start)
        out = [old] if old is not None and old.time < time else []
        # the beats of this bar before the predicted one are knots too while they are still ahead
        # of where the dance is: a beat predicted more than a beat and LEAD_IN ahead leaves the
        # previous one (the bar line, at the bar's second beat) to be danced by this trajectory
        since = out[0] if out else Knot(start, -1, -np.inf)
        for b in (bar, bar + 1):
            piece = pieces[self.bar_piece[b]]
            line = time + ((b - bar) * meter - position) * period  # the bar's first beat
            for p in range(meter + 1):
                knot = Knot(line + p * period, b, piece.first_beat + p)
                if b > bar or p >= position or (knot.time > since.time and (knot.bar, knot.u) > (since.bar, since.u)):
                    out.append(knot)
        self.knots = [k for k in self.knots if k.time < start] + [k for k in out if k.time >= start]
        return out

    def _u_at(self, t: float) -> Knot | None:
        """Where the trajectory handed over last is at time ``t``: its bar and clip beat."""
        before = [k for k in self.knots if k.time <= t]
        after = [k for k in self.knots if k.time > t]
        if not before or not after:
            return None
        return Knot(t, before[-1].bar, float(self._clip_beats(before[-1], after[0], np.array([t]))[0]))

    def _clip_beats(self, a: Knot, b: Knot, t: np.ndarray) -> np.ndarray:
        """Clip beats of ``a``'s bar at times ``t`` between knots ``a`` and ``b``; an interval that
        ends at a bar line runs ``a``'s piece to its end there."""
        s = (t - a.time) / max(b.time - a.time, 1e-6)
        if a.bar == b.bar:
            return a.u + s * (b.u - a.u)
        piece = self.pieces(self.meter)[0][self.bar_piece[a.bar]]
        return a.u + s * (piece.first_beat + piece.beats - a.u)

    def _trajectory(self, knots: list[Knot], start: float, current: np.ndarray, fade_in: bool) -> Trajectory:
        pieces = self.pieces(self.meter)[0]
        times = np.arange(start, knots[-1].time, 1.0 / self.rate_hz)
        poses = np.empty((times.size, len(self.joints.names)))
        knot_times = np.array([k.time for k in knots])
        interval = np.clip(np.searchsorted(knot_times, times, side="right") - 1, 0, len(knots) - 2)
        for i in np.unique(interval):
            at = interval == i
            a, b = knots[i], knots[i + 1]
            u = self._clip_beats(a, b, times[at])
            piece = pieces[self.bar_piece[a.bar]]
            pose = piece.pose_at(u)
            previous = self.bar_piece.get(a.bar - 1)
            into = u - piece.first_beat  # beats into the bar
            if previous is not None and not self._joins(previous, self.bar_piece[a.bar]) and into.min() < 1.0:
                w = _smoothstep(into)[:, None]  # the new piece fades in over its first beat
                carry = pieces[previous].pose_at(pieces[previous].first_beat + pieces[previous].beats + into)
                pose = (1 - w) * carry + w * pose
            poses[at] = pose
        if fade_in and times.size:
            w = _smoothstep((times - times[0]) / max(knots[min(2, len(knots) - 1)].time - times[0], 1e-6))
            poses = (1 - w)[:, None] * current[None, :] + w[:, None] * poses
        self.dancing, self.resting = True, False
        return _trajectory(self.joints.names, times, np.clip(poses, self.joints.lower, self.joints.upper))

    def _lose(self, now: float, current: np.ndarray) -> Trajectory:
        """Half a bar of the gentlest piece at the last tempo, then to rest by LOSE_BARS bars
        from now (so at rest within two bars of the music's stop, the detection included)."""
        self.dancing = False
        self.resting = True
        period = 60.0 / self.last_tempo
        meter = self.meter
        piece = self.pieces(meter)[0][self.gentlest(meter)]
        bar = meter * period
        total = LOSE_BARS * bar
        times = now + LEAD_IN + np.linspace(0.0, total, int(np.ceil(total * self.rate_hz)) + 1)
        local = times - times[0]
        groove = piece.pose_at(piece.first_beat + local / period)
        calm = _smoothstep(local / (0.25 * bar))  # from the pose the robot is in to the groove ...
        rest = _smoothstep((local - 0.5 * bar) / (total - 0.5 * bar))  # ... then to rest
        poses = (1 - calm)[:, None] * current + calm[:, None] * groove
        poses = (1 - rest)[:, None] * poses + rest[:, None] * self.joints.rest[None, :]
        self.bar_piece, self.bar_first_beat, self.knots = {}, {}, []
        return _trajectory(self.joints.names, times, np.clip(poses, self.joints.lower, self.joints.upper))


def leg_joints(robot: RobotDescription) -> np.ndarray:
    """Indices (joint table order) of the joints between the torso and the feet."""
    import mujoco

    model = mujoco.MjModel.from_xml_path(str(robot.mjcf_path))
    chain: set[int] = set()
    for foot in robot.feet:  # a body, or a geom or site on one
        body = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, foot)
        if body < 0:
            geom = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, foot)
            site = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, foot)
            body = int(model.geom_bodyid[geom]) if geom >= 0 else int(model.site_bodyid[site]) if site >= 0 else -1
        while body > 0:
            chain.add(body)
            body = int(model.body_parentid[body])
    torso = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, robot.torso_body)
    chain.discard(torso)
    out = []
    for i, name in enumerate(robot.joints.names):
        joint = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, name)
        if joint >= 0 and int(model.jnt_bodyid[joint]) in chain:
            out.append(i)
    return np.array(out, dtype=int)


def _leg_range(entry: ClipEntry, legs: np.ndarray, meter: int) -> float:
    """The largest range a leg joint moves through in any bar of ``entry``'s clip (rad)."""
    if legs.size == 0:
        return 0.0
    u = np.linspace(0.0, float(entry.clip.beats), entry.clip.beats * 8 + 1)
    q = entry.clip.pose_at(u)[:, legs]
    bars = max(entry.clip.beats // meter, 1)
    return max(float(np.ptp(part, axis=0).max()) for part in np.array_split(q, bars))



def _smoothstep(x: np.ndarray | float) -> np.ndarray:
    x = np.clip(np.asarray(x, dtype=float), 0.0, 1.0)
    return np.asarray(x * x * (3 - 2 * x))


def _trajectory(names: tuple[str, ...], times: np.ndarray, poses: np.ndarray) -> Trajectory:
    return Trajectory(names, times - times[0], poses, start_time=float(times[0]))
