# The whole stack on a simulated world with AMCL for the pose: the simulator publishes its map of
# the static obstacles (a known map, as a map server would give it) but no map -> odom; AMCL
# localizes on that map from the scan and odometry and publishes map -> odom; the global and
# local costmaps, the global planner, the DWA controller and the navigator as in
# scenario_nav.launch.yaml. `veer scenario run` starts AMCL at the world's start pose
# (set_initial_pose, initial_pose.x/y/yaw); under `veer launch`, send /initialpose (RViz's
# "2D Pose Estimate") or set them with -p.
#   veer scenario run WORLD.yaml --stack launch-scripts/scenario_amcl.launch.yaml
#   veer scenario run WORLD.yaml --stack launch-scripts/scenario_amcl.launch.yaml --kidnap 8,5,1.5,0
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
              value: true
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
