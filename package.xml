<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>tire_model_ros</name>
  <version>0.1.0</version>
  <description>
    Salaani's analytical tire model (Tire Science and Technology, 2008): tire forces and
    moments from physical parameters, as a ROS-free numpy library and a ROS 2 node that
    serves per-wheel wrenches to simulation graphs.
  </description>
  <maintainer email="maintainers@tire-model-ros.invalid">tire_model_ros maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <!-- the launch file -->
  <exec_depend>launch</exec_depend>
  <exec_depend>launch_ros</exec_depend>
  <exec_depend>ament_index_python</exec_depend>
  <!-- tire-model bag (replay, play, record, compare): rosbags from pip (rosdistro's
       python3-rosbags-pip key; rosdep installs it with pip) -->
  <exec_depend>python3-rosbags-pip</exec_depend>
  <!-- optional: tire-model fit refines with scipy, tire-model plot draws with matplotlib,
       mujoco_sim_node (the demo) drives MuJoCo (python3-mujoco-pip: pip) -->
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-mujoco-pip</exec_depend>

  <test_depend>ament_flake8</test_depend>
  <test_depend>ament_pep257</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-hypothesis</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
