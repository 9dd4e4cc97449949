# The whole stack on a simulated world with SLAM: the simulator publishes neither a map nor
# map -> odom; veer_slam::Slam builds /map from the scans and publishes map -> odom, and the
# global costmap's static layer takes that map as it grows (unknown space is free to the
# planner, allow_unknown). The rest as in scenario_nav.launch.yaml. `veer scenario run` puts the
# robot at the world's start in SLAM's map frame (set_initial_pose, initial_pose.x/y/yaw), so
# that the world's goal and the ground truth share its frame.
#   veer scenario run WORLD.yaml --stack launch-scripts/scenario_slam.launch.yaml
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
        - pkg: veer_slam
          plugin: veer_slam::Slam
          name: slam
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
            # Until SLAM's first map comes (a second in), a 40 m square round the origin, so
            # that the world's goal is inside it when the runner sends it at time zero.
            - name: width
              value: 40.0
            - name: height
              value: 40.0
            - name: origin_x
              value: -20.0
            - name: origin_y
              value: -20.0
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
