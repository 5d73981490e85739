"""The servo models the driver knows: protocol, position resolution, and the units it reports in.

From the ROBOTIS e-Manual of each model. X series (Protocol 2.0): 4096 ticks a turn, centre
2048, velocity in 0.229 rpm. AX (Protocol 1.0): 1024 ticks over 300 degrees, centre 512,
speed in 0.111 rpm. MX (Protocol 1.0 firmware): 4096 ticks a turn, centre 2048, 0.114 rpm.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

RPM = 2.0 * math.pi / 60.0  # rad/s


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


X_TICK = 2.0 * math.pi / 4096
AX_TICK = math.radians(300.0) / 1024

MODELS = {m.name: m for m in (
    Model("XM430-W350", 1020, 2.0, X_TICK, 2048, 4095, 0.229 * RPM, 4.1),
    Model("XM430-W210", 1030, 2.0, X_TICK, 2048, 4095, 0.229 * RPM, 3.0),
    Model("XH430-W350", 1010, 2.0, X_TICK, 2048, 4095, 0.229 * RPM, 3.4),
    Model("XM540-W270", 1120, 2.0, X_TICK, 2048, 4095, 0.229 * RPM, 10.6),
    Model("AX-12A", 12, 1.0, AX_TICK, 512, 1023, 0.111 * RPM, 1.5),
    Model("AX-18A", 18, 1.0, AX_TICK, 512, 1023, 0.111 * RPM, 1.8),
    Model("MX-28", 29, 1.0, X_TICK, 2048, 4095, 0.114 * RPM, 2.5),
    Model("MX-64", 310, 1.0, X_TICK, 2048, 4095, 0.114 * RPM, 6.0),
    Model("MX-106", 320, 1.0, X_TICK, 2048, 4095, 0.114 * RPM, 8.4),
)}
