# The planning host of the several-hosts test: the global costmap, the planner (which reads the
# global costmap in-process) and the navigator. Everything it knows of the robot comes over
# the network from host_robot.
launch:
  - arg: {name: robot_params, default: "$(dirname)/../../../params/robot_paper.yaml",
          description: "Robot set."}
  - node_container:
      pkg: veer_runtime
      exec: component_container
      name: planning_host
      namespace: ""
      composable_node:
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
