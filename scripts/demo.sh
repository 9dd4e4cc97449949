#!/usr/bin/env bash
# The main job: installs what is missing, builds, then runs the paper's case 2 (the box coming
# head-on) with the whole stack (simulator, costmaps, planner, DWA, navigator) in real time,
# with the Foxglove bridge serving the live view and a recording of every topic, and prints the
# outcome, the report and the recording at the end. Ctrl-C stops every process it started.
#
#   ./scripts/demo.sh                   # paper case 2, live: open the URL it prints
#   ./scripts/demo.sh --world FILE      # another world (world-format.md)
#   ./scripts/demo.sh --headless        # lockstep, no view: the report only
# Options for scripts and tests: --out DIR (default runs/demo_<world>), --port N (8765),
# --no-build (run what is installed). The talker/listener demo is
# `veer launch launch-scripts/demo.launch.yaml`.
set -euo pipefail

usage() {
  sed -n '2,12p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
}

world=""
headless=0
out=""
port=8765
build=1
while [ $# -gt 0 ]; do
  case "$1" in
    --world) [ $# -ge 2 ] || { echo "demo.sh: --world needs a file" >&2; exit 2; }; world="$2"; shift 2 ;;
    --world=*) world="${1#--world=}"; shift ;;
    --out) [ $# -ge 2 ] || { echo "demo.sh: --out needs a folder" >&2; exit 2; }; out="$2"; shift 2 ;;
    --port) [ $# -ge 2 ] || { echo "demo.sh: --port needs a number" >&2; exit 2; }; port="$2"; shift 2 ;;
    --headless) headless=1; shift ;;
    --no-build) build=0; shift ;;
    -h|--help) usage; exit 0 ;;
    *) echo "demo.sh: unknown argument '$1'" >&2; usage >&2; exit 2 ;;
  esac
done
case "$port" in
  ''|*[!0-9]*) echo "demo.sh: --port '$port' is not a port number" >&2; exit 2 ;;
esac
if [ "$port" -lt 1 ] || [ "$port" -gt 65535 ]; then
  echo "demo.sh: --port $port is out of range (1 to 65535)" >&2
  exit 2
fi

source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
if [ -z "$world" ]; then world="$VEER_ROOT/../shared/data/scenarios/paper_case2.yaml"; fi
if [ ! -f "$world" ]; then
  echo "demo.sh: world file '$world' not found" >&2
  exit 2
fi
world="$(cd "$(dirname "$world")" && pwd)/$(basename "$world")"
if [ "$build" -eq 1 ]; then
  veer_install_packages
  veer_build
fi
veer_source
name="$(basename "$world" .yaml)"
out="${out:-$VEER_ROOT/runs/demo_$name}"
mkdir -p "$out"
out="$(cd "$out" && pwd)"
params=(--params "$VEER_ROOT/params/robot_paper.yaml" "$VEER_ROOT/params/paper_case2.yaml")

# The outcome and the report of the finished run, from its result.json.
print_result() {
  local result="$out/result.json"
  if [ ! -f "$result" ]; then
    echo "demo.sh: the run wrote no $result" >&2
    return 1
  fi
  /usr/bin/python3 - "$result" <<'EOF'
import json, os, sys
r = json.load(open(sys.argv[1]))
out = os.path.dirname(sys.argv[1])
report = os.path.join(out, "report.png")
print("Outcome: %s (%s)" % (r.get("outcome"), r.get("reason", "")))
print("Report: %s" % (report if os.path.exists(report) else sys.argv[1]))
EOF
}

if [ "$headless" -eq 1 ]; then
  rc=0
  veer scenario run "$world" "${params[@]}" --out "$out" || rc=$?
  print_result
  exit "$rc"
fi

# Live: the bridge and the run, each in a session of its own, so that a stop reaches every
# process they started.
groups=()
stop_all() {
  local g i alive
  for g in "${groups[@]}"; do kill -INT -- "-$g" 2>/dev/null || true; done
  for i in $(seq 15); do
    alive=0
    for g in "${groups[@]}"; do
      if kill -0 -- "-$g" 2>/dev/null; then alive=1; fi
    done
    [ "$alive" -eq 0 ] && return 0
    sleep 0.1
  done
  for g in "${groups[@]}"; do kill -KILL -- "-$g" 2>/dev/null || true; done
}
trap 'trap - INT TERM; stop_all; echo "demo.sh: stopped"; exit 130' INT TERM

setsid veer launch "$VEER_ROOT/launch-scripts/bridge.launch.yaml" "bridge_port:=$port" \
  use_sim_time:=true >"$out/bridge.log" 2>&1 &
bridge=$!
groups+=("$bridge")
# Wait for the bridge's port (30 s at most).
for i in $(seq 300); do
  if (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; then break; fi
  if ! kill -0 "$bridge" 2>/dev/null; then
    echo "demo.sh: the bridge did not start:" >&2
    cat "$out/bridge.log" >&2
    exit 1
  fi
  sleep 0.1
done
echo "Live view: http://127.0.0.1:$port/ (Foxglove or Lichtblick: ws://127.0.0.1:$port)"

# The recording of the run (every topic), in rosbag2's MCAP layout.
rm -rf "$out/bag"
setsid veer bag record -o "$out/bag" -a >"$out/bag.log" 2>&1 &
groups+=("$!")

setsid veer scenario run "$world" "${params[@]}" --realtime --dds --out "$out" &
run=$!
groups+=("$run")
rc=0
wait "$run" || rc=$?
stop_all
trap - INT TERM
print_result
echo "Recording: $out/bag (veer bag info $out/bag)"
exit "$rc"
