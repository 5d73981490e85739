"""The driver's YAML config: the bus, and per joint the servo ID, model, direction and offset."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from servo_driver.dynamixel.models import Model, model, models
from servo_driver.errors import BackendError

CONFIG_DIR = Path(__file__).resolve().parents[2] / "config"


@dataclass(frozen=True)
class ServoConfig:
    joint: str
    id: int
    model: str
    direction: int
    offset: float  # rad: the joint angle at the servo's centre tick


@dataclass(frozen=True)
class BusConfig:
    port: str
    baudrate: int
    protocol: float
    servos: tuple[ServoConfig, ...]
    return_delay_time: int = 0  # x 2 us
    on_servo_error: str = "stop_all"  # or "continue_without"
    source: str = ""

    @property
    def ids(self) -> list[int]:
        return [s.id for s in self.servos]

    def servos_in(self, joints: tuple[str, ...]) -> list[ServoConfig]:
        """The servos of ``joints``, in that order. Raises BackendError naming joints without one."""
        by_joint = {s.joint: s for s in self.servos}
        missing = [j for j in joints if j not in by_joint]
        if missing:
            raise BackendError(f"{self.source}: no servo configured for joints {', '.join(missing)}")
        return [by_joint[j] for j in joints]

    def models(self, joints: tuple[str, ...]) -> list[Model]:
        return [model(s.model) for s in self.servos_in(joints)]

    def arrays(self, joints: tuple[str, ...]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        ordered = self.servos_in(joints)
        return (np.array([s.id for s in ordered]), np.array([s.direction for s in ordered], dtype=float),
                np.array([s.offset for s in ordered]))


def load_bus_config(path: str | Path, port: str | None = None, baudrate: int | None = None) -> BusConfig:
    path = Path(path) if Path(path).exists() else CONFIG_DIR / f"{path}.yaml"
    if not path.is_file():
        shipped = ", ".join(sorted(p.stem for p in CONFIG_DIR.glob("*.yaml")))
        raise BackendError(f"{path}: no such driver config; shipped configs: {shipped}")
    try:
        raw = yaml.safe_load(path.read_text())
    except yaml.YAMLError as error:
        raise BackendError(f"{path}: not valid YAML: {error}") from None

    def need(mapping: dict, key: str, where: str) -> object:
        if not isinstance(mapping, dict) or key not in mapping:
            raise BackendError(f"{path}: {where}: missing field {key!r}")
        return mapping[key]

    protocol = float(raw.get("protocol", 2.0))
    if protocol not in (1.0, 2.0):
        raise BackendError(f"{path}: protocol: expected 2.0 (X series) or 1.0 (AX, MX), got {protocol}")
    rate = int(baudrate or need(raw, "baudrate", "top level"))  # type: ignore[call-overload]
    known = models()
    servos = []
    joints = need(raw, "joints", "top level")
    if not isinstance(joints, dict):
        raise BackendError(f"{path}: joints: expected a mapping joint: {{id, model, direction, offset}}")
    for joint, entry in joints.items():
        name = str(need(entry, "model", f"joints.{joint}"))
        if name not in known:
            raise BackendError(f"{path}: joints.{joint}.model: unknown model {name!r}; known: {', '.join(known)}")
        if known[name].protocol != protocol:
            same = ", ".join(n for n, m in known.items() if m.protocol == protocol)
            raise BackendError(f"{path}: joints.{joint}.model: {name} speaks Protocol {known[name].protocol}, "
                               f"the bus is configured for {protocol} ({same})")
        if rate not in known[name].baud_rates:
            raise BackendError(f"{path}: baudrate {rate} is not a rate of the {name} "
                               f"({', '.join(map(str, known[name].baud_rates))})")
        direction = int(entry.get("direction", 1))
        if direction not in (-1, 1):
            raise BackendError(f"{path}: joints.{joint}.direction: expected 1 or -1, got {direction}")
        servos.append(ServoConfig(joint, int(need(entry, "id", f"joints.{joint}")), name, direction, float(entry.get("offset", 0.0))))  # type: ignore[call-overload]
    ids = [s.id for s in servos]
    if len(set(ids)) != len(ids):
        raise BackendError(f"{path}: servo IDs repeat")
    policy = str(raw.get("on_servo_error", "stop_all"))
    if policy not in ("stop_all", "continue_without"):
        raise BackendError(f"{path}: on_servo_error: expected stop_all or continue_without, got {policy!r}")
    return BusConfig(port=str(port or need(raw, "port", "top level")), baudrate=rate, protocol=protocol,
                     servos=tuple(servos), return_delay_time=int(raw.get("return_delay_time", 0)),
                     on_servo_error=policy, source=str(path))
