# The stack alone, for a real robot that brings its own /scan, /odom and tf (odom -> base_link,
# base_link -> laser): a map server on a map_server map, AMCL for map -> odom, the global and
# local costmaps, the global planner, the DWA controller and the navigator, in one container.
#   veer launch launch-scripts/robot.launch.yaml map:=MAP.yaml
#   veer nav goto 2.0 1.0          # or a 2D Goal Pose from RViz, or /initialpose first
# For a map made on the spot, run veer_slam::Slam in place of the map server and AMCL, then
# `veer map save NAME`. The Foxglove bridge serves the live view on http://127.0.0.1:8765/
# (bridge_address:=0.0.0.0 to watch from another machine; docs/viewing.md).
launch:
  - arg: {name: map, description: "map_server YAML of the map (veer map save writes one)."}
  - arg: {name: robot_params, default: "$(dirname)/../params/robot_paper.yaml",
          description: "The robot's parameters (costmaps, planner, controller, navigator)."}
  - arg: {name: weights, default: "$(dirname)/../params/paper_case1.yaml",
          description: "The DWA's alpha, beta, gamma."}
  - arg: {name: bridge_address, default: "127.0.0.1", description: "Address of the bridge."}
  - arg: {name: bridge_port, default: "8765",
          description: "Port of the bridge's WebSocket and page (0: any free port)."}
  - node_container:
      pkg: veer_runtime
      exec: component_container
      name: robot
      namespace: ""
      composable_node:
        - pkg: veer_localization
          plugin: veer_localization::MapServer
          name: map_server
          param:
            - name: yaml_filename
              value: $(var map)
        - pkg: veer_localization
          plugin: veer_localization::Amcl
          name: amcl
        - pkg: veer_costmap
          plugin: veer_costmap::Costmap
          name: global_costmap
          param:
            - from: $(var robot_params)
        - pkg: veer_costmap
          plugin: veer_costmap::Costmap
          name: local_costmap
          param:
            - from: $(var robot_params)
        - pkg: veer_planner
          plugin: veer_planner::Planner
          name: planner
          param:
            - from: $(var robot_params)
            - name: use_navigator
              value: true
        - pkg: veer_dwa
          plugin: veer_dwa::DwaController
          name: dwa_controller
          param:
            - from: $(var robot_params)
            - from: $(var weights)
            - name: use_navigator
              value: true
        - pkg: veer_navigator
          plugin: veer_navigator::Navigator
          name: navigator
          param:
            - from: $(var robot_params)
  - include:
      file: $(dirname)/bridge.launch.yaml
      arg:
        - {name: bridge_address, value: $(var bridge_address)}
        - {name: bridge_port, value: $(var bridge_port)}
