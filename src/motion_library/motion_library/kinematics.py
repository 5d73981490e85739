"""Point representation: 3-D positions of every joint and end effector by MuJoCo's forward kinematics.

Points are expressed in the torso frame (the root is pinned at the origin, upright), so features
describe the dance, not where the robot stands. The points are the anchors of the robot's hinge
joints plus its end-effector sites (head, hands, soles): without the end effectors an elbow's own
rotation would move no point.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from dance_description import RobotDescription

END_EFFECTOR_SITES = ("head", "l_hand", "r_hand", "l_sole", "r_sole")


@dataclass
class Kinematics:
    robot: RobotDescription

    def __post_init__(self) -> None:
        self.model = mujoco.MjModel.from_xml_path(str(self.robot.mjcf_path))
        self.data = mujoco.MjData(self.model)
        self.qpos_index = np.array([self.model.jnt_qposadr[self.model.joint(n).id] for n in self.robot.joints.names])
        self.joint_ids = np.array([self.model.joint(n).id for n in self.robot.joints.names])
        self.site_ids = np.array([self.model.site(s).id for s in END_EFFECTOR_SITES if self._has_site(s)], dtype=int)
        self.point_names = tuple(self.robot.joints.names) + tuple(
            mujoco.mj_id2name(self.model, mujoco.mjtObj.mjOBJ_SITE, int(s)) for s in self.site_ids
        )

    def _has_site(self, name: str) -> bool:
        return mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_SITE, name) >= 0

    def points(self, poses: np.ndarray) -> np.ndarray:
        """(frames, n_points, 3) positions in m, torso frame, for poses (frames, n_joints) rad."""
        poses = np.atleast_2d(poses)
        out = np.empty((poses.shape[0], len(self.point_names), 3))
        qpos = self.data.qpos
        qpos[:] = 0.0
        qpos[3] = 1.0  # root quaternion w: upright at the origin
        for f, pose in enumerate(poses):
            qpos[self.qpos_index] = pose
            mujoco.mj_kinematics(self.model, self.data)
            out[f, : self.joint_ids.size] = self.data.xanchor[self.joint_ids]
            out[f, self.joint_ids.size :] = self.data.site_xpos[self.site_ids]
        return out
