<?xml version="1.0"?>
<package format="3">
  <name>veer_navigator</name>
  <version>0.1.0</version>
  <description>Veer navigator: goal checks and the plan, follow, goal check state machine with a progress checker and recoveries (library without DDS), and the veer_navigator::Navigator component.</description>
  <maintainer email="dev@veer.invalid">Veer developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <depend>veer_core</depend>
  <depend>eigen</depend>
  <depend>veer_runtime</depend>
  <depend>veer_costmap</depend>
  <depend>veer_interfaces</depend>
  <test_depend>gtest</test_depend>
  <export>
    <build_type>cmake</build_type>
  </export>
</package>
