# The fault tests' localization process: AMCL alone (scenario_amcl.launch.yaml's, split out so
# that it can be killed and restarted), with base.launch.yaml fake_localization:=false and
# controller.launch.yaml. It starts from the pose given as arguments (a restarted AMCL is told
# where the robot is, as an operator does with RViz's "2D Pose Estimate").
launch:
  - arg: {name: robot_params, default: "$(dirname)/../../../params/robot_paper.yaml",
          description: "Robot set."}
  - arg: {name: x, default: "1.0", description: "Initial x in the map (m)."}
  - arg: {name: y, default: "2.0", description: "Initial y in the map (m)."}
  - arg: {name: yaw, default: "0.0", description: "Initial heading in the map (rad)."}
  - node_container:
      pkg: veer_runtime
      exec: component_container
      name: localization
      namespace: ""
      composable_node:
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
              value: $(var x)
            - name: initial_pose.y
              value: $(var y)
            - name: initial_pose.yaw
              value: $(var yaw)
