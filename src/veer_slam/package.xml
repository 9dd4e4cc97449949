<?xml version="1.0"?>
<package format="3">
  <name>veer_slam</name>
  <version>0.1.0</version>
  <description>Veer laser SLAM: Hector-style multi-resolution scan-to-map matching into submaps, a pose graph with branch-and-bound loop closure optimised with Ceres (library, no DDS), the veer_slam::Slam component, and the veer_slam_replay program for CARMEN logs.</description>
  <maintainer email="dev@veer.invalid">Veer developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <depend>eigen</depend>
  <depend>libceres-dev</depend>
  <depend>veer_localization</depend>
  <depend>veer_runtime</depend>
  <depend>veer_interfaces</depend>
  <build_depend>cli11</build_depend>
  <test_depend>gtest</test_depend>
  <export>
    <build_type>cmake</build_type>
  </export>
</package>
