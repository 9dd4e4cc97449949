<?xml version="1.0"?>
<package format="3">
  <name>veer_runtime</name>
  <version>0.1.0</version>
  <description>Veer component runtime: components, container, DDS node API, QoS, names, parameters, clock, timers, tf, logging.</description>
  <maintainer email="dev@veer.invalid">Veer developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <depend>veer_interfaces</depend>
  <export>
    <build_type>cmake</build_type>
  </export>
</package>
