#!/usr/bin/env bash
# Runs every test: installs what is missing, builds, runs colcon test, prints the results and
# exits non-zero on any failure.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
veer_install_packages
veer_build
cd "$VEER_ROOT"
export PATH="/usr/bin:$PATH"
set +e
colcon test --base-paths "${VEER_BASE_PATHS[@]}" --parallel-workers 1 --event-handlers console_cohesion+ \
  --ctest-args --output-on-failure -j2
test_rc=$?
set -e
summary=$(colcon test-result --all 2>&1 | tail -n 1)
colcon test-result --verbose || true
echo "$summary"
# "Summary: N tests, E errors, F failures, S skipped"
read -r total errors failures skipped < <(echo "$summary" |
  sed -E 's/.*Summary: ([0-9]+) tests, ([0-9]+) errors, ([0-9]+) failures, ([0-9]+) skipped.*/\1 \2 \3 \4/')
if ! [[ "$total" =~ ^[0-9]+$ ]]; then
  echo "veer: could not read the test summary"
  exit 1
fi
failed=$((errors + failures))
passed=$((total - failed - skipped))
echo "veer: ${passed} passed, ${failed} failed, ${skipped} skipped"
if [ "$test_rc" -ne 0 ] || [ "$failed" -ne 0 ] || [ "$total" -eq 0 ]; then
  exit 1
fi
