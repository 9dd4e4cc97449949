#!/usr/bin/env bash
# Builds the whole workspace with gcc's AddressSanitizer and UndefinedBehaviorSanitizer into
# build-asan/ and install-asan/ (build/ and install/ are not touched) and runs every test there
# (docs/sanitizers.md). Any sanitizer report fails the run: UBSan aborts at the first report
# (-fno-sanitize-recover=undefined, halt_on_error=1), ASan at its first error, and because a
# report in a child process of a system test (a `veer launch` the test stops) does not always
# reach the test's verdict, every report is also written to log-asan/reports-<time>/ and the script
# fails if any is there.
#
#   scripts/sanitize.sh            build, then test
#   scripts/sanitize.sh build      build only
#   scripts/sanitize.sh test       test only (after a build)
#   VEER_SANITIZE_PACKAGES='veer_runtime veer_costmap' scripts/sanitize.sh test
#                                  the tests of some packages only
#   VEER_SANITIZE_CTEST_ARGS='-R cdr' scripts/sanitize.sh test    a subset of the tests
#
# Long (more than an hour on 2 cores): run it under `nice -n 10`.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
cd "$VEER_ROOT"
export PATH="/usr/bin:$PATH"
what="${1:-all}"

BUILD_BASE=build-asan
INSTALL_BASE=install-asan
LOG_BASE=log-asan
REPORTS="$VEER_ROOT/$LOG_BASE/reports-$(date +%Y%m%d-%H%M%S)"  # one directory a test run
SAN="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"

if [ "$what" = all ] || [ "$what" = build ]; then
  veer_install_packages
  colcon --log-base "$LOG_BASE" build --base-paths "${VEER_BASE_PATHS[@]}" \
    --build-base "$BUILD_BASE" --install-base "$INSTALL_BASE" \
    --parallel-workers "${VEER_BUILD_JOBS:-1}" --event-handlers console_cohesion+ \
    --cmake-args -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      "-DCMAKE_C_FLAGS=$SAN" "-DCMAKE_CXX_FLAGS=$SAN" \
      "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined" \
      "-DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=address,undefined" \
      "-DCMAKE_MODULE_LINKER_FLAGS=-fsanitize=address,undefined"
fi

if [ "$what" = all ] || [ "$what" = test ]; then
  mkdir -p "$REPORTS"
  # colcon writes setup.bash when the whole build is done; before that (the tests of the
  # packages built so far) colcon test sets up each package's dependencies by itself.
  if [ -f "$VEER_ROOT/$INSTALL_BASE/setup.bash" ]; then
    set +u
    # shellcheck disable=SC1091
    source "$VEER_ROOT/$INSTALL_BASE/setup.bash"
    set -u
  fi
  # halt_on_error: the first report ends the process with a failure status. Leaks are checked
  # at exit (detect_leaks=1), with the suppressions of scripts/lsan.supp (each one explained
  # there). log_path: every report is also a file in $REPORTS (<name>.<pid>).
  # new_delete_type_mismatch=0: Debian's Fast DDS 2.9 deletes the statistics part of every
  # RTPSReader and RTPSWriter through a type 8 bytes smaller than the one it allocated
  # (StatisticsReaderImpl / StatisticsWriterImpl, inside libfastrtps.so.2.9), so every test that
  # deletes a DDS endpoint would abort on it (docs/sanitizers.md). ASan has no per-library
  # suppression for this check; VEER_SANITIZE_STRICT=1 keeps it on.
  # fast_unwind_on_malloc=0: the slow unwinder records an allocation's whole stack, also through
  # libraries built without frame pointers (libfastrtps, libcrypto, libompl), where the fast one
  # stops; scripts/lsan.supp's PKIDH::begin_handshake_reply entry needs it (docs/sanitizers.md
  # has what it costs).
  local_mismatch=0
  if [ "${VEER_SANITIZE_STRICT:-0}" = 1 ]; then local_mismatch=1; fi
  export ASAN_OPTIONS="halt_on_error=1:abort_on_error=0:exitcode=86:detect_leaks=1:new_delete_type_mismatch=$local_mismatch:check_initialization_order=1:fast_unwind_on_malloc=0:log_path=$REPORTS/asan"
  export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:exitcode=87:log_path=$REPORTS/ubsan"
  export LSAN_OPTIONS="suppressions=$VEER_ROOT/scripts/lsan.supp:print_suppressions=0"
  select=()
  if [ -n "${VEER_SANITIZE_PACKAGES:-}" ]; then
    # shellcheck disable=SC2206
    select=(--packages-select ${VEER_SANITIZE_PACKAGES})
  fi
  set +e
  # shellcheck disable=SC2086
  colcon --log-base "$LOG_BASE" test --base-paths "${VEER_BASE_PATHS[@]}" "${select[@]}" \
    --build-base "$BUILD_BASE" --install-base "$INSTALL_BASE" \
    --test-result-base "$BUILD_BASE" --parallel-workers 1 \
    --event-handlers console_cohesion+ --ctest-args --output-on-failure -j1 \
    ${VEER_SANITIZE_CTEST_ARGS:-}
  test_rc=$?
  set -e
  colcon test-result --test-result-base "$BUILD_BASE" --verbose || true
  summary=$(colcon test-result --test-result-base "$BUILD_BASE" --all 2>&1 | tail -n 1)
  echo "$summary"
  reports=$(find "$REPORTS" -type f | sort)
  if [ -n "$reports" ]; then
    echo "veer: sanitizer reports:"
    for r in $reports; do
      echo "== $r"
      head -n 40 "$r"
    done
    exit 1
  fi
  if [ "$test_rc" -ne 0 ] || ! echo "$summary" | grep -q " 0 errors, 0 failures"; then
    echo "veer: tests failed under the sanitizers (no sanitizer report file)"
    exit 1
  fi
  echo "veer: every test passed under ASan and UBSan, no sanitizer report"
fi
