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
from ros_graph import CONFIG, ROOT, command_line

from dance.graph import LAUNCH_ARGUMENTS, nodes

LAUNCH_FILE = ROOT / "src" / "dance" / "launch" / "bringup.launch.py"


class Recorded:
    def __init__(self, *args: Any, **kwargs: Any) -> None:
        self.args, self.kwargs = args, kwargs


class Substitution(Recorded):
    pass


def _stub_modules(share: Path) -> dict[str, types.ModuleType]:
    modules = {name: types.ModuleType(name) for name in
               ("launch", "launch.actions", "launch.conditions", "launch.substitutions", "launch_ros", "launch_ros.actions",
                "ament_index_python", "ament_index_python.packages")}
    modules["launch"].LaunchDescription = lambda actions: list(actions)  # type: ignore[attr-defined]
    modules["launch.actions"].DeclareLaunchArgument = Recorded  # type: ignore[attr-defined]
    for name in ("IfCondition", "UnlessCondition"):
        setattr(modules["launch.conditions"], name, type(name, (Recorded,), {}))
    for name in ("LaunchConfiguration", "PythonExpression"):
        setattr(modules["launch.substitutions"], name, type(name, (Substitution,), {}))
    modules["launch_ros.actions"].Node = type("Node", (Recorded,), {})  # type: ignore[attr-defined]
    modules["ament_index_python.packages"].get_package_share_directory = lambda package: str(share)  # type: ignore[attr-defined]
    return modules


def _evaluate(value: Any, arguments: dict[str, str]) -> str:
    if type(value).__name__ == "LaunchConfiguration":
        return arguments[value.args[0]]
    if type(value).__name__ == "PythonExpression":
        return str(eval("".join(_evaluate(v, arguments) for v in value.args[0])))  # noqa: S307 - our own expression
    return str(value)


@pytest.mark.parametrize("sim", [True, False])
def test_launch_file_starts_the_fixture_graph(sim: bool, monkeypatch: pytest.MonkeyPatch) -> None:
    for name, module in _stub_modules(CONFIG.parent).items():
        monkeypatch.setitem(sys.modules, name, module)
    spec = importlib.util.spec_from_file_location("bringup_launch", LAUNCH_FILE)
    assert spec and spec.loader
    launch = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(launch)
    actions = launch.generate_launch_description()
    declared = {a.args[0]: a.kwargs for a in actions if type(a).__name__ == "Recorded" and a.args}
    assert set(declared) == set(LAUNCH_ARGUMENTS)
    assert all(kw["description"] for kw in declared.values())
    arguments = {k: kw["default_value"] for k, kw in declared.items()}
    arguments["sim"] = "true" if sim else "false"
    started = []
    for node in (a for a in actions if type(a).__name__ == "Node"):
        condition = node.kwargs["condition"]
        if condition is not None:
            flag = _evaluate(condition.args[0], arguments) == "true"
            if flag != (type(condition).__name__ == "IfCondition"):
                continue
        params_file, overrides = node.kwargs["parameters"]
        line = [node.kwargs["package"], node.kwargs["executable"], node.kwargs["name"], Path(params_file).name]
        line += sorted(f"{k}:={_evaluate(v, arguments)}" for k, v in overrides.items())
        started.append(line)
    expected = []
    for spec_ in nodes(sim):
        command = command_line(spec_, arguments)
        overrides = sorted(command[i + 1] for i, part in enumerate(command) if part == "-p")
        expected.append([spec_.package, spec_.executable, spec_.name, Path(command[command.index("--params-file") + 1]).name] + overrides)
    assert started == expected
