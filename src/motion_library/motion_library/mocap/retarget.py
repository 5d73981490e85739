"""Human motion onto the robot by whole-body inverse kinematics on its MJCF (mink, differential
IK on MuJoCo, QP solved by daqp).

Each frame of the take, the robot is asked (weighted tasks, one QP):
- arms and head: the robot's shoulder and elbow angles that point its upper arm along the human's
  and bend the elbow as far (solved in closed form: pitch, roll, flexion), and the hand and the
  head following the human's forearm and neck directions in the chest frame, scaled to the
  robot's bone lengths (relative to the torso);
- torso: the human chest's tilt (half of it: the robot's torso is its whole upper body), its
  heading removed (the robot dances where it stands);
- feet: flat; where the human's foot is on the ground (low and slow), the robot's sole is planted
  on the floor where it landed; in the air, it follows the human's foot relative to the pelvis,
  scaled by the ratio of leg lengths;
- balance: the centre of mass over the support polygon (the stance soles' centre), in x and y;
- a small pull toward the rest pose.
Joint ranges and velocities (a share of the servos' speed limits) are the QP's constraints, not
clamps. ``amplitude`` < 1 moves every direction toward the robot's rest one (a smaller dance);
``balance`` weighs the centre of mass more; ``planted`` keeps both soles on the floor throughout.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import mujoco
import numpy as np

from dance_description import RobotDescription
from motion_library.errors import BvhError

FRAME_SITES = {"l_hand": "l_hand", "r_hand": "r_hand", "head": "head", "l_sole": "l_sole", "r_sole": "r_sole"}
LIMBS = {"l_elbow": ("l_shoulder", "l_elbow"), "l_hand": ("l_elbow", "l_wrist"),
         "r_elbow": ("r_shoulder", "r_elbow"), "r_hand": ("r_elbow", "r_wrist"), "head": ("neck", "head")}
ROBOT_POINTS = {"l_shoulder": ("body", "l_shoulder_roll_link"), "l_elbow": ("body", "l_elbow_link"), "l_hand": ("site", "l_hand"),
                "r_shoulder": ("body", "r_shoulder_roll_link"), "r_elbow": ("body", "r_elbow_link"), "r_hand": ("site", "r_hand"),
                "neck": ("body", "head_pan_link"), "head": ("site", "head"),
                "l_hip": ("body", "l_hip_pitch_link"), "l_ankle": ("body", "l_ankle_roll_link"), "l_sole": ("site", "l_sole"),
                "r_hip": ("body", "r_hip_pitch_link"), "r_ankle": ("body", "r_ankle_roll_link"), "r_sole": ("site", "r_sole")}
SPEED_SHARE = 0.85  # of the speed the physics check allows, left for the interpolation between keyframes
FASTEST_TEMPO = 1.1  # the clip is checked at 10 % above its tempo
ARM_JOINTS = ("shoulder_pitch", "shoulder_roll", "elbow")
CONTACT_HEIGHT = 0.06  # of the leg length above the take's floor: a foot that low ...
CONTACT_SPEED = 0.5  # ... and slower than this many leg lengths a second is on the ground
MIN_FOOT_GAP = 0.06  # m between the soles' centres, sideways
WEIGHT_SHIFT = 0.3  # s before a step the centre of mass starts over the foot that will stand


@dataclass
class Retargeted:
    positions: np.ndarray  # (frames, joints) rad, the robot's joint table order
    contacts: np.ndarray  # (frames, 2) bool, left and right sole planted
    errors: np.ndarray  # (frames,) rad, the mean angle between the robot's and the human's limb directions
    rest_errors: np.ndarray  # (frames,) rad, the same for a robot standing still in its rest pose (the chance level)
    com_margin: float  # m, the least distance of the CoM inside the support polygon (negative: outside)
    info: dict[str, float] = field(default_factory=dict)

    @property
    def direction_error(self) -> float:
        return float(np.mean(self.errors))

    def window_error(self, start: float, stop: float, rate: float, rest: bool = False) -> float:
        """The mean direction error (rad) from ``start`` to ``stop`` s (of the rest pose, with ``rest``)."""
        errors = self.rest_errors if rest else self.errors
        a, b = int(max(0.0, start) * rate), max(int(stop * rate), int(max(0.0, start) * rate) + 1)
        return float(np.mean(errors[a:b])) if errors[a:b].size else float(np.mean(errors))


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.maximum(np.linalg.norm(v, axis=-1, keepdims=True), 1e-9)


def _frame(up: np.ndarray, left: np.ndarray) -> np.ndarray:
    """(frames, 3, 3) rotations whose columns are forward, left, up."""
    up = _unit(up)
    left = _unit(left - np.sum(left * up, axis=-1, keepdims=True) * up)
    forward = np.cross(left, up)
    return np.stack([forward, left, up], axis=-1)


def _smooth(x: np.ndarray, frames: int) -> np.ndarray:
    kernel = np.ones(max(1, frames)) / max(1, frames)
    padded = np.pad(x, ((frames // 2, frames - 1 - frames // 2), (0, 0)), mode="edge")
    return np.column_stack([np.convolve(padded[:, k], kernel, mode="valid") for k in range(x.shape[1])])


def contacts(points: dict[str, np.ndarray], rate: float, leg: float) -> np.ndarray:
    """(frames, 2) whether each human foot is on the ground: near the take's floor and slow."""
    out = []
    feet = [[p for p in (f"{s}_ankle", f"{s}_toe") if p in points] for s in "lr"]
    floor = np.percentile(np.concatenate([np.min([points[p][:, 2] for p in f], axis=0) for f in feet]), 2)
    for parts in feet:
        low = np.min([points[p][:, 2] for p in parts], axis=0) - floor < CONTACT_HEIGHT * leg * 3
        speed = np.linalg.norm(np.gradient(points[parts[0]], axis=0), axis=1) * rate
        on = low & (speed < CONTACT_SPEED * leg)
        # a contact shorter than 3 frames is noise; a gap shorter than 3 frames is one contact
        on = _close(_open(on, 3), 3)
        out.append(on)
    return np.column_stack(out)


def _open(x: np.ndarray, n: int) -> np.ndarray:
    return _runs(x, n, True)


def _close(x: np.ndarray, n: int) -> np.ndarray:
    return ~_runs(~x, n, True)


def _runs(x: np.ndarray, n: int, value: bool) -> np.ndarray:
    """``x`` with runs of ``value`` shorter than ``n`` removed."""
    out = x.copy()
    edges = np.flatnonzero(np.diff(np.r_[0, x.astype(int) == value, 0]))
    for start, stop in zip(edges[::2], edges[1::2]):
        if stop - start < n:
            out[start:stop] = not value
    return out


class Retargeter:
    """The robot's IK problem (its model, its bone lengths, its standing pose), reused for every take."""

    def __init__(self, robot: RobotDescription) -> None:
        self.robot = robot
        self.model = mujoco.MjModel.from_xml_path(str(robot.mjcf_path))
        for k, name in enumerate(robot.joints.names):  # the joint table's limits, not the model's wider ones
            self.model.jnt_range[self.model.joint(name).id] = (robot.joints.lower[k], robot.joints.upper[k])
        self.joint_qpos = np.array([self.model.jnt_qposadr[self.model.joint(n).id] for n in robot.joints.names])
        data = mujoco.MjData(self.model)
        data.qpos[:] = 0.0
        data.qpos[3] = 1.0
        data.qpos[self.joint_qpos] = robot.joints.rest
        mujoco.mj_kinematics(self.model, data)
        self.rest_points = {k: self._point(data, k) for k in ROBOT_POINTS}
        lowest = min(self.rest_points["l_sole"][2], self.rest_points["r_sole"][2])
        self.standing = data.qpos.copy()
        self.standing[2] = -lowest  # soles on the floor
        self.bones = {limb: float(np.linalg.norm(self.rest_points[b] - self.rest_points[a]))
                      for limb, (a, b) in {"l_elbow": ("l_shoulder", "l_elbow"), "l_hand": ("l_elbow", "l_hand"),
                                           "r_elbow": ("r_shoulder", "r_elbow"), "r_hand": ("r_elbow", "r_hand"),
                                           "head": ("neck", "head")}.items()}
        self.leg = float(np.linalg.norm(self.rest_points["l_hip"] - self.rest_points["l_sole"]))
        self.rest_directions = {"l_elbow": _unit(self.rest_points["l_elbow"] - self.rest_points["l_shoulder"]),
                                "l_hand": _unit(self.rest_points["l_hand"] - self.rest_points["l_elbow"]),
                                "r_elbow": _unit(self.rest_points["r_elbow"] - self.rest_points["r_shoulder"]),
                                "r_hand": _unit(self.rest_points["r_hand"] - self.rest_points["r_elbow"]),
                                "head": _unit(self.rest_points["head"] - self.rest_points["neck"])}

    @property
    def speed_limits(self) -> np.ndarray:
        """(joints,) rad/s the IK may move each joint: within its velocity limit and the physics
        check's share of the servos' no-load speed, at the fastest tempo the clip is checked at."""
        from motion_library.feasibility import SPEED_RATIO_LIMIT

        allowed = np.minimum(self.robot.joints.velocity_limit, SPEED_RATIO_LIMIT * self.robot.no_load_speed)
        return SPEED_SHARE * allowed / FASTEST_TEMPO

    def _point(self, data: mujoco.MjData, key: str) -> np.ndarray:
        kind, name = ROBOT_POINTS[key]
        return (data.site_xpos[self.model.site(name).id] if kind == "site" else data.xpos[self.model.body(name).id]).copy()

    def retarget(self, points: dict[str, np.ndarray], rate: float, amplitude: float = 1.0, balance: float = 1.0,
                 planted: bool = False) -> Retargeted:
        """The robot's joint positions for every frame of the human landmark ``points`` (m,
        forward/left/up) at ``rate`` frames a second."""
        import mink

        frames = points["pelvis"].shape[0]
        human_leg = float(np.median(np.linalg.norm(points["l_hip"] - points["l_knee"], axis=1)
                                    + np.linalg.norm(points["l_knee"] - points["l_ankle"], axis=1)))
        if human_leg <= 0:
            raise BvhError("the legs have no length")
        ratio = self.leg / human_leg
        chest = _frame(points["neck"] - points["chest"], points["l_shoulder"] - points["r_shoulder"])
        directions = {}
        for limb, (a, b) in LIMBS.items():
            human = _unit(np.einsum("fji,fj->fi", chest, points[b] - points[a]))
            if limb == "head":  # the human's neck stands straight up at rest, the robot's head site leans forward
                human = _unit(np.stack([_turn(np.array([0.0, 0.0, 1.0]), h, self.rest_directions["head"]) for h in human]))
            blended = _unit(amplitude * human + (1 - amplitude) * self.rest_directions[limb][None, :])
            directions[limb] = blended
        # the floor frame: the pelvis's heading, smoothed over 2 s; travel removed the same way
        across = _smooth(points["l_hip"] - points["r_hip"], int(2 * rate))
        across[:, 2] = 0.0
        floor = _frame(np.tile([0.0, 0.0, 1.0], (frames, 1)), across)
        centre = _smooth(points["pelvis"], int(2 * rate))
        centre[:, 2] = 0.0

        def in_floor(p: np.ndarray) -> np.ndarray:
            return np.einsum("fji,fj->fi", floor, p - centre)

        on = np.ones((frames, 2), dtype=bool) if planted else contacts(points, rate, human_leg)
        floor_z = np.percentile(np.minimum(points["l_ankle"][:, 2], points["r_ankle"][:, 2]), 2)
        tilt = np.einsum("fji,fjk->fik", floor, chest)  # the chest in the floor frame

        configuration = mink.Configuration(self.model)
        configuration.update(self.standing.copy())
        sole_cost = 20.0
        costs = {"l_elbow": 0.3, "r_elbow": 0.3, "l_hand": 1.0, "r_hand": 1.0, "head": 0.5}  # the hand is the end effector
        tasks = {name: mink.RelativeFrameTask(frame, kind, "torso", "body", position_cost=costs[name],
                                              orientation_cost=0.0)
                 for name, (kind, frame) in {"l_elbow": ("body", "l_elbow_link"), "l_hand": ("site", "l_hand"),
                                             "r_elbow": ("body", "r_elbow_link"), "r_hand": ("site", "r_hand"),
                                             "head": ("site", "head")}.items()}
        arm_angles = {side: arm_angles_of(directions[f"{side}_elbow"], directions[f"{side}_hand"]) for side in "lr"}
        torso = mink.FrameTask("torso", "body", position_cost=0.0, orientation_cost=2.0)
        soles = {s: mink.FrameTask(f"{s}_sole", "site", position_cost=sole_cost, orientation_cost=sole_cost / 2) for s in "lr"}
        com = mink.ComTask(cost=np.array([10.0 * balance, 10.0 * balance, 0.0]))
        names = list(self.robot.joints.names)
        posture_cost = np.full(self.model.nv, 0.05)
        posture_cost[:6] = 0.0  # the floating base goes where the feet and the balance put it
        arm_dofs = {side: [self.model.jnt_dofadr[self.model.joint(f"{side}_{j}").id] for j in ARM_JOINTS] for side in "lr"}
        arm_qpos = {side: [self.joint_qpos[names.index(f"{side}_{j}")] for j in ARM_JOINTS] for side in "lr"}
        for side in "lr":
            posture_cost[arm_dofs[side]] = 0.5  # the closed-form arm: a pull into the right basin
        posture = mink.PostureTask(self.model, cost=posture_cost)
        limits = [mink.ConfigurationLimit(self.model),
                  mink.VelocityLimit(self.model, dict(zip(self.robot.joints.names, self.speed_limits)))]
        all_tasks = [*tasks.values(), torso, *soles.values(), com, posture]
        sole_targets, stance = self._sole_targets(points, on, ratio, in_floor, floor_z)
        com_targets = _com_targets(sole_targets, stance, int(round(WEIGHT_SHIFT * balance ** 0.5 * rate)))
        out = np.empty((frames, len(self.robot.joints.names)))
        data = configuration.data
        margins, errors = [], []
        dt = 1.0 / rate
        for f in range(frames):
            for limb, task in tasks.items():
                start = "neck" if limb == "head" else (limb[0] + "_shoulder" if limb.endswith("elbow") else limb[0] + "_elbow")
                anchor = self.rest_points[start] if start.endswith(("shoulder", "neck")) else None
                if anchor is None:  # the hand hangs from the elbow target
                    anchor = self.rest_points[f"{limb[0]}_shoulder"] + self.bones[f"{limb[0]}_elbow"] * directions[f"{limb[0]}_elbow"][f]
                # the rest points are torso-frame coordinates: the rest pose has the root at the origin, upright
                task.set_target(mink.SE3.from_translation(anchor + self.bones[limb] * directions[limb][f]))
            wanted = self.standing.copy()
            for side in "lr":
                wanted[arm_qpos[side]] = arm_angles[side][f]
            posture.set_target(wanted)
            torso.set_target(mink.SE3.from_rotation(mink.SO3.from_matrix(_half_rotation(tilt[f]))))
            for k, side in enumerate("lr"):
                soles[side].set_target(mink.SE3.from_translation(sole_targets[f, k]))
            com.set_target(np.array([com_targets[f, 0], com_targets[f, 1], 0.0]))
            support = [sole_targets[f, k] for k in range(2) if stance[f, k]]
            for _ in range(2):
                velocity = mink.solve_ik(configuration, all_tasks, dt / 2, solver="daqp", damping=1e-3, limits=limits)
                configuration.integrate_inplace(velocity, dt / 2)
            out[f] = data.qpos[self.joint_qpos]
            if support:
                margins.append(_inside_margin(data.subtree_com[self.model.body("torso").id][:2], support))
            errors.append(self._direction_error(data, directions, f))
        rest_errors = np.mean([np.arccos(np.clip(directions[limb] @ self.rest_directions[limb], -1.0, 1.0)) for limb in LIMBS], axis=0)
        return Retargeted(positions=out, contacts=stance, errors=np.asarray(errors), rest_errors=rest_errors,
                          com_margin=float(np.min(margins)) if margins else 0.0,
                          info={"leg_ratio": ratio, "contact_share": float(on.mean())})

    def _sole_targets(self, points: dict[str, np.ndarray], on: np.ndarray, ratio: float, in_floor: Callable[[np.ndarray], np.ndarray],
                      floor_z: float) -> tuple[np.ndarray, np.ndarray]:
        """(frames, 2, 3) the soles' targets (the human's ankles relative to the pelvis, scaled to
        the robot's legs; a stance sole stays where it landed) and (frames, 2) which soles stand."""
        frames = on.shape[0]
        on = on.copy()
        flight = ~on.any(axis=1)  # the robot cannot jump: the lower foot stays down
        left_lower = points["l_ankle"][:, 2] <= points["r_ankle"][:, 2]
        on[flight, 0], on[flight, 1] = left_lower[flight], ~left_lower[flight]
        targets = np.empty((frames, 2, 3))
        for k, side in enumerate("lr"):
            targets[:, k] = self.rest_points[f"{side}_sole"]
            targets[:, k, :2] = ratio * in_floor(points[f"{side}_ankle"])[:, :2]
            targets[:, k, 2] = np.where(on[:, k], 0.0, np.maximum(0.0, ratio * (points[f"{side}_ankle"][:, 2] - floor_z)))
        gap = targets[:, 0, 1] - targets[:, 1, 1]
        push = np.maximum(0.0, MIN_FOOT_GAP - gap) / 2  # the soles keep apart sideways
        targets[:, 0, 1] += push
        targets[:, 1, 1] -= push
        for k in range(2):
            planted: np.ndarray | None = None
            for f in range(frames):
                if on[f, k]:
                    if planted is None:
                        planted = np.array([targets[f, k, 0], targets[f, k, 1], 0.0])
                    targets[f, k] = planted
                else:
                    planted = None
        return targets, on

    def _direction_error(self, data: mujoco.MjData, directions: dict[str, np.ndarray], f: int) -> float:
        torso = data.xmat[self.model.body("torso").id].reshape(3, 3)
        angles = []
        for limb, (a, b) in {"l_elbow": ("l_shoulder", "l_elbow"), "l_hand": ("l_elbow", "l_hand"),
                             "r_elbow": ("r_shoulder", "r_elbow"), "r_hand": ("r_elbow", "r_hand"), "head": ("neck", "head")}.items():
            robot = _unit(torso.T @ (self._point(data, b) - self._point(data, a)))
            angles.append(float(np.arccos(np.clip(np.dot(robot, directions[limb][f]), -1.0, 1.0))))
        return float(np.mean(angles))


def _com_targets(soles: np.ndarray, stance: np.ndarray, lead: int) -> np.ndarray:
    """(frames, 2) where the centre of mass is asked to be: over the stance sole in single support;
    in double support over the middle, or, when a foot lifts within ``lead`` frames, already over
    the foot that will stand (the weight shifts before the step, as a dancer's does); held through
    a flight."""
    frames = stance.shape[0]
    centre = np.empty((frames, 2))
    last = soles[0, :, :2].mean(axis=0)
    for f in range(frames):
        standing = np.flatnonzero(stance[f])
        if standing.size == 2:
            ahead = stance[f:f + lead + 1]
            single = np.flatnonzero(ahead.sum(axis=1) == 1)
            last = soles[f, :, :2].mean(axis=0) if single.size == 0 else soles[f, int(np.flatnonzero(ahead[single[0]])[0]), :2]
        elif standing.size == 1:
            last = soles[f, int(standing[0]), :2]
        centre[f] = last
    return _smooth(centre, max(1, lead // 2))


def _turn(source: np.ndarray, target: np.ndarray, v: np.ndarray) -> np.ndarray:
    """``v`` turned by the rotation that takes unit ``source`` to unit ``target`` (the shortest)."""
    axis = np.cross(source, target)
    sin, cos = float(np.linalg.norm(axis)), float(np.dot(source, target))
    if sin < 1e-9:
        return v if cos > 0 else -v
    k = axis / sin
    return v * cos + np.cross(k, v) * sin + k * np.dot(k, v) * (1 - cos)


def arm_angles_of(upper: np.ndarray, fore: np.ndarray) -> np.ndarray:
    """(frames, 3) shoulder pitch, shoulder roll and elbow flexion (rad) that point the robot's
    upper arm along ``upper`` and bend its elbow by the angle between ``upper`` and ``fore``
    (unit directions in the torso frame). The upper arm hangs along -z at zero; pitch turns it
    about -y, then roll about x: direction = (cos r sin p, sin r, -cos r cos p)."""
    roll = np.arcsin(np.clip(upper[:, 1], -1.0, 1.0))
    pitch = np.arctan2(upper[:, 0], -upper[:, 2])
    elbow = np.arccos(np.clip(np.sum(upper * fore, axis=1), -1.0, 1.0))
    return np.column_stack([pitch, roll, elbow])


def _half_rotation(rotation: np.ndarray) -> np.ndarray:
    """Half of ``rotation``'s angle about its own axis (the robot leans half as far as the human)."""
    from scipy.spatial.transform import Rotation

    return Rotation.from_rotvec(0.5 * Rotation.from_matrix(rotation).as_rotvec()).as_matrix()


def _inside_margin(point: np.ndarray, support: list[np.ndarray], half_foot: tuple[float, float] = (0.045, 0.03)) -> float:
    """Signed distance (m) of ``point`` inside the box around the stance soles (negative: outside)."""
    xs = [s[0] for s in support]
    ys = [s[1] for s in support]
    lo = np.array([min(xs) - half_foot[0], min(ys) - half_foot[1]])
    hi = np.array([max(xs) + half_foot[0], max(ys) + half_foot[1]])
    return float(np.min(np.r_[point - lo, hi - point]))
