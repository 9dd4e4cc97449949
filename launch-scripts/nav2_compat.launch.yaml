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
# The parameters of the robot come from params/robot_paper.yaml by node name; the nodes whose
# Nav2 names differ from Veer's (and the behaviour server, which Veer has only here) take theirs
# below (the paper robot's, and Table 1's
# case 1 weights for the controller): yaml-cpp's aliases reach only within one file, and a
# parameter file's sections go by node name, so they are inline; the settings every managed
# node shares are anchored once (&sim_time, &managed) and aliased.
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
            - *sim_time
            - *managed
            - &use_navigator {name: use_navigator, value: true}
            - {name: planner, value: hybrid}
            - {name: time_budget_s, value: 2.0}
            - {name: cost_weight, value: 2.0}
            - {name: allow_unknown, value: true}
            - {name: allow_goal_tolerance, value: true}
            - {name: goal_tolerance, value: 0.5}
            - {name: footprint_padding, value: 0.03}
            - {name: replan_frequency, value: 1.0}
            - {name: replan_lookahead, value: 3.0}
        - pkg: veer_dwa
          plugin: veer_dwa::DwaController
          name: controller_server
          param:
            - *sim_time
            - *managed
            - *use_navigator
            - {name: controller_frequency, value: 20.0}
            - {name: max_v, value: 0.6}
            - {name: min_v, value: 0.0}
            - {name: max_w, value: 1.0}
            - {name: acc_v, value: 0.3}
            - {name: dec_v, value: 0.3}
            - {name: acc_w, value: 1.0}
            - {name: v_samples, value: 21}
            - {name: w_samples, value: 41}
            - {name: sim_time, value: 2.0}
            - {name: sim_dt, value: 0.05}
            - {name: dist_cap, value: 3.0}
            - {name: lookahead, value: 1.5}
            - {name: reaction_time, value: 0.3}
            - {name: xy_goal_tolerance, value: 0.2}
            - {name: input_timeout_s, value: 0.5}
            - {name: alpha, value: 0.85}
            - {name: beta, value: 0.15}
            - {name: gamma, value: 0.1}
        - pkg: veer_navigator
          plugin: veer_navigator::Navigator
          name: bt_navigator
          param:
            - *sim_time
            - *managed
            - {name: global_frame, value: map}
            - {name: robot_base_frame, value: base_link}
            - {name: xy_goal_tolerance, value: 0.25}
            - {name: yaw_goal_tolerance, value: 0.25}
            - {name: progress_radius, value: 0.5}
            - {name: progress_time, value: 10.0}
            - {name: controller_patience, value: 3.0}
            - {name: input_fault_timeout, value: 30.0}
            - {name: recoveries, value: [clear_local_costmap, rotate, back_up, replan]}
            - {name: rotate_angle, value: 1.57}
            - {name: rotate_speed, value: 0.5}
            - {name: back_up_distance, value: 0.3}
            - {name: back_up_speed, value: 0.1}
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
