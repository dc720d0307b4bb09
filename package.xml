<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>gpsr_smach</name>
  <version>0.1.0</version>
  <description>A RoboCup@Home GPSR task executor: spoken commands interpreted into task lists, compiled at run time into nested SMACH state machines whose leaves call ROS 2 skill actions; with a pybullet simulator of the robot and its home.</description>
  <maintainer email="maintainers@gpsr-smach.invalid">gpsr-smach maintainers</maintainer>
  <license>Apache-2.0</license>

  <depend>rclpy</depend>
  <depend>gpsr_interfaces</depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>ament_index_python</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
