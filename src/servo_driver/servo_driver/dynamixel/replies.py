"""Collecting the status packets of one group read by servo ID, tolerant of missing replies.

The SDK's GroupSyncRead.rxPacket gives up at the first servo that does not answer, and then
reports every servo as unavailable: one silent servo would look like a lost bus. Here each
status packet that arrives before the deadline is kept under the ID it carries, so one silent
servo costs only its own reading (and one timeout) and the others still count.
"""

from __future__ import annotations

import select
import time

import dynamixel_sdk as sdk

ID, LENGTH_L, LENGTH_H, ERROR, DATA = 4, 5, 6, 8, 9  # Protocol 2.0 status packet offsets


def reply_timeout(servos: int, size: int, byte_seconds: float, return_delay: float, latency: float) -> float:
    """Seconds to wait for ``servos`` status packets of ``size`` data bytes: their bytes, their
    return delays, twice the USB latency timer, and 2 ms of slack (the SDK's own margin)."""
    return servos * ((11 + size) * byte_seconds + return_delay) + 2.0 * latency + 0.002


def _wait_readable(port: sdk.PortHandler, deadline: float) -> None:
    """Sleep until the port has bytes (or the deadline): the SDK polls a zero-timeout port in a
    busy loop, which takes a core from the servos' other users (on a loaded machine, the bus
    emulator) for the whole wait."""
    serial_port = getattr(port, "ser", None)
    if serial_port is None or serial_port.in_waiting:
        return
    select.select([serial_port.fileno()], [], [], max(0.0, deadline - time.monotonic()))


def collect(packet: sdk.PacketHandler, port: sdk.PortHandler, ids: set[int], size: int,
            timeout: float) -> dict[int, tuple[int, bytes]]:
    """(error byte, data) per answering servo of ``ids``, after a sync read was sent."""
    replies: dict[int, tuple[int, bytes]] = {}
    deadline = time.monotonic() + timeout
    port.setPacketTimeoutMillis(timeout * 1000.0)
    while len(replies) < len(ids) and time.monotonic() < deadline:
        _wait_readable(port, deadline)
        raw, result = packet.rxPacket(port, False)
        if result == sdk.COMM_RX_TIMEOUT:
            break
        if result != sdk.COMM_SUCCESS:
            continue  # a corrupt packet: that servo's reading is missing this cycle
        servo_id = raw[ID]
        length = raw[LENGTH_L] | raw[LENGTH_H] << 8
        if servo_id in ids and length == size + 4:
            replies[servo_id] = (raw[ERROR], bytes(raw[DATA: DATA + size]))
    return replies
