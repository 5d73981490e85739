"""How a control cycle talks to the servos: one strategy a Dynamixel protocol, over the control
tables of models.py.

- ``SyncRead`` (Protocol 2.0, X series): one GroupSyncRead of every servo's state block a
  cycle, then one small housekeeping GroupSyncRead, round-robin over groups of ``poll_group``
  servos: their error register, then their health block (voltage, temperature). Reading all of
  them every cycle would not fit a 10 ms period at 1 Mbps with 20 servos; one group a cycle does
  and still sees every servo's errors every few tens of ms.
- ``PerServoRead`` (Protocol 1.0, AX and MX): no sync read in the protocol, so each servo's state
  block (position, speed, load, voltage, temperature) is one READ; the error bits come in every
  status packet, so there is nothing to poll.
Both write every goal in one SYNC WRITE.
"""

from __future__ import annotations

import abc
from typing import TYPE_CHECKING

import dynamixel_sdk as sdk

from servo_driver.dynamixel import replies
from servo_driver.dynamixel.models import Entry, Model
from servo_driver.errors import BackendError

if TYPE_CHECKING:
    from servo_driver.dynamixel.backend import DynamixelBackend


def shared_entry(models: list[Model], name: str) -> Entry:
    """The entry ``name`` of every model on the bus: one group packet addresses them all, so they must agree."""
    entries = {m.entry(name) for m in models}
    if len(entries) != 1:
        raise BackendError(f"the servos on the bus keep {name} at different addresses "
                           f"({', '.join(sorted({m.name for m in models}))}): one bus, one control table layout")
    return entries.pop()


class BusProtocol(abc.ABC):
    """One protocol's way through a cycle, for ``backend``'s port and servos."""

    def __init__(self, backend: DynamixelBackend) -> None:
        self.backend = backend
        self.goal = shared_entry(backend.models, "goal_position")
        self.torque = shared_entry(backend.models, "torque_enable")

    def make_groups(self, port: sdk.PortHandler) -> None:
        """The SDK's group packets, bound to ``port`` (made anew after a reconnection)."""
        packet = self.backend.packet
        self.goal_writer = sdk.GroupSyncWrite(port, packet, self.goal.address, self.goal.size)
        self.torque_writer = sdk.GroupSyncWrite(port, packet, self.torque.address, self.torque.size)

    @abc.abstractmethod
    def read_states(self) -> dict[int, tuple[int, bytes]]:
        """(status error byte, state block) of every servo that answered this cycle."""

    def housekeeping(self) -> None:  # noqa: B027 - a protocol whose replies carry everything polls nothing
        """After the goal write: the next poll of error bits and health, where the protocol needs one."""

    def poll_all(self) -> None:  # noqa: B027 - likewise
        """Every poll once (at configure, so that health is known before the first cycles)."""


class SyncRead(BusProtocol):
    def make_groups(self, port: sdk.PortHandler) -> None:
        super().make_groups(port)
        b = self.backend
        self.block = shared_entry_block(b.models, "state")
        self.state_reader = sdk.GroupSyncRead(port, b.packet, self.block.address, self.block.size)
        for servo_id in b.servo_ids:
            self.state_reader.addParam(servo_id)
        self.polls: list[tuple[sdk.GroupSyncRead, str, Entry, list[int]]] = []
        errors = shared_entry(b.models, b.models[0].errors)
        health = shared_entry_block(b.models, "health")
        step = max(1, b.poll_group)
        for first in range(0, len(b.servo_ids), step):
            group = b.servo_ids[first: first + step]
            for kind, entry in (("errors", errors), ("health", health)):
                reader = sdk.GroupSyncRead(port, b.packet, entry.address, entry.size)
                for servo_id in group:
                    reader.addParam(servo_id)
                self.polls.append((reader, kind, entry, group))
        self.cycle = 0

    def read_states(self) -> dict[int, tuple[int, bytes]]:
        return self.group_read(self.state_reader, self.backend.servo_ids, self.block.size)

    def group_read(self, reader: sdk.GroupSyncRead, ids: list[int], size: int) -> dict[int, tuple[int, bytes]]:
        """Send one GroupSyncRead; the replies that came, by servo ID (the disabled left out)."""
        b = self.backend
        wanted = {i for i in ids if i not in b.disabled}
        if not wanted or reader.txPacket() != sdk.COMM_SUCCESS:
            return {}
        timeout = replies.reply_timeout(len(wanted), size, 10.0 / b.bus.baudrate, b.bus.return_delay_time * 2e-6, b.latency)
        return replies.collect(b.packet, b.port_handler(), wanted, size, timeout)

    def poll(self, index: int) -> None:
        reader, kind, entry, group = self.polls[index]
        for servo_id, (_, data) in self.group_read(reader, group, entry.size).items():
            k = self.backend.index[servo_id]
            if kind == "health":
                self.backend.decode_health(k, data, entry.address)
            else:
                self.backend.check_error_bits(k, data[0])

    def poll_all(self) -> None:
        for index in range(len(self.polls)):
            self.poll(index)

    def housekeeping(self) -> None:
        index = self.cycle % len(self.polls)
        self.cycle += 1
        self.poll(index)


def shared_entry_block(models: list[Model], section: str) -> Entry:
    blocks = {m.state_block if section == "state" else m.health_block for m in models}
    if len(blocks) != 1 or None in blocks:
        raise BackendError(f"the servos on the bus read their {section} from different places "
                           f"({', '.join(sorted({m.name for m in models}))})")
    block = blocks.pop()
    assert block is not None
    return block


class PerServoRead(BusProtocol):
    def read_states(self) -> dict[int, tuple[int, bytes]]:
        b = self.backend
        port, got = b.port_handler(), {}
        for k, servo_id in enumerate(b.servo_ids):
            if servo_id in b.disabled:
                continue
            block = b.models[k].state_block
            data, result, error = b.packet.readTxRx(port, servo_id, block.address, block.size)
            if result == sdk.COMM_SUCCESS and len(data) == block.size:
                got[servo_id] = (int(error), bytes(data))
        return got


def for_protocol(protocol: float, backend: DynamixelBackend) -> BusProtocol:
    return SyncRead(backend) if protocol == 2.0 else PerServoRead(backend)
