# scenario_nav.launch.yaml (the whole stack on fake localization) with the fault injector
# between the simulator and everyone else: the simulator's scan, odom and /tf are remapped to
# scan_in, odom_in and /tf_in, and veer_fault_injection::FaultInjector relays them (or drops
# or corrupts them, on its schedule) to scan, odom and /tf. A second injector,
# costmap_fault_injector, stands between /scan and the local costmap alone (its scan_topic is
# /local_costmap/scan), so that the costmap's input can fail while the controller's does not.
# The StatusRecorder writes the controller's stop reasons and the navigator's states. The
# schedules (none by default: both injectors pass everything) and the recorder's file come
# from a parameter file given to the runner:
#   veer scenario run WORLD.yaml --stack tests/fault_injection/launch/scenario_nav_faults.launch.yaml \
#     --params params/robot_paper.yaml FAULTS.yaml
# with FAULTS.yaml, for example:
#   fault_injector:
#     ros__parameters:
#       absolute_times: true
#       faults: {topic: [scan], mode: [drop], start_s: [3.0], duration_s: [1.0]}
#   status_recorder:
#     ros__parameters:
#       output_file: status.jsonl   # relative to the working directory
launch:
  - arg: {name: world, description: "World file to simulate (world-format.md)."}
  - arg: {name: robot_params, default: "$(dirname)/../../../params/robot_paper.yaml",
          description: "Robot set for `veer launch` (the runner passes its own)."}
  - arg: {name: weights, default: "$(dirname)/../../../params/paper_case1.yaml",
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
          remap:
            - {from: scan, to: scan_in}
            - {from: odom, to: odom_in}
            - {from: /tf, to: /tf_in}
        - pkg: veer_fault_injection
          plugin: veer_fault_injection::FaultInjector
          name: fault_injector
          param:
            - name: use_sim_time
              value: true
        - pkg: veer_fault_injection
          plugin: veer_fault_injection::FaultInjector
          name: costmap_fault_injector
          param:
            - name: use_sim_time
              value: true
            - name: relay
              value: [scan]
          remap:
            - {from: scan_in, to: /scan}
            - {from: scan, to: /local_costmap/scan}
        - pkg: veer_fault_injection
          plugin: veer_fault_injection::StatusRecorder
          name: status_recorder
          param:
            - name: use_sim_time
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
            - name: scan_topic
              value: /local_costmap/scan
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
