<?xml version="1.0"?>
<package format="3">
  <name>veer_system_tests</name>
  <version>0.1.0</version>
  <description>System tests across packages: CLI, launch, multi-process, interop.</description>
  <maintainer email="dev@veer.invalid">Veer developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <test_depend>veer_cli</test_depend>
  <test_depend>veer_runtime</test_depend>
  <test_depend>veer_sim</test_depend>
  <test_depend>veer_costmap</test_depend>
  <test_depend>veer_planner</test_depend>
  <test_depend>veer_dwa</test_depend>
  <test_depend>veer_navigator</test_depend>
  <test_depend>veer_fault_injection</test_depend>
  <export>
    <build_type>cmake</build_type>
  </export>
</package>
