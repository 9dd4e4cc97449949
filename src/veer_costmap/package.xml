<?xml version="1.0"?>
<package format="3">
  <name>veer_costmap</name>
  <version>0.1.0</version>
  <description>Veer costmap: an OctoMap-backed layered 2D costmap (static, obstacle and inflation layers; global or rolling window) and its component.</description>
  <maintainer email="dev@veer.invalid">Veer developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <depend>veer_core</depend>
  <depend>veer_runtime</depend>
  <depend>veer_interfaces</depend>
  <depend>octomap</depend>
  <depend>eigen</depend>
  <test_depend>gtest</test_depend>
  <test_depend>veer_sim</test_depend>
  <export>
    <build_type>cmake</build_type>
  </export>
</package>
