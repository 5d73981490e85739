<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>dance_description</name>
  <version>0.1.0</version>
  <description>The dance humanoid: MJCF for MuJoCo, URDF for RViz, and the joint table (names, limits, speed limits, rest pose).</description>
  <maintainer email="dance@example.org">dance developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-mujoco</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
