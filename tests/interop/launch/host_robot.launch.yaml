# The robot's host of the several-hosts test: the simulator (the robot, its laser and odometry,
# the map of its world) with the local costmap and the DWA controller, which reads the local
# costmap in-process and so must share its process. The planning host is host_planning.
# Both mirror launch-scripts/scenario_nav.launch.yaml, split in two.
launch:
  - arg: {name: world, description: "World file to simulate."}
  - arg: {name: robot_params, default: "$(dirname)/../../../params/robot_paper.yaml",
          description: "Robot set."}
  - arg: {name: weights, default: "$(dirname)/../../../params/paper_case1.yaml",
          description: "The DWA's alpha, beta, gamma."}
  - node_container:
      pkg: veer_runtime
      exec: component_container
      name: robot_host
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
