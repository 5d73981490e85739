"""Every command with its bad inputs: one line naming what is wrong, exit code 1, no traceback.
(Malformed options, such as a number that is not one, are argparse's: its usage line, exit 2.)"""

from __future__ import annotations

from pathlib import Path

import pytest

from dance.cli import main

SONG = Path(__file__).resolve().parents[1] / "dance" / "songs" / "default.ogg"

CASES = {
    "analyze missing song": (["analyze", "/no/such/song.mp3"], "no such file"),
    "analyze negative clusters": (["analyze", str(SONG), "--clusters", "-1"], "n_clusters must be >= 0"),
    "clips missing folder": (["clips", "--clips", "/no/such/clips"], "/no/such/clips"),
    "clips unknown robot": (["clips", "--robot", "no_such_robot"], "known robots"),
    "plan missing analysis": (["plan", "--analysis", "/no/such/analysis.json"], "/no/such/analysis.json"),
    "plan bad weight": (["plan", str(SONG), "--weights", "beat=many"], "is not a number"),
    "plan unknown criterion": (["plan", str(SONG), "--weights", "style=1"], "unknown criteria style"),
    "plan negative motion graph": (["plan", str(SONG), "--motion-graph", "-1"], "--motion-graph"),
    "perform missing port": (["perform", str(SONG), "--port", "/dev/ttyNOPE9"], "/dev/ttyNOPE9"),
    "perform unknown config": (["perform", str(SONG), "--port", "/dev/ttyNOPE9", "--config", "nosuch"], "no such driver config"),
    "perform missing reference beats": (["perform", str(SONG), "--reference-beats", "/no/such.beats"], "no such reference beats file"),
    "calibrate unknown robot": (["calibrate", str(SONG), "--robot", "no_such_robot"], "known robots"),
    "experiment missing song": (["experiment", "/no/such/song.wav"], "no such song"),
    "experiment missing corpus": (["experiment", str(SONG), "--corpus", "/no/such/corpus"], "no corpus here"),
    "import-bvh missing file": (["import-bvh", "/no/such/take.bvh", "--out", "clips"], "/no/such/take.bvh"),
    "import-bvh dwell of one": (["import-bvh", "/no/such/take.bvh", "--out", "clips", "--dwell", "1"],
                                "--dwell 1.0: expected a number from 0"),
    "live missing file": (["live", "--input", "/no/such/song.wav"], "/no/such/song.wav"),
    "live no such sound device": (["live", "--input", "no such sound card"], "no such sound card"),
    "live unknown robot": (["live", "--input", str(SONG), "--robot", "no_such_robot"], "known robots"),
    "live video on servos": (["live", "--input", str(SONG), "--port", "/dev/ttyNOPE9", "--video", "v.mp4"], "/dev/ttyNOPE9"),
    "emulate-bus unknown config": (["emulate-bus", "--config", "nosuch"], "no such driver config"),
    "emulate-bus unknown robot": (["emulate-bus", "--robot", "no_such_robot"], "known robots"),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_input_is_one_line_and_exit_code_one(case: str, capsys: pytest.CaptureFixture[str], tmp_path: Path,
                                                 monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    argv, message = CASES[case]
    assert main(argv) == 1, case
    err = capsys.readouterr().err
    assert err.startswith(f"dance {argv[0]}: error: ") and message in err, err
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1, err


@pytest.mark.parametrize("argv", [["analyze", str(SONG), "--clusters", "many"], ["perform", "--latency-offset", "soon"],
                                  ["plan", "--solver", "fastest"], ["perform", "--sim", "--port", "/dev/ttyUSB0"]])
def test_malformed_options_are_usage_errors(argv: list[str], capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as code:
        main(argv)
    assert code.value.code == 2
    assert "error:" in capsys.readouterr().err
