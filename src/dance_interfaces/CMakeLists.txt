cmake_minimum_required(VERSION 3.16)
project(dance_interfaces)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)
find_package(builtin_interfaces REQUIRED)
find_package(trajectory_msgs REQUIRED)
find_package(action_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/Beat.msg"
  "msg/BeatPrediction.msg"
  "msg/ClipFeatures.msg"
  "msg/DancePlan.msg"
  "msg/LiveBar.msg"
  "msg/MusicAnalysis.msg"
  "msg/MusicSegment.msg"
  "msg/PlannedSegment.msg"
  "srv/GetClip.srv"
  "srv/ListClips.srv"
  "action/ExecuteTrajectory.action"
  DEPENDENCIES std_msgs builtin_interfaces trajectory_msgs action_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
