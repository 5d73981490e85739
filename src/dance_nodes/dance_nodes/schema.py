"""A node's parameters, declared once from a schema, in the manner of ros2_controllers'
generate_parameter_library: each parameter's type, default, description, range or choices and
whether it is read-only. ``declare`` gives a node all of them with descriptors (ranges and
choices shown by ``ros2 param describe``), checks the values it was started with, refuses bad
changes at run time, and returns the values; the launch file and the CLI read the same defaults.
ROS-free except ``declare``, which imports rclpy when called.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

Value = bool | int | float | str | list[str] | list[float]


class ParameterError(ValueError):
    """A parameter value outside its schema; the message names the node, the parameter and what it takes."""


@dataclass(frozen=True)
class Parameter:
    name: str
    default: Value
    description: str
    range: tuple[float, float] | None = None  # inclusive, for int and float
    choices: tuple[str, ...] = ()  # for str
    read_only: bool = False  # fixed once the node is up (what it was built from)

    @property
    def kind(self) -> type:
        return type(self.default)

    def check(self, value: Any, node: str) -> Value:
        """``value`` as this parameter's type; raises ParameterError naming it otherwise."""
        where = f"{node}: parameter {self.name}"
        kind = self.kind
        if kind is float and isinstance(value, int) and not isinstance(value, bool):
            value = float(value)
        if kind is list:
            if not isinstance(value, (list, tuple)):
                raise ParameterError(f"{where}: expected a list, got {value!r}")
            value = list(value)
        elif not isinstance(value, kind) or (kind is not bool and isinstance(value, bool)):
            raise ParameterError(f"{where}: expected {kind.__name__}, got {value!r}")
        if self.range is not None and not self.range[0] <= value <= self.range[1]:  # type: ignore[operator]
            raise ParameterError(f"{where}: {value!r} is outside [{self.range[0]:g}, {self.range[1]:g}]")
        if self.choices and value not in self.choices:
            raise ParameterError(f"{where}: {value!r} is not one of {', '.join(self.choices)}")
        return value  # type: ignore[no-any-return]


@dataclass(frozen=True)
class Schema:
    node: str
    parameters: tuple[Parameter, ...]
    doc: str = ""
    _by_name: dict[str, Parameter] = field(default_factory=dict, compare=False, repr=False)

    def __post_init__(self) -> None:
        self._by_name.update({p.name: p for p in self.parameters})

    def __getitem__(self, name: str) -> Parameter:
        return self._by_name[name]

    def __contains__(self, name: object) -> bool:
        return name in self._by_name

    def defaults(self) -> dict[str, Value]:
        return {p.name: p.default for p in self.parameters}

    def check(self, values: dict[str, Any]) -> dict[str, Value]:
        """Every value checked (unknown names refused), with the defaults for the rest."""
        unknown = sorted(set(values) - set(self._by_name))
        if unknown:
            raise ParameterError(f"{self.node}: unknown parameters {', '.join(unknown)}; "
                                 f"it has {', '.join(p.name for p in self.parameters)}")
        return {p.name: p.check(values[p.name], self.node) if p.name in values else p.default for p in self.parameters}


def _descriptor(parameter: Parameter) -> Any:
    from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor

    descriptor = ParameterDescriptor(description=parameter.description, read_only=parameter.read_only)
    if parameter.range is not None and parameter.kind is float:
        descriptor.floating_point_range = [FloatingPointRange(from_value=float(parameter.range[0]),
                                                              to_value=float(parameter.range[1]), step=0.0)]
    elif parameter.range is not None and parameter.kind is int:
        descriptor.integer_range = [IntegerRange(from_value=int(parameter.range[0]), to_value=int(parameter.range[1]), step=1)]
    if parameter.choices:
        descriptor.additional_constraints = f"one of: {', '.join(parameter.choices)}"
    return descriptor


def declare(node: Any, schema: Schema, only: Sequence[str] | None = None) -> dict[str, Any]:
    """Declare ``schema``'s parameters on the rclpy ``node``; returns their checked values.

    Raises ParameterError (the node should exit with its message) when a value it was started
    with is outside the schema. Later changes outside it are refused with the same message.
    """
    from rcl_interfaces.msg import SetParametersResult

    values: dict[str, Any] = {}  # each checked against its schema's type
    for parameter in schema.parameters:
        if only is not None and parameter.name not in only:
            continue
        declared = node.declare_parameter(parameter.name, parameter.default, _descriptor(parameter))
        values[parameter.name] = parameter.check(declared.value, schema.node)

    def on_set(changes: list[Any]) -> Any:
        for change in changes:
            if change.name in schema:
                try:
                    schema[change.name].check(change.value, schema.node)
                except ParameterError as error:
                    return SetParametersResult(successful=False, reason=str(error))
        return SetParametersResult(successful=True)

    node.add_on_set_parameters_callback(on_set)
    return values
