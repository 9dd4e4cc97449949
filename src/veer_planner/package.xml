<?xml version="1.0"?>
<package format="3">
  <name>veer_planner</name>
  <version>0.1.0</version>
  <description>Veer global planner library (no DDS): grid A* and OMPL planners on the global costmap, cost-aware, with simplification, smoothing and path checks; and the MovingAI benchmark program veer_planner_bench.</description>
  <maintainer email="dev@veer.invalid">Veer developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <depend>veer_core</depend>
  <depend>eigen</depend>
  <depend>ompl</depend>
  <depend>veer_runtime</depend>
  <depend>veer_costmap</depend>
  <depend>veer_interfaces</depend>
  <build_depend>cli11</build_depend>
  <build_depend>nlohmann-json3-dev</build_depend>
  <test_depend>gtest</test_depend>
  <export>
    <build_type>cmake</build_type>
  </export>
</package>
