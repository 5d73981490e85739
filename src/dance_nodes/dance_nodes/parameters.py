"""The schema of every node's parameters: the one place their defaults, ranges and choices are
written. The nodes declare from these (schema.declare), the parameter files of
``src/dance/config`` set only what differs, the launch arguments whose default means "what the
node or its file says" pass nothing, and the CLI takes its defaults from here.
"""

from __future__ import annotations

from dance_description.robot import DEFAULT_ROBOT
from dance_nodes.schema import Parameter, Schema

CRITERIA = ("beat", "repetition", "intensity", "transition", "connectivity")
SOLVERS = ("auto", "exact", "exhaustive", "genetic")
EXECUTIONS = ("topic", "action")
ROBOT = Parameter("robot", DEFAULT_ROBOT, "robot description: a name under dance_description/robots or a folder", read_only=True)
CONTROL_RATE = Parameter("control_rate", 100.0, "executor rate, Hz", range=(10.0, 1000.0), read_only=True)

MUSIC_ANALYZER = Schema("music_analyzer", (
    Parameter("audio_file", "", "the song to analyse (wav, flac, ogg, mp3); the launch file's music argument", read_only=True),
    Parameter("n_clusters", 0, "structure clusters; 0 chooses automatically", range=(0, 26), read_only=True),
    Parameter("beats_per_segment", 16, "beats in one segment", range=(4, 64), read_only=True),
))

MUSIC_PLAYER = Schema("music_player", (
    Parameter("latency_offset", 0.0, "s the audio output lags behind the servos; the song starts this much earlier "
              "(dance calibrate writes it)", range=(-1.0, 1.0)),
    Parameter("audio_output", "null", "null: keep time without sound; else the sound device that plays the song (a unique "
              "part of its name, or its index; default: the system's)", read_only=True),
))

MOTION_LIBRARY = Schema("motion_library", (
    Parameter("clip_folders", ["composed"], "folders of clip YAML files, or the bundled sections composed and mocap",
              read_only=True),
    ROBOT,
))

DANCE_PLANNER = Schema("dance_planner", (
    *(Parameter(f"weights.{c}", 1.0, f"weight of the {c} criterion", range=(0.0, 100.0)) for c in CRITERIA),
    Parameter("solver", "auto", "how the clip sequence is searched", choices=SOLVERS),
    Parameter("lead_time", 3.0, "s between publishing the plan and the music's start", range=(0.5, 60.0)),
    Parameter("trajectory_rate_hz", 50.0, "points per second of the published trajectory", range=(5.0, 500.0)),
    ROBOT,
    Parameter("motion_graph_clips", 0, "also offer this many clips composed on the motion graph (0: the library's alone)",
              range=(0, 2000)),
    Parameter("execution", "topic", "how the trajectory reaches the driver: topic (latched) or action (ExecuteTrajectory)",
              choices=EXECUTIONS),
    Parameter("physics_check", True, "play the plan in MuJoCo first and plan again without a clip the robot falls in"),
))

MUJOCO_SIM = Schema("mujoco_sim", (
    ROBOT,
    CONTROL_RATE,
    Parameter("publish_clock", False, "publish the simulated time on /clock (for nodes run with use_sim_time:=true)", read_only=True),
    Parameter("viewer", False, "open MuJoCo's interactive viewer (needs a display)", read_only=True),
))

DYNAMIXEL_DRIVER = Schema("dynamixel_driver", (
    ROBOT,
    Parameter("config", "humanoid20_dynamixel", "driver config: a file, or a shipped name (humanoid20_dynamixel, "
              "robotis_op3, humanoid20_mx28_protocol1)"),
    Parameter("port", "", "serial port; empty: the config's"),
    Parameter("baudrate", 0, "baud rate; 0: the config's", range=(0, 4_500_000)),
    CONTROL_RATE,
    Parameter("autostart", True, "configure and activate at start-up, without a lifecycle manager", read_only=True),
))

MUSIC_LISTENER = Schema("music_listener", (
    Parameter("input", "default", "a sound device (name, a unique part of it, or index; default: the default input) "
              "or an audio file played at real-time speed", read_only=True),
    Parameter("sample_rate", 0.0, "Hz the device captures at; 0: 22050 Hz, else the device's default rate, resampled",
              range=(0.0, 192000.0), read_only=True),
    Parameter("reopen_seconds", 2.0, "s between attempts to reopen a device that failed or disappeared", range=(0.5, 60.0)),
))

ONLINE_PLANNER = Schema("online_planner", (
    *(Parameter(f"weights.{c}", 1.0, f"weight of the {c} criterion", range=(0.0, 100.0)) for c in CRITERIA),
    Parameter("trajectory_rate_hz", 50.0, "points per second of the published trajectories", range=(10.0, 200.0),
              read_only=True),
    Parameter("latency_offset", 0.0, "s added to every predicted beat time: minus the lag of the robot's motion behind "
              "its command (the launch passes music_player.yaml's, which dance calibrate writes)", range=(-1.0, 1.0)),
    ROBOT,
))

SCHEMAS = {s.node: s for s in (MUSIC_ANALYZER, MUSIC_PLAYER, MOTION_LIBRARY, DANCE_PLANNER, MUJOCO_SIM, DYNAMIXEL_DRIVER,
                               MUSIC_LISTENER, ONLINE_PLANNER)}
