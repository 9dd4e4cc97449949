# The localization part of launch-scripts/scenario_amcl.launch.yaml for the Cyclone
# /initialpose test: the simulator (real time, no fake localization, the map of its world) and
# AMCL on that map. AMCL starts from a wrong pose (start_x, start_y, start_yaw), as a robot
# switched on somewhere else would, so that the test can show the pose that a ROS 2 client
# sends on /initialpose (RViz's "2D Pose Estimate") correcting it.
launch:
  - arg: {name: world, description: "World file to simulate."}
  - arg: {name: robot_params, default: "$(dirname)/../../../params/robot_paper.yaml",
          description: "Robot set."}
  - arg: {name: start_x, default: "2.5", description: "AMCL's initial x (m)."}
  - arg: {name: start_y, default: "1.2", description: "AMCL's initial y (m)."}
  - arg: {name: start_yaw, default: "1.2", description: "AMCL's initial heading (rad)."}
  - node_container:
      pkg: veer_runtime
      exec: component_container
      name: localization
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
            - name: set_initial_pose
              value: true
            - name: initial_pose.x
              value: $(var start_x)
            - name: initial_pose.y
              value: $(var start_y)
            - name: initial_pose.yaw
              value: $(var start_yaw)
            # No lost-robot detection (nav2_amcl's behaviour): AMCL stays at the wrong pose
            # until it is told otherwise, instead of finding the robot by itself.
            - name: lost_fit
              value: 0.0
