"""Radians <-> servo units, in one place. X series: 4096 ticks a turn, 2048 is the centre;
velocity in 0.229 rpm; current in 2.69 mA; voltage in 0.1 V. Other models' resolutions and
centres (AX, MX) are in models.py and passed to the same two functions."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

TICKS_PER_TURN = 4096
CENTER_TICK = 2048
RAD_PER_TICK = 2.0 * np.pi / TICKS_PER_TURN
RAD_S_PER_VELOCITY_UNIT = 0.229 * 2.0 * np.pi / 60.0
AMPERE_PER_CURRENT_UNIT = 0.00269
TORQUE_PER_AMPERE = 1.78  # N m / A, XM430-W350 at 12 V (4.1 N m at 2.3 A stall)


def rad_to_ticks(rad: npt.ArrayLike, direction: npt.ArrayLike, offset: npt.ArrayLike, rad_per_tick: npt.ArrayLike = RAD_PER_TICK,
                 center: npt.ArrayLike = CENTER_TICK, max_tick: npt.ArrayLike = TICKS_PER_TURN - 1) -> np.ndarray:
    """Joint radians to goal ticks: servo angle = direction * (joint - offset). The defaults are
    the X series'; pass a model's resolution, centre and last tick for others (models.py)."""
    servo = np.asarray(direction) * (np.asarray(rad, dtype=float) - np.asarray(offset))
    return np.clip(np.round(servo / np.asarray(rad_per_tick)) + center, 0, max_tick).astype(np.int64)


def ticks_to_rad(ticks: npt.ArrayLike, direction: npt.ArrayLike, offset: npt.ArrayLike, rad_per_tick: npt.ArrayLike = RAD_PER_TICK,
                 center: npt.ArrayLike = CENTER_TICK) -> np.ndarray:
    return (np.asarray(ticks, dtype=float) - center) * np.asarray(rad_per_tick) / np.asarray(direction) + np.asarray(offset)


def signed(value: int, size: int) -> int:
    """A little-endian register value of ``size`` bytes read as two's complement."""
    bits = 8 * size
    return value - (1 << bits) if value >= 1 << (bits - 1) else value
