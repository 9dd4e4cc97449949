# The whole stack, live, under the names Nav2's bringup gives its nodes, so that a Nav2 user's
# nav2_simple_commander script drives it unchanged (BasicNavigator with its defaults:
# setInitialPose, waitUntilNav2Active(), goToPose, followWaypoints, goThroughPoses, getPath,
# getPathThroughPoses, spin, backup, cancelTask, clearAllCostmaps, lifecycleStartup/Shutdown;
# docs/ros2.md):
#   bt_navigator       veer_navigator::Navigator: navigate_to_pose, follow_waypoints,
#                      navigate_through_poses
#   planner_server     veer_planner::Planner: compute_path_to_pose, compute_path_through_poses
#   controller_server  veer_dwa::DwaController
#   behavior_server    veer_navigator::BehaviorServer: spin, backup, wait (the paper robot's
#                      turn rate and acceleration; backing up at 0.1 m/s at most)
#   amcl               veer_localization::Amcl on the simulator's map (/map), /initialpose,
#                      /amcl_pose
#   global_costmap, local_costmap  veer_costmap::Costmap, with Nav2's clear_entirely_* services
#   lifecycle_manager_localization  brings up [amcl]
#   lifecycle_manager_navigation    brings up [global_costmap, local_costmap, planner_server,
#                                   controller_server, behavior_server, bt_navigator]
# The managed nodes wait unconfigured (autostart: false) for their lifecycle managers, as
# Nav2's do. The simulator runs in real time on `world` (the paper's case 1 by default) without
# fake localization: AMCL localizes once the script sets the initial pose.
#   veer launch launch-scripts/nav2_compat.launch.yaml [world:=WORLD.yaml]
# The parameters of the robot come from params/robot_paper.yaml by node name: that file holds
# planner_server, controller_server and bt_navigator as aliases of its planner, dwa_controller
# and navigator sections. Below are only what this stack adds: Table 1's case 1 weights for
# the controller, the behaviour server's limits (Veer has it only here), and the settings every
# managed node shares, anchored once (&sim_time, &managed) and aliased.
launch:
  - arg: {name: world, default: "$(dirname)/../../shared/data/scenarios/paper_case1.yaml",
          description: "The world file."}
  - arg: {name: robot_params, default: "$(dirname)/../params/robot_paper.yaml",
          description: "Robot set (the simulator, costmaps and AMCL by node name)."}
  - node_container:
      pkg: veer_runtime
      exec: component_container
      name: nav2_compat
      namespace: ""
      composable_node:
        - pkg: veer_sim
          plugin: veer_sim::Simulator
          name: simulator
          param:
            - from: $(var robot_params)
            - {name: world_file, value: $(var world)}
            - {name: fake_localization, value: false}
            - {name: publish_map, value: true}
        - pkg: veer_localization
          plugin: veer_localization::Amcl
          name: amcl
          param:
            - from: $(var robot_params)
            - &sim_time {name: use_sim_time, value: true}
            - &managed {name: autostart, value: false}
        - pkg: veer_costmap
          plugin: veer_costmap::Costmap
          name: global_costmap
          param:
            - from: $(var robot_params)
            - *sim_time
            - *managed
        - pkg: veer_costmap
          plugin: veer_costmap::Costmap
          name: local_costmap
          param:
            - from: $(var robot_params)
            - *sim_time
            - *managed
        - pkg: veer_planner
          plugin: veer_planner::Planner
          name: planner_server
          param:
            - from: $(var robot_params)
            - *sim_time
            - *managed
            - &use_navigator {name: use_navigator, value: true}
        - pkg: veer_dwa
          plugin: veer_dwa::DwaController
          name: controller_server
          param:
            - from: $(var robot_params)
            - *sim_time
            - *managed
            - *use_navigator
            - {name: alpha, value: 0.85}
            - {name: beta, value: 0.15}
            - {name: gamma, value: 0.1}
        - pkg: veer_navigator
          plugin: veer_navigator::Navigator
          name: bt_navigator
          param:
            - from: $(var robot_params)
            - *sim_time
            - *managed
        - pkg: veer_navigator
          plugin: veer_navigator::BehaviorServer
          name: behavior_server
          param:
            - *sim_time
            - *managed
            - {name: local_frame, value: odom}
            - {name: robot_base_frame, value: base_link}
            - {name: max_rotational_vel, value: 1.0}
            - {name: rotational_acc_lim, value: 1.0}
            - {name: max_back_up_speed, value: 0.1}
        - pkg: veer_runtime
          plugin: veer_lifecycle::LifecycleManager
          name: lifecycle_manager_localization
          param:
            - {name: node_names, value: [amcl]}
            - &startup {name: autostart, value: true}
        - pkg: veer_runtime
          plugin: veer_lifecycle::LifecycleManager
          name: lifecycle_manager_navigation
          param:
            - {name: node_names,
               value: [global_costmap, local_costmap, planner_server, controller_server,
                       behavior_server, bt_navigator]}
            - *startup
