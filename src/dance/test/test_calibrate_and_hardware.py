"""dance calibrate and dance perform --port, on MuJoCo and on the bus emulator through the real SDK."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

from dance.calibration import CONFIG_FILE, read_latency_offset

SONG = Path(__file__).resolve().parents[1] / "dance" / "songs" / "default.ogg"


def dance(*args: str) -> list[str]:
    return [sys.executable, "-m", "dance.cli", *args]


def run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(dance(*args), capture_output=True, text=True, timeout=300)


def run_alone(*args: str) -> tuple[subprocess.CompletedProcess, list[str]]:
    """``run`` in a session of its own, and the processes left in that session once it has exited
    (its own children only: other runs of dance on the machine are not its leftovers)."""
    with subprocess.Popen(dance(*args), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True) as process:
        stdout, stderr = process.communicate(timeout=300)
    left = subprocess.run(["pgrep", "-s", str(process.pid)], capture_output=True, text=True).stdout.split()
    return subprocess.CompletedProcess(process.args, process.returncode, stdout, stderr), left


def test_calibration_brings_the_beat_offsets_within_target(tmp_path: Path) -> None:
    config = tmp_path / "music_player.yaml"
    shutil.copy(CONFIG_FILE, config)
    result = run("calibrate", str(SONG), "--write", str(config))
    assert result.returncode == 0, result.stderr
    offset = read_latency_offset(config)
    assert -0.08 < offset < -0.005, f"MuJoCo's position actuators lag their command: {result.stdout}"
    assert "ros2 param describe" in config.read_text() and "written by dance calibrate" in config.read_text(), "comments kept"

    before, after = tmp_path / "before.json", tmp_path / "after.json"
    assert run("perform", str(SONG), "--latency-offset", "0", "--report", str(before)).returncode == 0
    assert run("perform", str(SONG), "--latency-offset", str(offset), "--report", str(after)).returncode == 0
    uncalibrated = json.loads(before.read_text())["beat_offset_ms"]
    calibrated = json.loads(after.read_text())["beat_offset_ms"]
    assert calibrated["median"] <= 20.0 and calibrated["p95"] <= 50.0, calibrated
    assert calibrated["median"] < uncalibrated["median"], (uncalibrated, calibrated)
    assert calibrated["accented_beats"] > 0.8


def test_perform_on_dynamixel_servos_through_the_bus_emulator(tmp_path: Path) -> None:
    from servo_driver.dynamixel.config import load_bus_config
    from servo_driver.dynamixel.emulator import BusEmulator

    config = load_bus_config("humanoid20_dynamixel")
    report = tmp_path / "hw.json"
    with BusEmulator({s.id: s.model for s in config.servos}, baudrate=config.baudrate) as bus:
        result = run("perform", str(SONG), "--port", bus.device, "--duration", "5", "--report", str(report))
        goals = bus.goals(1)
        torque = bus.register(1, "torque_enable")
    assert result.returncode == 0, result.stderr
    data = json.loads(report.read_text())
    assert data["backend"] == "dynamixel" and data["faults"] == [] and data["limit_violations"] == 0
    assert data["tracking_rmse_rad"] < 0.05 and data["bas"] > 0.3
    assert len(goals) > 500, "the dance reached the bus at the control rate"
    assert torque == 0, "torque off at the end, after the move to rest"


def test_bad_input_end_to_end_is_one_line_and_leaves_nothing_running(tmp_path: Path) -> None:
    cases = [
        (("perform", str(SONG), "--port", "/dev/ttyNOPE3"), "serial port /dev/ttyNOPE3 does not exist"),
        (("perform", str(SONG), "--port", "/dev/null", "--config", str(tmp_path / "none.yaml")), "no such driver config"),
        (("perform", str(tmp_path / "missing.ogg")), "missing.ogg"),
        (("perform", str(SONG), "--robot", "no_such_robot"), "known robots"),
        (("calibrate", str(SONG), "--write", str(tmp_path / "absent.yaml")), "absent.yaml"),
    ]
    for args, expected in cases:
        result, leftover = run_alone(*args)
        assert result.returncode == 1, (args, result.stderr)
        assert "Traceback" not in result.stderr and expected in result.stderr, (args, result.stderr)
        assert len(result.stderr.strip().splitlines()) == 1, result.stderr
        assert not leftover, (args, "no process it started is left running")
