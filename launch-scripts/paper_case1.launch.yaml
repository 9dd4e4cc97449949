# The paper's case 1, live: the simulator on its world and the whole stack in real time, with
# Table 1's weights for case 1. Watch it in RViz or drive it from ROS 2; the run starts when a
# goal arrives on /goal_pose, e.g. (the world's goal):
#   veer topic pub /goal_pose geometry_msgs/msg/PoseStamped \
#     "{header: {frame_id: map}, pose: {position: {x: 9.0, y: 3.0}, orientation: {w: 1.0}}}" --once
# The world comes from the shared data beside the repository; pass world:=... for another.
# The Foxglove bridge serves the live view on http://127.0.0.1:8765/ (bridge_port:=...;
# docs/viewing.md).
launch:
  - arg: {name: world, default: "$(dirname)/../../shared/data/scenarios/paper_case1.yaml",
          description: "The world file."}
  - arg: {name: bridge_address, default: "127.0.0.1", description: "Address of the bridge."}
  - arg: {name: bridge_port, default: "8765",
          description: "Port of the bridge's WebSocket and page (0: any free port)."}
  - include:
      file: $(dirname)/scenario_nav.launch.yaml
      arg:
        - {name: world, value: $(var world)}
        - {name: robot_params, value: $(dirname)/../params/robot_paper.yaml}
        - {name: weights, value: $(dirname)/../params/paper_case1.yaml}
  - include:
      file: $(dirname)/bridge.launch.yaml
      arg:
        - {name: bridge_address, value: $(var bridge_address)}
        - {name: bridge_port, value: $(var bridge_port)}
        - {name: use_sim_time, value: "true"}
