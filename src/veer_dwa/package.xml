<?xml version="1.0"?>
<package format="3">
  <name>veer_dwa</name>
  <version>0.1.0</version>
  <description>Veer's Dynamic Window Approach local controller: the paper's DWA on a distance field of the local costmap, with moving-obstacle prediction.</description>
  <maintainer email="dev@veer.invalid">Veer developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <depend>eigen</depend>
  <depend>veer_core</depend>
  <depend>veer_runtime</depend>
  <depend>veer_costmap</depend>
  <depend>veer_interfaces</depend>
  <test_depend>gtest</test_depend>
  <export>
    <build_type>cmake</build_type>
  </export>
</package>
