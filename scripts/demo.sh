#!/usr/bin/env bash
# The main job: installs what is missing, builds, then launches the demo.
# Until the simulator and stack exist it is the talker/listener demo: two components in two
# processes talking over Fast DDS (watch it from ROS 2 with `ros2 topic echo /chatter`).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
veer_install_packages
veer_build
veer_source
exec veer launch "$VEER_ROOT/launch-scripts/demo.launch.yaml" "$@"
