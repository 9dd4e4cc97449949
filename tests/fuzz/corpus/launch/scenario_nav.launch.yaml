# The whole stack on a simulated world: the simulator (with its map of the static obstacles, as
# a map server would give it, and fake localization), the global and local costmaps, the
# global planner, the DWA controller and the navigator that runs them (goal checks,
# progress, recoveries), in one container. The default stack of
# `veer scenario run`; to watch it live:
#   veer launch launch-scripts/scenario_nav.launch.yaml world:=WORLD.yaml \
#     robot_params:=params/robot_paper.yaml weights:=params/paper_case1.yaml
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
              value: true
            - name: publish_map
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
