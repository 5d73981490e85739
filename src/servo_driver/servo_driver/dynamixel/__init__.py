"""Dynamixel servos: control table, units, config, the dynamixel-sdk backend and a bus emulator."""
