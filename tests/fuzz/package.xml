<?xml version="1.0"?>
<package format="3">
  <name>veer_fuzz_tests</name>
  <version>0.1.0</version>
  <description>libFuzzer harnesses for every parser and message handler that reads outside input (CDR of every interface type, world, parameter and launch files, CARMEN logs, MovingAI maps, the map_server YAML/PGM loader, the costmap, DWA, AMCL and navigator handlers, the Foxglove bridge's protocol layer), with seed corpora. The normal build links each harness with a small driver and runs it once over its seed corpus; -DVEER_FUZZ=ON with clang++ builds the real fuzzers (see docs/fuzzing.md).</description>
  <maintainer email="dev@veer.invalid">Veer developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <!-- Debian: clang and libclang-rt-14-dev for the VEER_FUZZ=ON build only. -->
  <build_depend>veer_interfaces</build_depend>
  <build_depend>veer_runtime</build_depend>
  <build_depend>veer_core</build_depend>
  <build_depend>veer_sim</build_depend>
  <build_depend>veer_localization</build_depend>
  <build_depend>veer_planner</build_depend>
  <build_depend>veer_costmap</build_depend>
  <build_depend>veer_dwa</build_depend>
  <build_depend>veer_navigator</build_depend>
  <build_depend>veer_bridge</build_depend>
  <export>
    <build_type>cmake</build_type>
  </export>
</package>
