"""Radians <-> position ticks, in one place: servo angle = direction x (joint - offset); each
model's resolution, centre and last tick come from its model file (models.py)."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt


def rad_to_ticks(rad: npt.ArrayLike, direction: npt.ArrayLike, offset: npt.ArrayLike, rad_per_tick: npt.ArrayLike,
                 center: npt.ArrayLike, max_tick: npt.ArrayLike) -> np.ndarray:
    """Joint radians to goal ticks, clipped to the servo's range."""
    servo = np.asarray(direction) * (np.asarray(rad, dtype=float) - np.asarray(offset))
    return np.clip(np.round(servo / np.asarray(rad_per_tick)) + center, 0, max_tick).astype(np.int64)


def ticks_to_rad(ticks: npt.ArrayLike, direction: npt.ArrayLike, offset: npt.ArrayLike, rad_per_tick: npt.ArrayLike,
                 center: npt.ArrayLike) -> np.ndarray:
    return (np.asarray(ticks, dtype=float) - center) * np.asarray(rad_per_tick) / np.asarray(direction) + np.asarray(offset)
