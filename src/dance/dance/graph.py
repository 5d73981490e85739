"""What bringup starts: the one node list both the launch file and the workspace test fixture read.

``nodes(sim=True, overrides)`` gives, for each node, its package, executable, name, parameter
file under ``config/`` and the parameter overrides that launch arguments set.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

CONFIG = Path(__file__).resolve().parent.parent / "config"


@dataclass(frozen=True)
class NodeSpec:
    package: str
    executable: str
    name: str
    config: str  # file name under config/
    only: str | None = None  # "sim" or "hardware": started only in that mode
    arguments: dict[str, str] = field(default_factory=dict)  # parameter <- launch argument


GRAPH = (
    NodeSpec("music_analyzer", "music_analyzer", "music_analyzer", "music_analyzer.yaml",
             arguments={"audio_file": "music", "n_clusters": "n_clusters"}),
    NodeSpec("music_analyzer", "music_player", "music_player", "music_player.yaml", arguments={"latency_offset": "latency_offset"}),
    NodeSpec("motion_library", "motion_library", "motion_library", "motion_library.yaml", arguments={"robot": "robot"}),
    NodeSpec("dance_planner", "dance_planner", "dance_planner", "dance_planner.yaml", arguments={"robot": "robot", "solver": "solver", "execution": "execution"}),
    NodeSpec("servo_driver", "mujoco_sim", "mujoco_sim", "mujoco_sim.yaml", only="sim", arguments={"robot": "robot"}),
    NodeSpec("servo_driver", "dynamixel_driver", "dynamixel_driver", "dynamixel_driver.yaml", only="hardware",
             arguments={"robot": "robot", "port": "port", "baudrate": "baudrate"}),
)

def _configured(config: str, node: str, parameter: str) -> str:
    """A parameter's value in its config file, as a launch argument's default (so the default does
    not override what `dance calibrate` wrote)."""
    import yaml

    return str(yaml.safe_load((CONFIG / config).read_text())[node]["ros__parameters"][parameter])


LAUNCH_ARGUMENTS = {
    "music": ("", "the song to dance to (empty: the bundled default song)"),
    "sim": ("true", "true: MuJoCo twin (mujoco_sim); false: Dynamixel hardware (dynamixel_driver)"),
    "robot": ("humanoid20", "robot description name or folder"),
    "port": ("/dev/ttyUSB0", "serial port of the Dynamixel bus (sim:=false)"),
    "baudrate": ("1000000", "Dynamixel bus baud rate (sim:=false)"),
    "n_clusters": ("0", "structure clusters; 0 chooses automatically"),
    "solver": ("auto", "planner solver: auto, exact, exhaustive or genetic"),
    "latency_offset": (_configured("music_player.yaml", "music_player", "latency_offset"),
                       "s the audio output lags behind the servos (default: config/music_player.yaml's, written by dance calibrate)"),
    "execution": ("topic", "how the plan reaches the driver: topic (latched) or action (ExecuteTrajectory)"),
}


def nodes(sim: bool = True) -> list[NodeSpec]:
    mode = "sim" if sim else "hardware"
    return [n for n in GRAPH if n.only in (None, mode)]
