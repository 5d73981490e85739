"""The servo models the driver knows, each from its own file of ``config/models/`` (as ROBOTIS
keeps one control table a model): protocol, model number, position resolution and centre, the
units its registers count in, the control table entries, the baud rate codes, the error bits,
what configure writes, and which fields a cycle reads.

The driver and the bus emulator both read these files: a new model is a new file, not code.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

import yaml

from servo_driver.errors import BackendError

MODEL_DIR = Path(__file__).resolve().parents[2] / "config" / "models"
RPM = 2.0 * math.pi / 60.0  # rad/s
UNITS = ("position", "velocity", "current", "load", "decivolt", "celsius")
SIGNS = ("unsigned", "twos_complement", "bit10")
ERROR_PLACES = ("status_byte",)  # or the name of a register


@dataclass(frozen=True)
class Entry:
    """A control table entry: where it is and how many bytes (little-endian)."""

    address: int
    size: int


@dataclass(frozen=True)
class Field:
    """A register a cycle reads: its entry, the unit it counts in, and how its sign is kept."""

    name: str
    entry: Entry
    unit: str
    sign: str

    def raw(self, block: bytes, block_address: int) -> int:
        offset = self.entry.address - block_address
        value = int.from_bytes(block[offset: offset + self.entry.size], "little")
        if self.sign == "twos_complement" and value >= 1 << (8 * self.entry.size - 1):
            return value - (1 << (8 * self.entry.size))
        if self.sign == "bit10":  # Protocol 1.0 speed and load: bit 10 set is clockwise (negative here)
            return -(value & 0x3FF) if value & 0x400 else value & 0x3FF
        return value


@dataclass(frozen=True)
class Model:
    name: str
    number: int  # the model number register
    protocol: float
    rad_per_tick: float
    center_tick: int
    max_tick: int
    rad_s_per_velocity_unit: float
    stall_torque: float  # N m at 12 V
    newton_metre_per_current_unit: float  # Protocol 2.0 current; 0 where there is none
    load_unit: float  # Protocol 1.0 load, fraction of the stall torque; 0 where there is none
    table: dict[str, Entry]
    table_size: int
    baud_rates: dict[int, int]  # baud -> register code
    hardware_errors: dict[int, str]  # bit -> name
    set_up: tuple[tuple[str, int | None], ...]  # (entry, value; None: the bus config's return delay)
    state: tuple[Field, ...]
    health: tuple[Field, ...]
    errors: str  # "status_byte" or the register holding the error bits
    source: str

    def entry(self, name: str) -> Entry:
        try:
            return self.table[name]
        except KeyError:
            raise BackendError(f"{self.source}: the {self.name} control table has no entry {name!r}") from None

    def block(self, fields: tuple[Field, ...]) -> Entry:
        """The one contiguous read that covers ``fields``."""
        start = min(f.entry.address for f in fields)
        return Entry(start, max(f.entry.address + f.entry.size for f in fields) - start)

    @property
    def state_block(self) -> Entry:
        return self.block(self.state)

    @property
    def health_block(self) -> Entry | None:
        return self.block(self.health) if self.health else None

    def error_bits(self, *names: str) -> int:
        """The mask of the named hardware errors (e.g. "overheating")."""
        by_name = {name: bit for bit, name in self.hardware_errors.items()}
        unknown = [n for n in names if n not in by_name]
        if unknown:
            raise BackendError(f"{self.source}: the {self.name} has no hardware error {', '.join(unknown)}; "
                               f"it has {', '.join(by_name)}")
        return sum(1 << by_name[n] for n in names)

    def error_names(self, bits: int) -> list[str]:
        return [name for bit, name in self.hardware_errors.items() if bits & (1 << bit)]

    @property
    def error_mask(self) -> int:
        return sum(1 << bit for bit in self.hardware_errors)


def load_model(path: Path) -> Model:
    """One model file. Raises BackendError naming the file and the field that is wrong."""
    try:
        raw: dict[str, Any] = yaml.safe_load(path.read_text())
        table = {str(k): Entry(int(v[0]), int(v[1])) for k, v in raw["control_table"].items()}

        def fields(section: str) -> tuple[Field, ...]:
            out = []
            for name, (unit, sign) in (raw.get(section) or {}).items():
                if name not in table or unit not in UNITS or sign not in SIGNS:
                    raise ValueError(f"{section}.{name}: expected a control table entry with a unit of {UNITS} and a sign of {SIGNS}")
                out.append(Field(str(name), table[name], str(unit), str(sign)))
            return tuple(out)

        position, units = raw["position"], raw["units"]
        errors = str(raw["errors"])
        if errors not in ERROR_PLACES and errors not in table:
            raise ValueError(f"errors: expected status_byte or a control table entry, got {errors!r}")
        set_up = tuple((str(name), None if value is None else int(value)) for name, value in raw["set_up"])
        for name, _ in set_up:
            if name not in table:
                raise ValueError(f"set_up: {name!r} is not in the control table")
        return Model(
            name=str(raw["model"]), number=int(raw["model_number"]), protocol=float(raw["protocol"]),
            rad_per_tick=math.radians(float(position["range_deg"])) / int(position["resolution"]),
            center_tick=int(position["center"]), max_tick=int(position["max"]),
            rad_s_per_velocity_unit=float(units["velocity_rpm"]) * RPM, stall_torque=float(units["stall_torque"]),
            newton_metre_per_current_unit=float(units.get("current_a", 0.0)) * float(units.get("torque_per_ampere", 0.0)),
            load_unit=float(units.get("load", 0.0)), table=table, table_size=int(raw["table_size"]),
            baud_rates={int(k): int(v) for k, v in raw["baud_rates"].items()},
            hardware_errors={int(k): str(v) for k, v in raw["hardware_errors"].items()},
            set_up=set_up, state=fields("state"), health=fields("health"), errors=errors, source=str(path))
    except (OSError, yaml.YAMLError, KeyError, TypeError, ValueError, IndexError) as error:
        raise BackendError(f"{path}: not a servo model file: {error}") from None


@lru_cache(maxsize=1)
def models() -> dict[str, Model]:
    """Every model of MODEL_DIR, by name."""
    found = {}
    for path in sorted(MODEL_DIR.glob("*.yaml")):
        model = load_model(path)
        found[model.name] = model
    return found


def model(name: str) -> Model:
    known = models()
    if name not in known:
        raise BackendError(f"unknown servo model {name!r}; known: {', '.join(known)} (files in {MODEL_DIR})")
    return known[name]
