"""The latency offset `dance calibrate` measures, kept in the music_player's parameter file.

latency_offset is "s the audio output lags behind the servos": the player starts the audio that
much before the plan's stamp. A servo (or simulated actuator) that lags its command by L makes
the offset -L: the audio waits for the motion.
"""

from __future__ import annotations

import re
from pathlib import Path

import yaml

from dance.errors import CalibrationError
from dance.graph import CONFIG

CONFIG_FILE = CONFIG / "music_player.yaml"
LINE = re.compile(r"^(\s*latency_offset:\s*)([^\s#]+)(.*)$", re.MULTILINE)


def read_latency_offset(path: Path = CONFIG_FILE) -> float:
    try:
        value = yaml.safe_load(path.read_text())["music_player"]["ros__parameters"]["latency_offset"]
        return float(value)
    except (OSError, yaml.YAMLError, KeyError, TypeError, ValueError) as error:
        raise CalibrationError(f"{path}: cannot read music_player.ros__parameters.latency_offset ({error})") from None


def write_latency_offset(path: Path, offset: float) -> None:
    """Replace the value in place, keeping the file's comments and layout."""
    try:
        text = path.read_text()
    except OSError as error:
        raise CalibrationError(f"{path}: cannot read the parameter file ({error})") from None
    if not LINE.search(text):
        raise CalibrationError(f"{path}: no latency_offset line to write (expected music_player.ros__parameters.latency_offset)")
    path.write_text(LINE.sub(lambda m: f"{m.group(1)}{offset:.4f}{m.group(3)}", text, count=1))
    read_latency_offset(path)
