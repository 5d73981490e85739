"""The MuJoCo backend: the humanoid of dance_description with servo-like position actuators.

Physics at the model's 2 ms step. ``realtime=False`` steps as fast as the CPU allows (tests,
``dance perform``); ``realtime=True`` paces simulated time to the wall clock (the sim node).
It watches for a fall (torso below ``fall_height`` of its standing height, or tilted more than
``fall_tilt``) and for foot sliding (a sole in floor contact moving horizontally).
"""

from __future__ import annotations

import math
import os
import time
from dataclasses import dataclass, field
from typing import ClassVar

import mujoco
import numpy as np

from dance_description import RobotDescription, load_robot
from servo_driver.backend import Backend, BalanceReport, Fault, JointStates, ServoStatus
from servo_driver.errors import BackendError

SLIDE_TOLERANCE = 0.01  # m a sole may move while in contact before it counts as sliding


@dataclass
class MujocoBackend(Backend):
    robot: RobotDescription = field(default_factory=load_robot)
    realtime: bool = False
    fall_height: float = 0.6  # fraction of the standing torso height
    fall_tilt: float = 0.8  # rad
    viewer: bool = False  # MuJoCo's interactive viewer, synced every control period (needs a display)
    name: ClassVar[str] = "mujoco"
    simulated: ClassVar[bool] = True

    def __post_init__(self) -> None:
        Backend.__init__(self, self.robot.joints.names)
        self.model: mujoco.MjModel | None = None
        self.report = BalanceReport()
        self._wall_start = 0.0
        self._torque = True
        self._viewer: object | None = None

    # -- Backend interface --
    def connect(self) -> None:
        try:
            self.model = mujoco.MjModel.from_xml_path(str(self.robot.mjcf_path))
        except ValueError as error:
            raise BackendError(f"{self.robot.mjcf_path}: MuJoCo cannot load the model: {error}") from None
        self.data = mujoco.MjData(self.model)
        m = self.model
        self._qpos = np.array([m.jnt_qposadr[m.joint(n).id] for n in self.joint_names])
        self._dof = np.array([m.jnt_dofadr[m.joint(n).id] for n in self.joint_names])
        self._actuator = np.array([m.actuator(n).id for n in self.joint_names])
        self._torso = m.body(self.robot.torso_body).id
        self._feet = [m.geom(f).id for f in self.robot.feet]
        self._floor = m.geom("floor").id
        self._kp = m.actuator_gainprm[self._actuator, 0].copy()
        self.reset(self.robot.joints.rest)
        self._viewer = self._open_viewer() if self.viewer else None

    def _open_viewer(self) -> object:
        if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
            raise BackendError("the MuJoCo viewer needs a display (DISPLAY is not set); run headless without viewer")
        import mujoco.viewer

        try:
            return mujoco.viewer.launch_passive(self.model, self.data)
        except Exception as error:  # GLFW reports a missing display or GL driver in many ways
            raise BackendError(f"the MuJoCo viewer cannot open: {error}") from None

    def reset(self, pose: np.ndarray) -> None:
        """Stand the robot in ``pose`` with its soles level and the lowest on the floor (the torso
        leans as far as the legs make it), and let it settle."""
        m, d = self._model(), self.data
        mujoco.mj_resetData(m, d)
        d.qpos[self._qpos] = pose
        d.ctrl[self._actuator] = pose
        mujoco.mj_kinematics(m, d)
        normal = np.mean([d.geom_xmat[g].reshape(3, 3)[:, 2] for g in self._feet], axis=0)
        level = _shortest_rotation(normal / np.linalg.norm(normal), np.array([0.0, 0.0, 1.0]))
        mujoco.mju_mat2Quat(d.qpos[3:7], level.reshape(-1))
        mujoco.mj_kinematics(m, d)
        lowest = min(self._geom_bottom(g) for g in self._feet)
        d.qpos[2] -= lowest
        mujoco.mj_forward(m, d)
        for _ in range(int(0.3 / m.opt.timestep)):
            mujoco.mj_step(m, d)
        d.time = 0.0
        self.report = BalanceReport(standing_height=float(d.xpos[self._torso][2]))
        self._contact_anchor: dict[int, np.ndarray] = {}
        self._wall_start = time.monotonic()

    def _geom_bottom(self, geom: int) -> float:
        d = self.data
        corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * self._model().geom_size[geom]
        world = d.geom_xpos[geom] + corners @ d.geom_xmat[geom].reshape(3, 3).T
        return float(world[:, 2].min())

    def configure(self) -> None:
        self._model()

    def set_torque(self, enabled: bool) -> None:
        m = self._model()
        self._torque = enabled
        m.actuator_gainprm[self._actuator, 0] = self._kp if enabled else 0.0
        m.actuator_biasprm[self._actuator, 1] = -self._kp if enabled else 0.0

    def write_goals(self, positions: np.ndarray) -> None:
        self.data.ctrl[self._actuator] = self.check_goals(positions)

    def read_states(self) -> JointStates:
        d = self.data
        return JointStates(
            position=d.qpos[self._qpos].copy(),
            velocity=d.qvel[self._dof].copy(),
            effort=d.actuator_force[self._actuator].copy(),
            stamp=float(d.time),
        )

    def now(self) -> float:
        return float(self.data.time)

    def step(self, dt: float) -> None:
        """Physics for ``dt`` s, as fast as it goes (the caller's timer paces the loop)."""
        self._advance(self.now() + dt)

    def wait_until(self, t: float) -> None:
        self._advance(t)
        if self.realtime:
            delay = self._wall_start + t - time.monotonic()
            if delay > 0:
                time.sleep(delay)

    def _advance(self, t: float) -> None:
        m, d = self._model(), self.data
        steps = int(np.ceil((t - d.time) / m.opt.timestep - 1e-6))
        if steps > 0:
            mujoco.mj_step(m, d, nstep=steps)
            self._watch()  # once a control period is fast enough to catch a fall or a slide
            if self._viewer is not None:
                self._viewer.sync()  # type: ignore[attr-defined]

    def close(self) -> None:
        if self._viewer is not None:
            self._viewer.close()  # type: ignore[attr-defined]
            self._viewer = None

    def health(self) -> list[ServoStatus]:
        return [ServoStatus(joint=n, temperature=40.0, voltage=12.0) for n in self.joint_names]

    def balance(self) -> BalanceReport:
        return self.report

    def scene(self) -> tuple[mujoco.MjModel, mujoco.MjData]:
        """The model and data a renderer draws (dance.video)."""
        return self._model(), self.data

    # -- balance watch --
    def _model(self) -> mujoco.MjModel:
        if self.model is None:
            raise BackendError("MuJoCo backend used before connect()")
        return self.model

    def torso_tilt(self) -> float:
        cos_tilt = float(self.data.xmat[self._torso][8])  # z of the torso's z axis
        return math.acos(min(1.0, max(-1.0, cos_tilt)))

    def _watch(self) -> None:
        d, r = self.data, self.report
        height = float(d.xpos[self._torso][2])
        tilt = self.torso_tilt()
        r.min_torso_height = min(r.min_torso_height, height)
        r.max_tilt = max(r.max_tilt, tilt)
        if not r.fell and (height < self.fall_height * r.standing_height or tilt > self.fall_tilt):
            r.fell, r.fall_time = True, float(d.time)
            self.report_fault(Fault("robot", "fall", f"the robot fell at t={d.time:.2f} s "
                                      f"(torso {height:.3f} m, tilt {np.degrees(tilt):.0f} deg)", fatal=True))
        touching = {a + b - self._floor for a, b in d.contact.geom[: d.ncon].tolist() if self._floor in (a, b)}
        for foot in self._feet:
            if foot not in touching:
                self._contact_anchor.pop(foot, None)
                continue
            x, y = d.geom_xpos[foot][:2].tolist()
            anchor = self._contact_anchor.setdefault(foot, np.array([x, y]))
            slide = math.hypot(x - anchor[0], y - anchor[1])
            if slide > r.max_foot_slide:
                if r.max_foot_slide <= SLIDE_TOLERANCE < slide:
                    name = mujoco.mj_id2name(self._model(), mujoco.mjtObj.mjOBJ_GEOM, foot)
                    self.report_fault(Fault(str(name), "foot_slide", f"{name} slid {slide * 100:.1f} cm at t={d.time:.2f} s"))
                r.max_foot_slide = slide


def _shortest_rotation(source: np.ndarray, target: np.ndarray) -> np.ndarray:
    """(3, 3) the smallest rotation taking unit ``source`` to unit ``target``."""
    axis = np.cross(source, target)
    sin, cos = float(np.linalg.norm(axis)), float(np.dot(source, target))
    if sin < 1e-9:
        return np.eye(3) if cos > 0 else np.diag([1.0, -1.0, -1.0])
    k = axis / sin
    cross = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    return np.eye(3) + sin * cross + (1 - cos) * cross @ cross
