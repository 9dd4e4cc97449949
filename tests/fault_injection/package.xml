<?xml version="1.0"?>
<package format="3">
  <name>veer_fault_injection</name>
  <version>0.1.0</version>
  <description>Fault injection: the FaultInjector component (drops or corrupts LaserScan, Odometry and TFMessage traffic on a schedule: drop, all_inf, all_nan, freeze, stale_stamp, throw) and the StatusRecorder (the stack's stop reasons and navigation states, as JSON lines), for the fault tests and for real robots.</description>
  <maintainer email="dev@veer.invalid">Veer developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <depend>veer_runtime</depend>
  <depend>veer_interfaces</depend>
  <build_depend>nlohmann-json3-dev</build_depend>
  <test_depend>gtest</test_depend>
  <export>
    <build_type>cmake</build_type>
  </export>
</package>
