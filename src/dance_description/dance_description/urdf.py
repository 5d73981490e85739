"""URDF for RViz, written from the compiled MJCF so the two cannot disagree on kinematics.

``python -m dance_description.urdf ROBOT`` rewrites ``robots/ROBOT/robot.urdf``; a test checks that
the committed file equals a fresh export and that forward kinematics of both agree.
"""

from __future__ import annotations

import sys
import xml.etree.ElementTree as ET

import mujoco
import numpy as np

from dance_description.robot import DEFAULT_ROBOT, RobotDescription, load_robot


def _rpy(quat_wxyz: np.ndarray) -> tuple[float, float, float]:
    matrix = np.zeros(9)
    mujoco.mju_quat2Mat(matrix, np.asarray(quat_wxyz, dtype=float))
    r = matrix.reshape(3, 3)
    pitch = float(np.arcsin(-np.clip(r[2, 0], -1.0, 1.0)))
    roll = float(np.arctan2(r[2, 1], r[2, 2]))
    yaw = float(np.arctan2(r[1, 0], r[0, 0]))
    return roll, pitch, yaw


def _fmt(values: object) -> str:
    return " ".join(f"{float(v) + 0.0:.6g}" for v in values)  # type: ignore[attr-defined]


def _visual(link: ET.Element, model: mujoco.MjModel, geom: int) -> None:
    kind = model.geom_type[geom]
    size = model.geom_size[geom]
    shape: ET.Element
    if kind == mujoco.mjtGeom.mjGEOM_BOX:
        shape = ET.Element("box", size=_fmt(2 * size))
    elif kind == mujoco.mjtGeom.mjGEOM_SPHERE:
        shape = ET.Element("sphere", radius=f"{size[0]:.6g}")
    elif kind == mujoco.mjtGeom.mjGEOM_CAPSULE:
        shape = ET.Element("cylinder", radius=f"{size[0]:.6g}", length=f"{2 * size[1]:.6g}")
    else:
        return
    visual = ET.SubElement(link, "visual")
    ET.SubElement(visual, "origin", xyz=_fmt(model.geom_pos[geom]), rpy=_fmt(_rpy(model.geom_quat[geom])))
    ET.SubElement(visual, "geometry").append(shape)


def export_urdf(robot: RobotDescription) -> str:
    model = mujoco.MjModel.from_xml_path(str(robot.mjcf_path))
    root = ET.Element("robot", name=robot.name)
    for body in range(1, model.nbody):
        name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, body)
        link = ET.SubElement(root, "link", name=name)
        inertial = ET.SubElement(link, "inertial")
        ET.SubElement(inertial, "origin", xyz=_fmt(model.body_ipos[body]), rpy=_fmt(_rpy(model.body_iquat[body])))
        ET.SubElement(inertial, "mass", value=f"{model.body_mass[body]:.6g}")
        ixx, iyy, izz = model.body_inertia[body]
        ET.SubElement(inertial, "inertia", ixx=f"{ixx:.6g}", iyy=f"{iyy:.6g}", izz=f"{izz:.6g}", ixy="0", ixz="0", iyz="0")
        for geom in range(model.ngeom):
            if model.geom_bodyid[geom] == body:
                _visual(link, model, geom)
        parent = model.body_parentid[body]
        if parent == 0:
            continue
        hinge = [j for j in range(model.njnt) if model.jnt_bodyid[j] == body and model.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE]
        joint_name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, hinge[0]) if hinge else f"{name}_fixed"
        joint = ET.SubElement(root, "joint", name=joint_name, type="revolute" if hinge else "fixed")
        ET.SubElement(joint, "parent", link=mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, parent))
        ET.SubElement(joint, "child", link=name)
        ET.SubElement(joint, "origin", xyz=_fmt(model.body_pos[body]), rpy=_fmt(_rpy(model.body_quat[body])))
        if hinge:
            index = robot.joints.index(joint_name)
            ET.SubElement(joint, "axis", xyz=_fmt(model.jnt_axis[hinge[0]]))
            ET.SubElement(
                joint,
                "limit",
                lower=f"{robot.joints.lower[index]:.6g}",
                upper=f"{robot.joints.upper[index]:.6g}",
                velocity=f"{robot.joints.velocity_limit[index]:.6g}",
                effort="4.1",
            )
    ET.indent(root)
    header = f"<?xml version=\"1.0\"?>\n<!-- generated from robot.xml by: python -m dance_description.urdf {robot.name} -->\n"
    return header + ET.tostring(root, encoding="unicode") + "\n"


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    robot = load_robot(args[0] if args else DEFAULT_ROBOT)
    robot.urdf_path.write_text(export_urdf(robot))
    print(robot.urdf_path)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
