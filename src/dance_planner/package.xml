<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>dance_planner</name>
  <version>0.1.0</version>
  <description>The mapping criteria, exact and fast solvers, baselines, trajectory synthesis; node dance_planner.</description>
  <maintainer email="dance@example.org">dance developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>trajectory_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>dance_interfaces</exec_depend>
  <exec_depend>dance_nodes</exec_depend>
  <exec_depend>dance_description</exec_depend>
  <exec_depend>motion_library</exec_depend>
  <exec_depend>music_analyzer</exec_depend>
  <exec_depend>servo_driver</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
