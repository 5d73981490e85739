"""The motion library's clips fetched over its services (/motion_library/list_clips, get_clip),
for the planner nodes."""

from __future__ import annotations

from rclpy.callback_groups import CallbackGroup
from rclpy.node import Node

from dance_description import RobotDescription
from dance_interfaces.srv import GetClip, ListClips
from dance_planner.errors import PlanningError
from dance_planner.messages import SAMPLES_PER_BEAT, FetchedClips, entry_from_service


class ClipsClient:
    def __init__(self, node: Node, robot: RobotDescription, group: CallbackGroup | None = None) -> None:
        self.robot = robot
        self.list_client = node.create_client(ListClips, "/motion_library/list_clips", callback_group=group)
        self.get_client = node.create_client(GetClip, "/motion_library/get_clip", callback_group=group)

    def fetch(self, timeout: float = 30.0) -> FetchedClips:
        """Every clip of the library, rebuilt from the services' samples. Raises PlanningError
        when the services are not up within ``timeout`` s or refuse a clip."""
        for client in (self.list_client, self.get_client):
            if not client.wait_for_service(timeout_sec=timeout):
                raise PlanningError(f"service {client.srv_name} is not available: is the motion_library node running?")
        listing = self.list_client.call(ListClips.Request())
        if listing is None:
            raise PlanningError("service /motion_library/list_clips gave no answer")
        entries = []
        for features in listing.clips:
            request = GetClip.Request(name=features.name, tempo_bpm=features.native_tempo_bpm,
                                      rate_hz=SAMPLES_PER_BEAT * features.native_tempo_bpm / 60.0)
            reply = self.get_client.call(request)
            if reply is None or not reply.success:
                raise PlanningError(f"get_clip {features.name}: {reply.message if reply is not None else 'no answer'}")
            entries.append(entry_from_service(features, reply.trajectory, self.robot))
        return FetchedClips(entries, self.robot)
