# The fault tests' first process: the simulator (the base, with its cmd_vel timeout, the
# laser, odometry, tf and the static map), the global costmap, the planner (which reads the
# global costmap in-process) and the navigator, which holds the goal. The controller runs in
# its own process (controller.launch.yaml) so that it can be killed and restarted alone; so
# does AMCL, with fake_localization:=false (amcl.launch.yaml).
launch:
  - arg: {name: world, description: "World file to simulate."}
  - arg: {name: robot_params, default: "$(dirname)/../../../params/robot_paper.yaml",
          description: "Robot set."}
  - arg: {name: fake_localization, default: "true",
          description: "The simulator publishes map -> odom; false when AMCL does (amcl.launch.yaml)."}
  - node_container:
      pkg: veer_runtime
      exec: component_container
      name: base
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
              value: $(var fake_localization)
            - name: publish_map
              value: true
        - pkg: veer_costmap
          plugin: veer_costmap::Costmap
          name: global_costmap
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
        - pkg: veer_navigator
          plugin: veer_navigator::Navigator
          name: navigator
          param:
            - from: $(var robot_params)
            - name: use_sim_time
              value: true
