#!/usr/bin/env bash
# Installs the Debian packages Veer needs (when any is missing) and builds the workspace with
# colcon. Sourced by scripts/demo.sh and scripts/test.sh; safe to run on its own.
set -euo pipefail

VEER_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

# colcon's extensions are named one by one: the install skips recommends, and colcon without
# them lacks the options the scripts use (console_cohesion+, --parallel-workers, --base-paths)
# and, without colcon-ros, reads no package.xml, so a test does not get the PATH and prefix
# of the packages it depends on (`veer` not found).
VEER_PACKAGES=(
  build-essential cmake git python3 python3-lark
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  libeigen3-dev liboctomap-dev libompl-dev libceres-dev
  libboost-filesystem-dev libboost-serialization-dev libboost-system-dev
  colcon python3-colcon-cmake python3-colcon-test-result python3-colcon-metadata
  python3-colcon-library-path python3-colcon-bash
  python3-colcon-output python3-colcon-parallel-executor python3-colcon-package-selection
  python3-colcon-recursive-crawl python3-colcon-ros python3-colcon-defaults
  python3-colcon-package-information python3-colcon-pkg-config python3-colcon-python-setup-py
  libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev zlib1g-dev
  cyclonedds-dev cyclonedds-tools iproute2 openssl
  clang libclang-rt-14-dev
  python3-matplotlib python3-rosidl
  libwebsocketpp-dev libasio-dev nodejs chromium libzstd-dev
)
# npm comes with Debian's own package; a Node.js that bundles npm (and conflicts with that
# package) is taken as it is.
if ! command -v npm >/dev/null 2>&1; then VEER_PACKAGES+=(npm); fi

veer_install_packages() {
  local missing=()
  for p in "${VEER_PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  if [ ${#missing[@]} -eq 0 ]; then
    return 0
  fi
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  echo "veer: installing Debian packages: ${missing[*]}"
  $sudo apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${missing[@]}"
}

# Where colcon looks for packages: the workspace, and the interop tests (tests/ is a package
# itself, so colcon would not look below it).
VEER_BASE_PATHS=(. tests/interop tests/fuzz tests/fault_injection)

veer_build() {
  cd "$VEER_ROOT"
  # Debian's python (with rosidl and colcon) must come first, whatever else is on PATH.
  export PATH="/usr/bin:$PATH"
  colcon build --base-paths "${VEER_BASE_PATHS[@]}" --parallel-workers "${VEER_BUILD_JOBS:-2}" \
    --event-handlers console_cohesion+ --cmake-args -DCMAKE_BUILD_TYPE=RelWithDebInfo
}

veer_source() {
  set +u
  # shellcheck disable=SC1091
  source "$VEER_ROOT/install/setup.bash"
  set -u
}

if [ "${BASH_SOURCE[0]}" = "$0" ]; then
  veer_install_packages
  veer_build
fi
