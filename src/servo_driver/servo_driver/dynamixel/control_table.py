"""The X-series (XM430-W350) Protocol 2.0 control table entries the driver and the emulator use.

Addresses and sizes from the ROBOTIS e-Manual for the XM430-W350 (Protocol 2.0).
"""

from __future__ import annotations

from dataclasses import dataclass

from servo_driver.dynamixel.models import MODELS


@dataclass(frozen=True)
class Entry:
    address: int
    size: int


MODEL_NUMBER = Entry(0, 2)
FIRMWARE_VERSION = Entry(6, 1)
ID = Entry(7, 1)
BAUD_RATE = Entry(8, 1)
RETURN_DELAY_TIME = Entry(9, 1)  # x 2 us
OPERATING_MODE = Entry(11, 1)  # 3: position control
TEMPERATURE_LIMIT = Entry(31, 1)
MAX_VOLTAGE_LIMIT = Entry(32, 2)
MIN_VOLTAGE_LIMIT = Entry(34, 2)
VELOCITY_LIMIT = Entry(44, 4)
MAX_POSITION_LIMIT = Entry(48, 4)
MIN_POSITION_LIMIT = Entry(52, 4)
SHUTDOWN = Entry(63, 1)
TORQUE_ENABLE = Entry(64, 1)
LED = Entry(65, 1)
STATUS_RETURN_LEVEL = Entry(68, 1)
HARDWARE_ERROR_STATUS = Entry(70, 1)
POSITION_P_GAIN = Entry(84, 2)
PROFILE_ACCELERATION = Entry(108, 4)
PROFILE_VELOCITY = Entry(112, 4)
GOAL_POSITION = Entry(116, 4)
PRESENT_CURRENT = Entry(126, 2)
PRESENT_VELOCITY = Entry(128, 4)
PRESENT_POSITION = Entry(132, 4)
PRESENT_INPUT_VOLTAGE = Entry(144, 2)
PRESENT_TEMPERATURE = Entry(146, 1)
TABLE_SIZE = 147

# every cycle: present current, velocity and position (10 bytes); every few cycles the health
# block: input voltage and temperature (3 bytes), and the hardware error status
STATE_BLOCK = Entry(PRESENT_CURRENT.address, PRESENT_POSITION.address + PRESENT_POSITION.size - PRESENT_CURRENT.address)
HEALTH_BLOCK = Entry(PRESENT_INPUT_VOLTAGE.address, PRESENT_TEMPERATURE.address + 1 - PRESENT_INPUT_VOLTAGE.address)

POSITION_CONTROL_MODE = 3
MODEL_NUMBERS = {name: m.number for name, m in MODELS.items()}
BAUD_RATES = {9600: 0, 57600: 1, 115200: 2, 1000000: 3, 2000000: 4, 3000000: 5, 4000000: 6, 4500000: 7}

# hardware error status bits
INPUT_VOLTAGE_ERROR = 1 << 0
OVERHEATING_ERROR = 1 << 2
MOTOR_ENCODER_ERROR = 1 << 3
ELECTRICAL_SHOCK_ERROR = 1 << 4
OVERLOAD_ERROR = 1 << 5
ERROR_NAMES = {INPUT_VOLTAGE_ERROR: "input_voltage", OVERHEATING_ERROR: "overheating", MOTOR_ENCODER_ERROR: "motor_encoder",
               ELECTRICAL_SHOCK_ERROR: "electrical_shock", OVERLOAD_ERROR: "overload"}


def error_names(bits: int) -> list[str]:
    return [name for bit, name in ERROR_NAMES.items() if bits & bit]
