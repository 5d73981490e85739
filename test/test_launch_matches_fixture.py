"""The launch file and the test fixture start the same nodes with the same parameters.

launch and launch_ros cannot be installed here, so they are stood in for by recorders while the
real bringup.launch.py builds its description; on a full ROS install, test_launch_testing.py
runs it for real.
"""

from __future__ import annotations

import importlib.util
import sys
import types
from pathlib import Path
from typing import Any

import pytest
from ros_graph import CONFIG, ROOT, command_line, ros_value

from dance.calibration import read_latency_offset
from dance.graph import LAUNCH_ARGUMENTS, LaunchArgumentError, started

LAUNCH_FILE = ROOT / "src" / "dance" / "launch" / "bringup.launch.py"


class Recorded:
    def __init__(self, *args: Any, **kwargs: Any) -> None:
        self.args, self.kwargs = args, kwargs


class Context:
    def __init__(self, arguments: dict[str, str]) -> None:
        self.arguments = arguments


class LaunchConfiguration(Recorded):
    def perform(self, context: Context) -> str:
        return context.arguments[self.args[0]]


def _stub_modules(share: Path) -> dict[str, types.ModuleType]:
    modules = {name: types.ModuleType(name) for name in
               ("launch", "launch.actions", "launch.substitutions", "launch_ros", "launch_ros.actions",
                "ament_index_python", "ament_index_python.packages")}
    modules["launch"].LaunchDescription = lambda actions: list(actions)  # type: ignore[attr-defined]
    modules["launch.actions"].DeclareLaunchArgument = type("DeclareLaunchArgument", (Recorded,), {})  # type: ignore[attr-defined]
    modules["launch.actions"].OpaqueFunction = type("OpaqueFunction", (Recorded,), {})  # type: ignore[attr-defined]
    modules["launch.substitutions"].LaunchConfiguration = LaunchConfiguration  # type: ignore[attr-defined]
    modules["launch_ros.actions"].Node = type("Node", (Recorded,), {})  # type: ignore[attr-defined]
    modules["ament_index_python.packages"].get_package_share_directory = lambda package: str(share)  # type: ignore[attr-defined]
    return modules


CASES = [{"sim": "true"}, {"sim": "false"}, {"sim": "false", "config": "robotis_op3"},
         {"sim": "true", "music": "/songs/x.ogg", "robot": "humanoid20", "n_clusters": "3", "solver": "exact"},
         {"live": "true"}, {"live": "true", "sim": "false", "input": "USB Audio"}]


@pytest.mark.parametrize("given", CASES)
def test_launch_file_starts_the_fixture_graph(given: dict[str, str], monkeypatch: pytest.MonkeyPatch) -> None:
    for name, module in _stub_modules(CONFIG.parent).items():
        monkeypatch.setitem(sys.modules, name, module)
    spec = importlib.util.spec_from_file_location("bringup_launch", LAUNCH_FILE)
    assert spec and spec.loader
    launch = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(launch)
    actions = launch.generate_launch_description()
    declared = {a.args[0]: a.kwargs for a in actions if type(a).__name__ == "DeclareLaunchArgument"}
    assert set(declared) == set(LAUNCH_ARGUMENTS)
    assert all(kw["description"] for kw in declared.values())
    arguments = {k: kw["default_value"] for k, kw in declared.items()} | given
    (opaque,) = [a for a in actions if type(a).__name__ == "OpaqueFunction"]
    launched = opaque.kwargs["function"](Context(arguments), *opaque.kwargs["args"])
    started_by_launch = []
    for node in launched:
        params_file, overrides = node.kwargs["parameters"]
        started_by_launch.append([node.kwargs["package"], node.kwargs["executable"], node.kwargs["name"], Path(params_file).name]
                                 + sorted(f"{k}:={ros_value(v)}" for k, v in overrides.items()))
    if not given.get("music"):
        given = {**given, "music": str(CONFIG.parent / "songs" / "default.ogg")}
    expected = []
    for spec_, overrides in started(given):
        command = command_line(spec_, overrides)
        expected.append([spec_.package, spec_.executable, spec_.name, Path(command[command.index("--params-file") + 1]).name]
                        + sorted(command[i + 1] for i, part in enumerate(command) if part == "-p"))
    assert started_by_launch == expected


def test_live_mode_swaps_the_file_nodes_for_the_listening_ones() -> None:
    file_mode = {s.name for s, _ in started({})}
    live = {s.name: o for s, o in started({"live": "true", "input": "hw:1"})}
    assert {"music_analyzer", "music_player", "dance_planner"} <= file_mode
    assert not {"music_listener", "online_planner"} & file_mode
    assert set(live) == file_mode - {"music_analyzer", "music_player", "dance_planner"} | {"music_listener", "online_planner"}
    assert live["music_listener"] == {"input": "hw:1"}


def test_the_live_planner_takes_the_calibrated_latency_unless_the_launch_line_sets_one() -> None:
    (planner,) = [o for s, o in started({"live": "true"}) if s.name == "online_planner"]
    assert planner["latency_offset"] == read_latency_offset() != 0.0, "dance calibrate's figure, music_player.yaml's"
    (planner,) = [o for s, o in started({"live": "true", "latency_offset": "0.05"}) if s.name == "online_planner"]
    assert planner["latency_offset"] == 0.05


def test_empty_arguments_pass_nothing_so_the_config_files_apply() -> None:
    (driver,) = [o for s, o in started({"sim": "false"}) if s.name == "dynamixel_driver"]
    assert driver == {}, "port, baud rate and config come from dynamixel_driver.yaml and the driver config"
    (driver,) = [o for s, o in started({"sim": "false", "config": "robotis_op3", "baudrate": "2000000"}) if s.name == "dynamixel_driver"]
    assert driver == {"config": "robotis_op3", "baudrate": 2000000}


@pytest.mark.parametrize("arguments,message", [({"solver": "fastest"}, "not one of auto"), ({"n_clusters": "many"}, "takes an integer"),
                                              ({"sim": "true", "nope": "1"}, "unknown launch arguments nope")])
def test_bad_launch_arguments_are_named(arguments: dict[str, str], message: str) -> None:
    with pytest.raises(LaunchArgumentError, match=message):
        started(arguments)
