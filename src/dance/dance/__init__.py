"""Bringup and the ROS-free ``dance`` command line."""

from pathlib import Path

DEFAULT_SONG = Path(__file__).resolve().parent / "songs" / "default.ogg"
