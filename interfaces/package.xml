<?xml version="1.0"?>
<package format="3">
  <name>veer_interfaces</name>
  <version>0.1.0</version>
  <description>Veer message and service types: the ROS 2 Jazzy interfaces Veer uses and its own, generated with fastddsgen, with their type hashes, a type registry and a generic XCDR1 codec.</description>
  <maintainer email="dev@veer.invalid">Veer developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <build_depend>fastddsgen</build_depend>
  <build_depend>python3-rosidl</build_depend>
  <depend>libfastrtps-dev</depend>
  <depend>libfastcdr-dev</depend>
  <depend>libyaml-cpp-dev</depend>
  <test_depend>libgtest-dev</test_depend>
  <export>
    <build_type>cmake</build_type>
  </export>
</package>
