"""The default library's choreography: arm, leg and head patterns on the count, combined into clips.

``python -m motion_library.choreography`` rewrites ``clips/*.yaml`` from the phrases below. The YAML
files are the library (hand-editable, read by everything else); this module is how they were
composed. A phrase is 16 beats, two eight-counts: the second eight-count varies the first.
Legs keep both feet flat: a knee bounce flexes hip, knee and ankle together (torso stays
upright), a sway rolls hips and ankles as a parallelogram, a twist turns both hip yaws.
Every count is a stop (``STOP``): the body's speed minima, its motion beats, are on the counts.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np
import yaml
from scipy.interpolate import PchipInterpolator

from dance_description import load_robot

Pose = dict[str, float]
Pattern = Callable[[float], Pose]
CLIPS = Path(__file__).resolve().parent / "clips"

REST_ARMS: Pose = {"l_shoulder_pitch": 0.0, "l_shoulder_roll": 0.25, "l_elbow": 0.5,
                   "r_shoulder_pitch": 0.0, "r_shoulder_roll": -0.25, "r_elbow": 0.5}


def legs(crouch: float = 0.0, sway: float = 0.0, twist: float = 0.0) -> Pose:
    pose: Pose = {}
    for side in ("l", "r"):
        pose[f"{side}_hip_pitch"] = 0.35 + crouch
        pose[f"{side}_knee"] = 0.7 + 2 * crouch
        pose[f"{side}_ankle_pitch"] = 0.35 + crouch
        pose[f"{side}_hip_roll"] = sway
        pose[f"{side}_ankle_roll"] = -sway
        pose[f"{side}_hip_yaw"] = twist
    return pose


def arms(l_pitch: float, l_roll: float, l_elbow: float, r_pitch: float, r_roll: float, r_elbow: float) -> Pose:
    return {"l_shoulder_pitch": l_pitch, "l_shoulder_roll": l_roll, "l_elbow": l_elbow,
            "r_shoulder_pitch": r_pitch, "r_shoulder_roll": r_roll, "r_elbow": r_elbow}


def alternate(every: float, first: Pose, second: Pose) -> Pattern:
    """``first`` on beat 0, ``second`` on beat ``every``, back by ``2 every``: moving all the way,
    turning on those beats (the counts between are on the way). A pose held for beats and left in
    the last one would put the motion's speed minimum (its motion beat) mid-hold, half a beat off
    the music's."""
    def pose(b: float) -> Pose:
        toward = 1.0 - abs((b / every) % 2.0 - 1.0)  # 0 on first's beats, 1 on second's
        return {n: (1.0 - toward) * first[n] + toward * second[n] for n in first}
    return pose


def beat_parity(b: float) -> int:
    return int(b // 1) % 2


# -- arm patterns --------------------------------------------------------------------------
ARMS: dict[str, Pattern] = {
    "rest": lambda b: REST_ARMS,
    "wave_high": lambda b: arms(0.2, 2.3, 0.3 if beat_parity(b) == 0 else 1.3, 0.0, -0.25, 0.5),
    "wave_both": lambda b: arms(0.2, 2.2, 0.3 + 1.0 * beat_parity(b), 0.2, -2.2, 1.3 - 1.0 * beat_parity(b)),
    "clap": alternate(1, arms(1.1, 0.55, 0.4, 1.1, -0.55, 0.4), arms(1.1, -0.12, 0.4, 1.1, 0.12, 0.4)),
    "clap_high": alternate(1, arms(2.2, 0.5, 0.3, 2.2, -0.5, 0.3), arms(2.2, -0.1, 0.3, 2.2, 0.1, 0.3)),
    "punch_alt": alternate(1, arms(1.45, 0.1, 0.05, 0.35, -0.1, 1.8), arms(0.35, 0.1, 1.8, 1.45, -0.1, 0.05)),
    "punch_up": alternate(1, arms(2.7, 0.2, 0.1, 0.6, -0.3, 1.9), arms(0.6, 0.3, 1.9, 2.7, -0.2, 0.1)),
    "raise_roof": alternate(1, arms(2.5, 0.5, 1.4, 2.5, -0.5, 1.4), arms(2.7, 0.4, 0.3, 2.7, -0.4, 0.3)),
    "arm_swing": alternate(1, arms(0.8, 0.2, 0.6, -0.6, -0.2, 0.6), arms(-0.6, 0.2, 0.6, 0.8, -0.2, 0.6)),
    "shoulder_bounce": alternate(1, arms(0.3, 0.6, 1.5, 0.3, -0.6, 1.5), arms(0.3, 0.2, 1.5, 0.3, -0.2, 1.5)),
    "disco_point": alternate(2, arms(2.3, 0.8, 0.05, 0.0, -0.3, 0.6), arms(-0.4, -0.1, 0.1, 0.0, -0.3, 0.6)),
    "robot_arms": alternate(1, arms(0.7, 0.2, 1.57, -0.2, -0.2, 1.57), arms(-0.2, 0.2, 1.57, 0.7, -0.2, 1.57)),
    "pendulum": alternate(2, arms(1.5, 0.3, 0.3, 0.0, -0.25, 0.5), arms(-1.0, 0.3, 0.3, 0.0, -0.25, 0.5)),
    "flap": alternate(1, arms(0.1, 1.3, 1.9, 0.1, -1.3, 1.9), arms(0.1, 0.3, 1.9, 0.1, -0.3, 1.9)),
    "swim": alternate(2, arms(2.0, 0.3, 0.3, -0.5, -0.3, 0.3), arms(-0.5, 0.3, 0.3, 2.0, -0.3, 0.3)),
    "hips_hands": lambda b: arms(-0.2, 0.9, 1.9, -0.2, -0.9, 1.9),
    "cross_open": alternate(2, arms(0.9, -0.15, 1.8, 0.9, 0.15, 1.8), arms(0.9, 1.2, 0.4, 0.9, -1.2, 0.4)),
    "star": alternate(4, arms(0.0, 2.4, 0.1, 0.0, -2.4, 0.1), arms(0.0, 0.25, 0.5, 0.0, -0.25, 0.5)),
    "reach_side": alternate(2, arms(0.3, 1.6, 0.1, 0.0, -0.2, 1.2), arms(0.0, 0.2, 1.2, 0.3, -1.6, 0.1)),
    "hammer": alternate(1, arms(1.6, 0.2, 1.9, 1.6, -0.2, 1.9), arms(0.6, 0.2, 0.8, 0.6, -0.2, 0.8)),
}

# -- leg patterns --------------------------------------------------------------------------
LEGS: dict[str, Pattern] = {
    "still": lambda b: legs(),
    "bounce": lambda b: legs(crouch=0.16 if float(b).is_integer() else 0.02),
    "bounce_slow": alternate(1, legs(crouch=0.2), legs(crouch=0.02)),
    "sway": alternate(2, legs(sway=0.12), legs(sway=-0.12)),
    "sway_bounce": lambda b: legs(crouch=0.14 if beat_parity(b) == 0 else 0.02, sway=0.11 if int(b // 1) % 4 < 2 else -0.11),
    "twist": alternate(2, legs(twist=0.16), legs(twist=-0.16)),
    "twist_fast": alternate(1, legs(crouch=0.08, twist=0.13), legs(crouch=0.08, twist=-0.13)),
    "squat": alternate(4, legs(crouch=0.35), legs(crouch=0.0)),
    "weight_left": alternate(4, legs(crouch=0.06, sway=0.13), legs(crouch=0.02, sway=0.0)),
}

# -- head patterns -------------------------------------------------------------------------
HEAD: dict[str, Pattern] = {
    "still": lambda b: {"head_pan": 0.0, "head_tilt": 0.0},
    "nod": alternate(1, {"head_pan": 0.0, "head_tilt": -0.3}, {"head_pan": 0.0, "head_tilt": 0.1}),
    "turn": alternate(2, {"head_pan": 0.5, "head_tilt": 0.0}, {"head_pan": -0.5, "head_tilt": 0.0}),
    "look_left": lambda b: {"head_pan": 0.6, "head_tilt": 0.2},
    "look_up": alternate(4, {"head_pan": 0.0, "head_tilt": 0.4}, {"head_pan": 0.0, "head_tilt": -0.1}),
}

# name: (arms first eight, arms second eight, legs, head, tempo, mirrorable, tags)
PHRASES: dict[str, tuple[str, str, str, str, float, bool, list[str]]] = {
    "wave_hello": ("wave_high", "wave_high", "still", "look_left", 96, True, ["arms", "wave"]),
    "wave_party": ("wave_both", "wave_both", "bounce_slow", "nod", 118, False, ["arms", "wave", "bounce"]),
    "wave_sway": ("wave_high", "wave_both", "sway", "turn", 104, True, ["arms", "wave", "sway"]),
    "clap_steady": ("clap", "clap", "still", "nod", 100, False, ["arms", "clap"]),
    "clap_bounce": ("clap", "clap_high", "bounce_slow", "nod", 124, False, ["arms", "clap", "bounce"]),
    "clap_high_sway": ("clap_high", "clap_high", "sway", "look_up", 90, False, ["arms", "clap", "sway"]),
    "clap_twist": ("clap", "clap", "twist", "turn", 112, False, ["arms", "clap", "twist"]),
    "punch_steady": ("punch_alt", "punch_alt", "still", "still", 108, False, ["arms", "punch"]),
    "punch_bounce": ("punch_alt", "punch_up", "bounce_slow", "nod", 128, False, ["arms", "punch", "bounce"]),
    "punch_up_twist": ("punch_up", "punch_up", "twist_fast", "still", 120, False, ["arms", "punch", "twist"]),
    "punch_sway": ("punch_alt", "punch_alt", "sway", "turn", 100, False, ["arms", "punch", "sway"]),
    "raise_roof": ("raise_roof", "raise_roof", "bounce_slow", "look_up", 126, False, ["arms", "bounce"]),
    "raise_roof_slow": ("raise_roof", "star", "squat", "look_up", 84, False, ["arms", "squat"]),
    "walk_arms": ("arm_swing", "arm_swing", "bounce_slow", "still", 110, False, ["arms", "swing"]),
    "walk_arms_twist": ("arm_swing", "arm_swing", "twist", "turn", 96, False, ["arms", "swing", "twist"]),
    "shoulder_bounce": ("shoulder_bounce", "shoulder_bounce", "bounce_slow", "nod", 116, False, ["shoulders", "bounce"]),
    "shoulder_sway": ("shoulder_bounce", "shoulder_bounce", "sway", "turn", 92, False, ["shoulders", "sway"]),
    "disco": ("disco_point", "disco_point", "sway", "look_left", 120, True, ["arms", "point", "sway"]),
    "disco_twist": ("disco_point", "disco_point", "twist", "turn", 106, True, ["arms", "point", "twist"]),
    "robot_walk": ("robot_arms", "robot_arms", "still", "turn", 100, False, ["arms", "robot"]),
    "robot_bounce": ("robot_arms", "robot_arms", "bounce_slow", "nod", 132, False, ["arms", "robot", "bounce"]),
    "pendulum": ("pendulum", "pendulum", "sway", "still", 88, True, ["arms", "swing", "sway"]),
    "chicken": ("flap", "flap", "bounce_slow", "nod", 122, False, ["arms", "flap", "bounce"]),
    "chicken_twist": ("flap", "flap", "twist_fast", "nod", 112, False, ["arms", "flap", "twist"]),
    "swim": ("swim", "swim", "sway", "turn", 98, False, ["arms", "swim", "sway"]),
    "swim_squat": ("swim", "swim", "squat", "still", 86, False, ["arms", "swim", "squat"]),
    "hips_sway": ("hips_hands", "hips_hands", "sway", "turn", 94, False, ["hips", "sway"]),
    "hips_twist": ("hips_hands", "hips_hands", "twist", "still", 104, False, ["hips", "twist"]),
    "hips_bounce": ("hips_hands", "hips_hands", "bounce", "nod", 130, False, ["hips", "bounce"]),
    "hips_lean": ("hips_hands", "hips_hands", "weight_left", "look_left", 100, True, ["hips", "weight_shift"]),
    "cross_open": ("cross_open", "cross_open", "still", "look_up", 96, False, ["arms", "cross"]),
    "cross_squat": ("cross_open", "star", "squat", "still", 80, False, ["arms", "cross", "squat"]),
    "star_jump": ("star", "star", "squat", "look_up", 88, False, ["arms", "star", "squat"]),
    "reach_sides": ("reach_side", "reach_side", "sway", "turn", 100, False, ["arms", "reach", "sway"]),
    "hammer_time": ("hammer", "hammer", "bounce", "nod", 136, False, ["arms", "hammer", "bounce"]),
    "hammer_twist": ("hammer", "punch_alt", "twist_fast", "still", 118, False, ["arms", "hammer", "twist"]),
    "head_bang": ("rest", "rest", "bounce_slow", "nod", 140, False, ["head", "bounce"]),
    "look_around": ("rest", "hips_hands", "still", "turn", 84, False, ["head"]),
    "knee_bounce": ("rest", "rest", "bounce", "still", 120, False, ["legs", "bounce"]),
    "knee_pump": ("shoulder_bounce", "hammer", "bounce", "nod", 150, False, ["legs", "bounce", "arms"]),
    "sway_easy": ("rest", "pendulum", "sway", "still", 82, True, ["legs", "sway"]),
    "twist_easy": ("rest", "rest", "twist", "turn", 90, False, ["legs", "twist"]),
    "weight_shift": ("reach_side", "disco_point", "weight_left", "look_left", 108, True, ["weight_shift", "arms"]),
    "party_mix": ("punch_up", "clap_high", "sway_bounce", "nod", 126, False, ["mix", "bounce", "sway"]),
    "groove_mix": ("arm_swing", "shoulder_bounce", "sway_bounce", "turn", 104, False, ["mix", "sway"]),
    "hype_mix": ("raise_roof", "punch_up", "bounce", "nod", 156, False, ["mix", "bounce"]),
}

HALF_BEAT_LEGS = {"bounce"}
STOP = 0.125  # of a step: the pose of each count is held this long either side of it, a stop on the count
SPEED_MARGIN = 1.15  # keep the native-tempo speed this far under the limit: room for a 10 % warp
GROUPS = {"head": ("head_",), "arms": ("l_shoulder", "l_elbow", "r_shoulder", "r_elbow"), "legs": ("l_hip", "l_knee", "l_ankle", "r_hip", "r_knee", "r_ankle")}


def limit_speed(beats: np.ndarray, poses: dict[str, np.ndarray], tempo: float, velocity_limit: float) -> None:
    """Shrink each limb group's motion toward its mean pose until its peak speed fits the limit.

    One factor a group keeps a leg's hip, knee and ankle in step (feet stay flat), and
    shrinking toward the mean stays inside the keyframes' range, hence inside the limits.
    """
    fine = np.linspace(0.0, beats[-1], 801)
    for prefixes in GROUPS.values():
        names = [n for n in poses if n.startswith(prefixes)]
        if not names:
            continue
        values = np.array([poses[n] for n in names]).T
        peak = np.abs(PchipInterpolator(beats, values, axis=0).derivative()(fine)).max() * tempo / 60.0
        factor = min(1.0, velocity_limit / (SPEED_MARGIN * peak)) if peak > 0 else 1.0
        mean = values.mean(axis=0)
        for k, name in enumerate(names):
            poses[name] = mean[k] + factor * (values[:, k] - mean[k])


def stops(counts: np.ndarray, step: float) -> np.ndarray:
    """The keyframe beats: each count held from STOP steps before it to STOP steps after (the
    first and last from the clip's ends)."""
    held = np.stack([counts - STOP * step, counts + STOP * step], axis=1).ravel()
    return np.unique(np.clip(held, 0.0, counts[-1]))


def compose(name: str) -> dict:
    first, second, leg, head, tempo, mirrorable, tags = PHRASES[name]
    step = 0.5 if leg in HALF_BEAT_LEGS else 1.0
    beats = stops(np.arange(0.0, 16.0 + 1e-9, step), step)
    counts = np.round(beats / step) * step  # each keyframe holds the pose of its count
    raw = [{**(ARMS[first] if c < 8 else ARMS[second])(c), **LEGS[leg](c), **HEAD[head](c)} for c in counts]
    poses = {n: np.array([p[n] for p in raw]) for n in raw[0]}
    joints = load_robot().joints
    limit_speed(beats, poses, tempo, float(joints.velocity_limit.min()))
    rest = dict(zip(joints.names, joints.rest))
    frames = []
    for k, b in enumerate(beats):
        named = {n: round(float(v[k]), 3) for n, v in sorted(poses.items()) if abs(v[k] - rest[n]) > 5e-4}
        frames.append({"beat": int(b) if b.is_integer() else float(b), "pose": named})
    return {
        "name": name,
        "beats": 16,
        "tempo_bpm": tempo,
        "description": f"arms {first} then {second}, legs {leg}, head {head}",
        "tags": tags,
        "mirrorable": mirrorable,
        "keyframes": frames,
    }


def main() -> int:
    CLIPS.mkdir(exist_ok=True)
    for old in CLIPS.glob("*.yaml"):
        old.unlink()
    for name in PHRASES:
        text = yaml.safe_dump(compose(name), sort_keys=False, default_flow_style=None, width=200)
        (CLIPS / f"{name}.yaml").write_text(f"# composed by motion_library.choreography; edit freely\n{text}")
    print(f"{len(PHRASES)} clips in {CLIPS}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
