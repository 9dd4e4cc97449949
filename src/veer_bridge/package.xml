<?xml version="1.0"?>
<package format="3">
  <name>veer_bridge</name>
  <version>0.1.0</version>
  <description>The Foxglove WebSocket bridge (protocol v1, as foxglove_bridge serves ROS 2): the protocol layer, the WebSocket and HTTP server over websocketpp and asio, and the veer_bridge::FoxgloveBridge component; its Node.js tests.</description>
  <maintainer email="dev@veer.invalid">Veer developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <depend>veer_interfaces</depend>
  <depend>veer_runtime</depend>
  <!-- Debian: libwebsocketpp-dev, libasio-dev, nlohmann-json3-dev; nodejs and npm for the tests. -->
  <build_depend>libwebsocketpp-dev</build_depend>
  <build_depend>libasio-dev</build_depend>
  <build_depend>nlohmann-json3-dev</build_depend>
  <test_depend>gtest</test_depend>
  <test_depend>veer_cli</test_depend>
  <test_depend>veer_sim</test_depend>
  <test_depend>veer_costmap</test_depend>
  <test_depend>veer_planner</test_depend>
  <test_depend>veer_dwa</test_depend>
  <test_depend>veer_navigator</test_depend>
  <export>
    <build_type>cmake</build_type>
  </export>
</package>
