"""Start the bringup graph (or part of it) as separate processes, the way ros2 launch would.

Each node runs from its installed executable (``.venv/lib/<package>/<executable>``, what
``ros2 run`` finds) with its parameter file from src/dance/config and the overrides its launch
arguments map to, on a private ROS_DOMAIN_ID with discovery on loopback only.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "src" / "dance"))
from dance.graph import CONFIG, NodeSpec, nodes, started  # noqa: E402
from dance_nodes.schema import Value  # noqa: E402

PREFIX = Path(sys.prefix)


def ros_environment(domain_id: int) -> dict[str, str]:
    env = dict(os.environ)
    env.update(ROS_DOMAIN_ID=str(domain_id), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST",
               RMW_IMPLEMENTATION="rmw_fastrtps_cpp", PYTHONUNBUFFERED="1")
    return env


def ros_value(value: Value) -> str:
    """A parameter value as ``-p name:=value`` spells it (YAML)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    return str(value)


def command_line(spec: NodeSpec, overrides: dict[str, Value]) -> list[str]:
    """The command ros2 launch runs for ``spec`` with its parameter ``overrides``."""
    executable = PREFIX / "lib" / spec.package / spec.executable
    line = [str(executable), "--ros-args", "-r", f"__node:={spec.name}", "--params-file", str(CONFIG / spec.config)]
    for parameter, value in overrides.items():
        line += ["-p", f"{parameter}:={ros_value(value)}"]
    return line


@dataclass
class Graph:
    domain_id: int
    logs: Path
    processes: dict[str, subprocess.Popen] = field(default_factory=dict)

    def start(self, specs: list[NodeSpec], arguments: dict[str, str]) -> None:
        """Start ``specs`` (of dance.graph) with the overrides the launch ``arguments`` give them."""
        env = ros_environment(self.domain_id)
        sim = all(spec.only != "hardware" for spec in specs)
        overrides = {spec.name: o for spec, o in started({"sim": "true" if sim else "false", **arguments})}
        for spec in specs:
            log = open(self.logs / f"{spec.name}.log", "w")
            self.processes[spec.name] = subprocess.Popen(command_line(spec, overrides[spec.name]), env=env, stdout=log,
                                                         stderr=subprocess.STDOUT, start_new_session=True)

    def alive(self) -> dict[str, bool]:
        return {name: p.poll() is None for name, p in self.processes.items()}

    def log(self, name: str) -> str:
        return (self.logs / f"{name}.log").read_text()

    def stop(self, timeout: float = 10.0) -> None:
        for p in self.processes.values():
            if p.poll() is None:
                os.killpg(p.pid, signal.SIGINT)
        deadline = time.monotonic() + timeout
        for p in self.processes.values():
            try:
                p.wait(max(0.1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait()


def select(names: list[str], sim: bool = True, live: bool = False) -> list[NodeSpec]:
    chosen = [n for n in nodes(sim, live) if n.name in names]
    missing = set(names) - {n.name for n in chosen}
    assert not missing, f"not in the bringup graph: {missing}"
    return chosen
