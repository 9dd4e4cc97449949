# controller.launch.yaml with a bug on order: the DWA controller reads its scans through a
# fault injector in its own process, whose scan callback throws from 8 s after its first scan
# (mode throw). Under VEER_ON_EXCEPTION=exit the process ends with status 70 at the first
# throw, as a supervisor wants it; the base brakes on its cmd_vel timeout.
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
        - pkg: veer_fault_injection
          plugin: veer_fault_injection::FaultInjector
          name: fault_injector
          param:
            - name: use_sim_time
              value: true
            - name: relay
              value: [scan]
            - name: faults.topic
              value: [scan]
            - name: faults.mode
              value: [throw]
            - name: faults.start_s
              value: [8.0]
            - name: faults.duration_s
              value: [600.0]
          remap:
            - {from: scan_in, to: /scan}
            - {from: scan, to: /controller/scan}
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
          remap:
            - {from: scan, to: /controller/scan}
