<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>dance</name>
  <version>0.1.0</version>
  <description>Bringup: the launch file, configuration, the ROS-free dance command line and the bundled default song.</description>
  <maintainer email="dance@example.org">dance developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>launch</exec_depend>
  <exec_depend>launch_ros</exec_depend>
  <exec_depend>music_analyzer</exec_depend>
  <exec_depend>motion_library</exec_depend>
  <exec_depend>dance_planner</exec_depend>
  <exec_depend>servo_driver</exec_depend>
  <exec_depend>dance_description</exec_depend>
  <exec_depend>dance_nodes</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-tqdm</exec_depend>
  <exec_depend>python3-rosbags-pip</exec_depend>
  <exec_depend>ffmpeg</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
