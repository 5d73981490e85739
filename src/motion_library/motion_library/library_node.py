"""Node motion_library: serves the clips' features (ListClips) and trajectories (GetClip).

Features are computed once per clip file and cached; every request re-checks the files'
modification times, so an edited clip is served fresh without a restart.
"""

from __future__ import annotations

from pathlib import Path

from builtin_interfaces.msg import Duration
from rclpy.node import Node
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

from dance_description import load_robot
from dance_interfaces.msg import ClipFeatures
from dance_interfaces.srv import GetClip, ListClips
from dance_nodes.parameters import MOTION_LIBRARY
from dance_nodes.schema import ParameterError, declare
from dance_nodes.spin import run
from motion_library.errors import ClipError
from motion_library.library import ClipEntry, MotionLibrary

DEFAULT_RATE_HZ = 100.0


def features_msg(entry: ClipEntry) -> ClipFeatures:
    clip = entry.clip
    return ClipFeatures(name=entry.key, n_beats=clip.beats, native_tempo_bpm=clip.tempo_bpm, tags=list(clip.tags),
                        mirrorable=clip.mirrorable, intensity=entry.features.intensity, span=entry.features.span,
                        density=entry.features.density)


class MotionLibraryNode(Node):
    def __init__(self) -> None:
        super().__init__("motion_library")
        try:
            params = declare(self, MOTION_LIBRARY)
        except ParameterError as error:
            raise SystemExit(str(error)) from None
        folders: list[str | Path] = [str(folder) for folder in params["clip_folders"] if str(folder)]
        self.library = MotionLibrary(folders, load_robot(str(params["robot"])))
        self.create_service(ListClips, "/motion_library/list_clips", self.list_clips)
        self.create_service(GetClip, "/motion_library/get_clip", self.get_clip)
        self.get_logger().info(f"{len(self.library)} clips from {', '.join(map(str, self.library.folders))}")

    def _refresh(self) -> None:
        try:
            if self.library.reload():
                self.get_logger().info(f"clip files changed: {len(self.library)} clips")
        except ClipError as error:
            self.get_logger().error(f"keeping the previous library: {error}")

    def list_clips(self, request: ListClips.Request, response: ListClips.Response) -> ListClips.Response:
        self._refresh()
        response.clips = [features_msg(e) for e in self.library.entries]
        return response

    def get_clip(self, request: GetClip.Request, response: GetClip.Response) -> GetClip.Response:
        self._refresh()
        key = request.name + ("~mirrored" if request.mirrored and not request.name.endswith("~mirrored") else "")
        try:
            entry = self.library.get(key)
            times, positions, velocities = entry.clip.sample(request.tempo_bpm or None, request.rate_hz or DEFAULT_RATE_HZ)
        except ClipError as error:
            response.success, response.message = False, str(error)
            return response
        trajectory = JointTrajectory(joint_names=list(entry.clip.joint_names))
        for t, q, v in zip(times, positions, velocities):
            sec = int(t)
            trajectory.points.append(JointTrajectoryPoint(positions=q.tolist(), velocities=v.tolist(),
                                                          time_from_start=Duration(sec=sec, nanosec=int((t - sec) * 1e9))))
        response.success, response.clip, response.trajectory = True, features_msg(entry), trajectory
        return response


def main(args: list[str] | None = None) -> None:
    run(MotionLibraryNode, args)
