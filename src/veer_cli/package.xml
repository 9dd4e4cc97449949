<?xml version="1.0"?>
<package format="3">
  <name>veer_cli</name>
  <version>0.1.0</version>
  <description>The veer command: launch, run, topic, node, param, scenario, bench, bag.</description>
  <maintainer email="dev@veer.invalid">Veer developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <depend>veer_runtime</depend>
  <depend>veer_interfaces</depend>
  <depend>veer_sim</depend>
  <depend>veer_localization</depend>
  <build_depend>nlohmann-json3-dev</build_depend>
  <!-- Debian: libzstd-dev and zlib1g-dev for veer bag; libwebsocketpp-dev and libasio-dev for
       veer bench bridge's WebSocket clients. -->
  <build_depend>libzstd-dev</build_depend>
  <build_depend>libwebsocketpp-dev</build_depend>
  <build_depend>libasio-dev</build_depend>
  <export>
    <build_type>cmake</build_type>
  </export>
</package>
