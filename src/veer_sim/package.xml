<?xml version="1.0"?>
<package format="3">
  <name>veer_sim</name>
  <version>0.1.0</version>
  <description>Veer simulator: worlds, a differential-drive robot, laser, odometry and moving obstacles, as a library and as the veer_sim::Simulator component.</description>
  <maintainer email="dev@veer.invalid">Veer developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <build_depend>yaml-cpp</build_depend>
  <build_depend>eigen</build_depend>
  <depend>veer_interfaces</depend>
  <depend>veer_runtime</depend>
  <exec_depend>yaml-cpp</exec_depend>
  <test_depend>gtest</test_depend>
  <export>
    <build_type>cmake</build_type>
  </export>
</package>
