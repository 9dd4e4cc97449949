# The fault tests' second process: the DWA controller with the local costmap it reads
# in-process. It takes its goal from navigation/status, so a restarted one resumes by itself.
launch:
  - arg: {name: robot_params, default: "$(dirname)/../../../params/robot_paper.yaml",
          description: "Robot set."}
  - arg: {name: weights, default: "$(dirname)/../../../params/paper_case1.yaml",
          description: "The DWA's alpha, beta, gamma."}
  - node_container:
      pkg: veer_runtime
      exec: component_container
      name: controller
      namespace: ""
      composable_node:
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
            - from: $(var weights)
            - name: use_sim_time
              value: true
            - name: use_navigator
              value: true
