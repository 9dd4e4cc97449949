<?xml version="1.0"?>
<package format="3">
  <name>veer_core</name>
  <version>0.1.0</version>
  <description>Veer core interfaces between algorithm packages (headers only, no DDS): the costmap view, cost values and the robot footprint.</description>
  <maintainer email="dev@veer.invalid">Veer developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <depend>eigen</depend>
  <test_depend>gtest</test_depend>
  <export>
    <build_type>cmake</build_type>
  </export>
</package>
