# The simulator and the simple go-to-goal controller in one container: the stack that
# `veer scenario run` drives by default until the navigation stack exists, and a way to watch
# a world live:
#   veer launch launch-scripts/scenario_go_to_goal.launch.yaml world:=WORLD.yaml \
#     robot_params:=params/robot_paper.yaml
# (then send a goal on /goal_pose). The runner passes `world` and adds the robot set of the
# world's robot.profile to every component's parameter files; it also sets world_file,
# lockstep and seed on the simulator.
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
        - pkg: veer_sim
          plugin: veer_sim::GoToGoal
          name: go_to_goal
          param:
            - from: $(var robot_params)
            - name: use_sim_time
              value: true
