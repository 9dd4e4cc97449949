<?xml version="1.0"?>
<package format="3">
  <name>veer_localization</name>
  <version>0.1.0</version>
  <description>Veer localization: map_server map files (load and save), CARMEN laser logs, trajectory error, AMCL (KLD-sampling particle filter, odometry motion model, likelihood field) as a library without DDS; the veer_localization::MapServer and veer_localization::Amcl components; the veer_localization_replay program.</description>
  <maintainer email="dev@veer.invalid">Veer developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>zlib</depend>
  <depend>nlohmann-json3-dev</depend>
  <depend>veer_runtime</depend>
  <depend>veer_interfaces</depend>
  <build_depend>cli11</build_depend>
  <test_depend>gtest</test_depend>
  <export>
    <build_type>cmake</build_type>
  </export>
</package>
