"""The workspace itself: eight valid packages, the generated interfaces, the set-up's promises."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
from catkin_pkg.package import parse_package

ROOT = Path(__file__).resolve().parent.parent
PACKAGES = ["dance", "dance_description", "dance_interfaces", "dance_nodes", "dance_planner", "motion_library", "music_analyzer", "servo_driver"]
VENV_BIN = Path(sys.prefix) / "bin"


@pytest.mark.parametrize("name", PACKAGES)
def test_package_xml_is_valid_format_3(name: str) -> None:
    package = parse_package(ROOT / "src" / name / "package.xml")
    package.validate()
    assert package.package_format == 3 and package.name == name
    assert package.licenses and package.maintainers and package.description
    if name != "dance_interfaces":
        assert (ROOT / "src" / name / "resource" / name).is_file()
        assert (ROOT / "src" / name / "README.md").is_file()
        assert f"$base/lib/{name}" in (ROOT / "src" / name / "setup.cfg").read_text()


def test_colcon_lists_the_eight_packages() -> None:
    listed = subprocess.run([str(VENV_BIN / "colcon"), "list", "--names-only", "--base-paths", "src"], cwd=ROOT,
                            capture_output=True, text=True, check=True).stdout.split()
    assert sorted(listed) == PACKAGES


def test_no_package_xml_at_the_root_hides_the_workspace() -> None:
    assert not (ROOT / "package.xml").exists()


def test_generated_interfaces_import_and_carry_their_fields() -> None:
    from dance_interfaces.action import ExecuteTrajectory
    from dance_interfaces.msg import Beat, ClipFeatures, DancePlan, MusicAnalysis, MusicSegment, PlannedSegment
    from dance_interfaces.srv import GetClip, ListClips

    analysis = MusicAnalysis(labels="ABAC", segments=[MusicSegment(label="A", features=[0.0] * 30)])
    assert analysis.segments[0].features.tolist() == [0.0] * 30
    assert Beat(downbeat=True).downbeat and ClipFeatures(name="wave").name == "wave"
    assert DancePlan(segments=[PlannedSegment(clip="wave")]).segments[0].clip == "wave"
    assert GetClip.Response().trajectory.joint_names == [] and ListClips.Response().clips == []
    goal = ExecuteTrajectory.Goal()
    goal.trajectory.joint_names = ["l_elbow"]
    assert ExecuteTrajectory.Result.PREEMPTED == 3 and hasattr(ExecuteTrajectory.Feedback(), "tracking_error_rms")


def test_dance_runs_from_the_venv_without_sourcing() -> None:
    env = {"PATH": "/usr/bin:/bin", "HOME": str(Path.home())}
    out = subprocess.run([str(VENV_BIN / "dance"), "--help"], env=env, capture_output=True, text=True, check=True).stdout
    for command in ("analyze", "plan", "perform", "demo", "clips"):
        assert command in out
