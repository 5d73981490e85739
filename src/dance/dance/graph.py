"""What bringup starts: the one node list both the launch file and the workspace test fixture read.

``started(arguments)`` gives, for the launch arguments given (the rest at their defaults), each
node to start with its parameter file under ``config/`` and the parameter overrides the
arguments set, typed by the node's schema (dance_nodes.parameters). An argument left empty
passes nothing: the node's parameter file, and beyond it the schema's default, applies (so a
driver config's port and baud rate are not overridden by a launch default).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from dance_nodes.parameters import SCHEMAS
from dance_nodes.schema import Value

CONFIG = Path(__file__).resolve().parent.parent / "config"


@dataclass(frozen=True)
class NodeSpec:
    package: str
    executable: str
    name: str
    config: str  # file name under config/
    only: str | None = None  # "sim" or "hardware": started only in that mode
    live: bool | None = None  # True: started only with live:=true (music heard); False: only without
    arguments: dict[str, str] = field(default_factory=dict)  # parameter <- launch argument
    calibrated: tuple[str, ...] = ()  # parameters that take dance calibrate's latency when no argument sets them


GRAPH = (
    NodeSpec("music_analyzer", "music_analyzer", "music_analyzer", "music_analyzer.yaml", live=False,
             arguments={"audio_file": "music", "n_clusters": "n_clusters"}),
    NodeSpec("music_analyzer", "music_player", "music_player", "music_player.yaml", live=False,
             arguments={"latency_offset": "latency_offset", "audio_output": "audio_output"}),
    NodeSpec("music_analyzer", "music_listener", "music_listener", "music_listener.yaml", live=True,
             arguments={"input": "input"}),
    NodeSpec("motion_library", "motion_library", "motion_library", "motion_library.yaml", arguments={"robot": "robot"}),
    NodeSpec("dance_planner", "dance_planner", "dance_planner", "dance_planner.yaml", live=False,
             arguments={"robot": "robot", "solver": "solver", "execution": "execution"}),
    NodeSpec("dance_planner", "online_planner", "online_planner", "online_planner.yaml", live=True,
             arguments={"robot": "robot", "latency_offset": "latency_offset"}, calibrated=("latency_offset",)),
    NodeSpec("servo_driver", "mujoco_sim", "mujoco_sim", "mujoco_sim.yaml", only="sim", arguments={"robot": "robot"}),
    NodeSpec("servo_driver", "dynamixel_driver", "dynamixel_driver", "dynamixel_driver.yaml", only="hardware",
             arguments={"robot": "robot", "config": "config", "port": "port", "baudrate": "baudrate"}),
)

LAUNCH_ARGUMENTS = {
    "music": ("", "the song to dance to (empty: the bundled default song)"),
    "sim": ("true", "true: MuJoCo twin (mujoco_sim); false: Dynamixel hardware (dynamixel_driver)"),
    "robot": ("", "robot description name or folder (empty: the nodes' own, humanoid20)"),
    "config": ("", "sim:=false: driver config, a file or a shipped name (empty: dynamixel_driver.yaml's)"),
    "port": ("", "sim:=false: serial port of the Dynamixel bus (empty: the driver config's)"),
    "baudrate": ("", "sim:=false: bus baud rate (empty: the driver config's)"),
    "n_clusters": ("", "structure clusters; 0 chooses automatically (empty: music_analyzer.yaml's)"),
    "solver": ("", "planner solver: auto, exact, exhaustive or genetic (empty: dance_planner.yaml's)"),
    "latency_offset": ("", "s the audio output lags behind the servos; live:=true: s added to every predicted beat "
                       "(empty: music_player.yaml's, written by dance calibrate)"),
    "audio_output": ("", "the sound device that plays the song: null (none), default, or a device's name or index "
                     "(empty: music_player.yaml's)"),
    "execution": ("", "how the plan reaches the driver: topic (latched) or action (ExecuteTrajectory) (empty: the planner's)"),
    "live": ("false", "true: dance to music as it is heard (music_listener, online_planner) instead of a file"),
    "input": ("", "live:=true: sound device name or number, 'default', or an audio file played in real time "
                  "(empty: music_listener.yaml's)"),
}


class LaunchArgumentError(ValueError):
    """A launch argument its node's schema refuses; the message names both."""


def _typed(spec: NodeSpec, parameter: str, argument: str, text: str) -> Value:
    schema = SCHEMAS[spec.name]
    kind = schema[parameter].kind
    try:
        value: Value = (text.lower() in ("true", "1", "yes")) if kind is bool else kind(text)
    except ValueError:
        takes = {int: "an integer", float: "a number"}.get(kind, kind.__name__)
        raise LaunchArgumentError(f"launch argument {argument}:={text}: {spec.name}.{parameter} takes {takes}") from None
    try:
        return schema[parameter].check(value, spec.name)
    except ValueError as error:
        raise LaunchArgumentError(f"launch argument {argument}:={text}: {error}") from None


def nodes(sim: bool = True, live: bool = False) -> list[NodeSpec]:
    mode = "sim" if sim else "hardware"
    return [n for n in GRAPH if n.only in (None, mode) and n.live in (None, live)]


def started(arguments: dict[str, str]) -> list[tuple[NodeSpec, dict[str, Value]]]:
    """The nodes ``arguments`` start (unknown arguments refused), each with its parameter overrides."""
    unknown = sorted(set(arguments) - set(LAUNCH_ARGUMENTS))
    if unknown:
        raise LaunchArgumentError(f"unknown launch arguments {', '.join(unknown)}; known: {', '.join(LAUNCH_ARGUMENTS)}")
    given = {name: arguments.get(name, default) for name, (default, _) in LAUNCH_ARGUMENTS.items()}
    sim, live = (given[name].lower() in ("true", "1", "yes") for name in ("sim", "live"))
    out = []
    for spec in nodes(sim, live):
        overrides = {parameter: _typed(spec, parameter, argument, given[argument])
                     for parameter, argument in spec.arguments.items() if given[argument] != ""}
        for parameter in spec.calibrated:
            if parameter not in overrides:
                overrides[parameter] = _calibrated_latency_offset()
        out.append((spec, overrides))
    return out


def _calibrated_latency_offset() -> float:
    """The one calibrated latency (music_player.yaml's, which dance calibrate writes): the live
    graph's planner shifts its beats by it as the file graph's player shifts the song."""
    from dance.calibration import read_latency_offset  # it reads the CONFIG folder named here

    return read_latency_offset()
