# The whole stack on a simulated world with AMCL on a map that SLAM saved: a run of
# scenario_slam.launch.yaml writes its map (map.pgm, map.yaml) and map_params.yaml (this
# stack's map_server: yaml_filename set to that map.yaml) into its output folder; a later run
# of this stack localizes on that map. The simulator publishes no map and no map -> odom;
# veer_localization::MapServer publishes the saved map, AMCL localizes on it from the world's
# start pose (the runner sets set_initial_pose, initial_pose.x/y/yaw) and publishes
# map -> odom; the costmaps, planner, DWA and navigator as in scenario_nav.launch.yaml.
# Without a yaml_filename for map_server the stack stops with that error.
#   veer scenario run WORLD.yaml --params params/robot_paper.yaml \
#     --stack launch-scripts/scenario_slam.launch.yaml --out runs/slam_W
#   veer scenario run WORLD.yaml --params params/robot_paper.yaml runs/slam_W/map_params.yaml \
#     --stack launch-scripts/scenario_amcl_slam_map.launch.yaml --out runs/amcl_slam_map_W
launch:
  - arg: {name: world, description: "World file to simulate (world-format.md)."}
  - arg: {name: robot_params, default: "$(dirname)/../params/robot_paper.yaml",
          description: "Robot set for `veer launch` (the runner passes its own)."}
  - arg: {name: weights, default: "$(dirname)/../params/paper_case1.yaml",
          description: "The DWA's alpha, beta, gamma (the runner's --params come after it)."}
  - node_container:
      pkg: veer_runtime
      exec: component_container
      name: scenario
      namespace: ""
      composable_node:
        - pkg: veer_sim
          plugin: veer_sim::Simulator
          name: simulator
          param:
            - from: $(var robot_params)
            - name: world_file
              value: $(var world)
            - name: fake_localization
              value: false
            - name: publish_map
              value: false
        - pkg: veer_localization
          plugin: veer_localization::MapServer
          name: map_server
          param:
            - from: $(var robot_params)
        - pkg: veer_localization
          plugin: veer_localization::Amcl
          name: amcl
          param:
            - from: $(var robot_params)
            - name: use_sim_time
              value: true
        - pkg: veer_costmap
          plugin: veer_costmap::Costmap
          name: global_costmap
          param:
            - from: $(var robot_params)
            - name: use_sim_time
              value: true
        - pkg: veer_costmap
          plugin: veer_costmap::Costmap
          name: local_costmap
          param:
            - from: $(var robot_params)
            - name: use_sim_time
              value: true
        - pkg: veer_planner
          plugin: veer_planner::Planner
          name: planner
          param:
            - from: $(var robot_params)
            - name: use_sim_time
              value: true
            - name: use_navigator
              value: true
        - pkg: veer_dwa
          plugin: veer_dwa::DwaController
          name: dwa_controller
          param:
            - from: $(var robot_params)
            - from: $(var weights)
            - name: use_sim_time
              value: true
            - name: use_navigator
              value: true
        - pkg: veer_navigator
          plugin: veer_navigator::Navigator
          name: navigator
          param:
            - from: $(var robot_params)
            - name: use_sim_time
              value: true
