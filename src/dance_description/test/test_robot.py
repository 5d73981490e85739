from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import mujoco
import numpy as np
import pytest

from dance_description import RobotError, load_robot
from dance_description.urdf import export_urdf


def test_joint_table_has_the_twenty_joints_and_a_rest_pose_inside_the_limits() -> None:
    robot = load_robot()
    joints = robot.joints
    assert len(joints.names) == 20 and len(set(joints.names)) == 20
    assert np.all(joints.lower < joints.upper)
    assert np.all(joints.within_limits(joints.rest))
    assert np.allclose(joints.velocity_limit, 0.7 * 4.8, atol=0.01)


def test_mirror_is_an_involution_and_swaps_sides() -> None:
    joints = load_robot().joints
    pose = np.random.default_rng(0).uniform(joints.lower, joints.upper)
    assert np.allclose(joints.mirror(joints.mirror(pose)), pose)
    mirrored = joints.mirror(pose)
    assert mirrored[joints.index("r_elbow")] == pytest.approx(pose[joints.index("l_elbow")])
    assert mirrored[joints.index("r_hip_roll")] == pytest.approx(-pose[joints.index("l_hip_roll")])


def test_model_is_an_op3_class_humanoid() -> None:
    robot = load_robot()
    model = mujoco.MjModel.from_xml_path(str(robot.mjcf_path))
    data = mujoco.MjData(model)
    assert model.nu == 20
    assert 2.7 < model.body_subtreemass[model.body("torso").id] < 3.6
    mujoco.mj_forward(model, data)
    height = data.site("head").xpos[2] + 0.05 - min(data.site("l_sole").xpos[2], data.site("r_sole").xpos[2])
    assert 0.45 < height < 0.6
    assert np.allclose(model.actuator_forcerange[:, 1], 4.1)


def test_committed_urdf_is_the_export_of_the_mjcf() -> None:
    robot = load_robot()
    assert robot.urdf_path.read_text() == export_urdf(robot), "run: python -m dance_description.urdf humanoid20"


def _rotation(rpy: list[float]) -> np.ndarray:
    r, p, y = rpy
    rx = np.array([[1, 0, 0], [0, np.cos(r), -np.sin(r)], [0, np.sin(r), np.cos(r)]])
    ry = np.array([[np.cos(p), 0, np.sin(p)], [0, 1, 0], [-np.sin(p), 0, np.cos(p)]])
    rz = np.array([[np.cos(y), -np.sin(y), 0], [np.sin(y), np.cos(y), 0], [0, 0, 1]])
    return rz @ ry @ rx


def _axis_angle(axis: np.ndarray, angle: float) -> np.ndarray:
    axis = axis / np.linalg.norm(axis)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * k @ k


def urdf_link_positions(urdf: Path, pose: dict[str, float]) -> dict[str, np.ndarray]:
    """An independent forward kinematics over the URDF file (torso at the origin)."""
    root = ET.parse(urdf).getroot()
    joints = {j.find("child").get("link"): j for j in root.findall("joint")}  # type: ignore[union-attr]
    frames: dict[str, tuple[np.ndarray, np.ndarray]] = {"torso": (np.eye(3), np.zeros(3))}

    def frame(link: str) -> tuple[np.ndarray, np.ndarray]:
        if link not in frames:
            joint = joints[link]
            parent_r, parent_p = frame(joint.find("parent").get("link"))  # type: ignore[union-attr]
            origin = joint.find("origin")
            xyz = np.array([float(v) for v in origin.get("xyz").split()])  # type: ignore[union-attr]
            rpy = [float(v) for v in origin.get("rpy").split()]  # type: ignore[union-attr]
            r = parent_r @ _rotation(rpy)
            if joint.get("type") == "revolute":
                axis = np.array([float(v) for v in joint.find("axis").get("xyz").split()])  # type: ignore[union-attr]
                r = r @ _axis_angle(axis, pose.get(joint.get("name"), 0.0))  # type: ignore[arg-type]
            frames[link] = (r, parent_p + parent_r @ xyz)
        return frames[link]

    return {link.get("name"): frame(link.get("name"))[1] for link in root.findall("link")}  # type: ignore[misc]


def test_urdf_and_mjcf_forward_kinematics_agree() -> None:
    robot = load_robot()
    model = mujoco.MjModel.from_xml_path(str(robot.mjcf_path))
    data = mujoco.MjData(model)
    rng = np.random.default_rng(1)
    for _ in range(5):
        values = rng.uniform(robot.joints.lower, robot.joints.upper)
        pose = dict(zip(robot.joints.names, values))
        data.qpos[:] = 0
        data.qpos[3] = 1
        for name, value in pose.items():
            data.qpos[model.jnt_qposadr[model.joint(name).id]] = value
        mujoco.mj_kinematics(model, data)
        urdf = urdf_link_positions(robot.urdf_path, pose)
        for body in range(1, model.nbody):
            name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, body)
            assert np.allclose(urdf[name], data.xpos[body], atol=1e-5), name


def test_unknown_robot_names_the_known_ones(tmp_path: Path) -> None:
    with pytest.raises(RobotError, match="known robots: humanoid20"):
        load_robot("no_such_robot")
    (tmp_path / "joints.yaml").write_text("joints: [{name: a, lower: 0, upper: 1, rest: 2}]\n")
    with pytest.raises(RobotError, match="rest pose outside"):
        load_robot(tmp_path)
    (tmp_path / "joints.yaml").write_text("joints: [\n")
    with pytest.raises(RobotError, match="not valid YAML"):
        load_robot(tmp_path)
