<?xml version="1.0"?>
<package format="3">
  <name>veer_interop_tests</name>
  <version>0.1.0</version>
  <description>Proof of ROS 2 wire compatibility without ROS: a Cyclone DDS client of the running stack (the same IDL compiled with Cyclone's idlc), the byte layouts seen on the wire, the Fast DDS discovery server, and the stack split over network namespaces.</description>
  <maintainer email="dev@veer.invalid">Veer developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <build_depend>veer_interfaces</build_depend>
  <!-- Debian: cyclonedds-dev, cyclonedds-tools (idlc); fastdds-tools; iproute2. Optional:
       without Cyclone DDS the Cyclone tests skip with a message. -->
  <test_depend>veer_cli</test_depend>
  <test_depend>veer_runtime</test_depend>
  <test_depend>veer_sim</test_depend>
  <test_depend>veer_costmap</test_depend>
  <test_depend>veer_planner</test_depend>
  <test_depend>veer_dwa</test_depend>
  <export>
    <build_type>cmake</build_type>
  </export>
</package>
