"""Robot descriptions: where a robot's files are and its joint table as numpy arrays."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from dance_description.errors import RobotError

ROBOTS_DIR = Path(__file__).resolve().parent / "robots"
DEFAULT_ROBOT = "humanoid20"


@dataclass(frozen=True)
class JointTable:
    """Per-joint limits in a fixed joint order; every array is indexed like ``names``."""

    names: tuple[str, ...]
    lower: np.ndarray
    upper: np.ndarray
    rest: np.ndarray
    velocity_limit: np.ndarray
    acceleration_limit: np.ndarray
    mirror_index: np.ndarray
    mirror_sign: np.ndarray

    def index(self, name: str) -> int:
        try:
            return self.names.index(name)
        except ValueError:
            raise RobotError(f"unknown joint {name!r}; the robot's joints are {', '.join(self.names)}") from None

    def mirror(self, positions: np.ndarray) -> np.ndarray:
        """Left/right mirror of poses of shape (..., n_joints)."""
        return positions[..., self.mirror_index] * self.mirror_sign

    def within_limits(self, positions: np.ndarray, tolerance: float = 1e-9) -> np.ndarray:
        return (positions >= self.lower - tolerance) & (positions <= self.upper + tolerance)


@dataclass(frozen=True)
class RobotDescription:
    name: str
    folder: Path
    joints: JointTable
    servo: str
    no_load_speed: float
    torso_body: str
    feet: tuple[str, ...]

    @property
    def mjcf_path(self) -> Path:
        return self.folder / "robot.xml"

    @property
    def urdf_path(self) -> Path:
        return self.folder / "robot.urdf"


def robot_names() -> list[str]:
    return sorted(p.name for p in ROBOTS_DIR.iterdir() if (p / "joints.yaml").is_file())


def _field(entry: dict[str, Any], key: str, where: str) -> Any:
    if key not in entry:
        raise RobotError(f"{where}: missing field {key!r}")
    return entry[key]


def load_robot(robot: str | Path = DEFAULT_ROBOT) -> RobotDescription:
    """Load a robot by name (a folder under ``robots/``) or by the path of its folder."""
    folder = Path(robot) if Path(robot).is_dir() else ROBOTS_DIR / str(robot)
    table_path = folder / "joints.yaml"
    if not table_path.is_file():
        raise RobotError(
            f"robot {str(robot)!r}: no joint table at {table_path}; known robots: {', '.join(robot_names())}"
        )
    try:
        raw = yaml.safe_load(table_path.read_text())
    except yaml.YAMLError as error:
        raise RobotError(f"{table_path}: not valid YAML: {error}") from None
    if not isinstance(raw, dict) or not isinstance(raw.get("joints"), list) or not raw["joints"]:
        raise RobotError(f"{table_path}: expected a mapping with a non-empty 'joints' list")
    entries = raw["joints"]
    names = tuple(str(_field(e, "name", f"{table_path} joint {i}")) for i, e in enumerate(entries))
    if len(set(names)) != len(names):
        raise RobotError(f"{table_path}: joint names repeat")

    def column(key: str, default: float | None = None) -> np.ndarray:
        values = []
        for i, entry in enumerate(entries):
            value = entry.get(key, default) if default is not None else _field(entry, key, f"{table_path} joint {names[i]}")
            values.append(float(value))
        return np.array(values)

    lower, upper, rest = column("lower"), column("upper"), column("rest")
    bad = [n for n, lo, hi, r in zip(names, lower, upper, rest) if not lo <= r <= hi]
    if bad:
        raise RobotError(f"{table_path}: rest pose outside [lower, upper] for {', '.join(bad)}")
    mirrors = [str(e.get("mirror", n)) for e, n in zip(entries, names)]
    unknown = [m for m in mirrors if m not in names]
    if unknown:
        raise RobotError(f"{table_path}: mirror names unknown joints {', '.join(unknown)}")
    table = JointTable(
        names=names,
        lower=lower,
        upper=upper,
        rest=rest,
        velocity_limit=column("velocity_limit", float(raw.get("velocity_limit", 3.36))),
        acceleration_limit=column("acceleration_limit", float(raw.get("acceleration_limit", 60.0))),
        mirror_index=np.array([names.index(m) for m in mirrors]),
        mirror_sign=column("sign", 1.0),
    )
    return RobotDescription(
        name=str(raw.get("robot", folder.name)),
        folder=folder,
        joints=table,
        servo=str(raw.get("servo", "")),
        no_load_speed=float(raw.get("no_load_speed", 4.8)),
        torso_body=str(raw.get("torso_body", "torso")),
        feet=tuple(raw.get("feet", ())),
    )
