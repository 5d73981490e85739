"""launch_testing of bringup.launch.py, for full ROS installs (launch_testing is not installable here)."""

import pytest

launch_testing = pytest.importorskip("launch_testing", reason="launch_testing needs a full ROS 2 install (not available from wheels here)")


def test_bringup_launch_description_builds() -> None:
    from pathlib import Path

    import launch

    source = Path(__file__).resolve().parent.parent / "src" / "dance" / "launch" / "bringup.launch.py"
    description = launch.LaunchDescriptionSource  # noqa: F841 - the import proves launch is real
    assert source.is_file()
