# The simulator, the local costmap and the DWA controller in one container: the paper's
# system without SLAM (the simulator's fake localization gives map -> odom). The DWA heads for
# the goal on /goal_pose directly until a global plan arrives on /plan.
#   veer scenario run WORLD.yaml --stack launch-scripts/scenario_dwa.launch.yaml \
#     --params params/robot_paper.yaml params/paper_case1.yaml
#   veer launch launch-scripts/scenario_dwa.launch.yaml world:=WORLD.yaml   # real time
launch:
  - arg: {name: world, description: "World file to simulate (world-format.md)."}
  - arg: {name: robot_params, default: "$(dirname)/../params/robot_paper.yaml",
          description: "Robot set for `veer launch` (the runner passes its own)."}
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
              value: true
        - pkg: veer_costmap
          plugin: veer_costmap::Costmap
          name: local_costmap
          param:
            - from: $(var robot_params)
            - name: use_sim_time
              value: true
        - pkg: veer_dwa
          plugin: veer_dwa::DwaController
          name: dwa_controller
          param:
            - from: $(var robot_params)
            - name: use_sim_time
              value: true
