<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>music_analyzer</name>
  <version>0.1.0</version>
  <description>Audio loading, beat and downbeat tracking, the thirty GTZAN features, k-means structure; nodes music_analyzer and music_player.</description>
  <maintainer email="dance@example.org">dance developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>dance_interfaces</exec_depend>
  <exec_depend>dance_nodes</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-librosa</exec_depend>
  <exec_depend>python3-soundfile</exec_depend>
  <exec_depend>python3-sklearn</exec_depend>
  <exec_depend>ffmpeg</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
