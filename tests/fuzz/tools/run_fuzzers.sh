#!/usr/bin/env bash
# Runs libFuzzer harnesses of a VEER_FUZZ=ON build for a fixed time each, a few at a time, each
# from a copy of its committed seed corpus, and prints one line per harness: executions, the
# final coverage (cov = edges, ft = features), the corpus size, peak RSS and the outcome
# (docs/fuzzing.md, "Runs and findings").
#
#   tests/fuzz/tools/run_fuzzers.sh FUZZ_BUILD_DIR WORK_DIR [HARNESS...]
#
# VEER_FUZZ_SECONDS (default 600) per harness, VEER_FUZZ_JOBS (default 2) at a time. Logs,
# grown corpora and crash/timeout/oom inputs go to WORK_DIR/<harness>/. Run it under nice.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
corpus_root="$here/../corpus"
build="${1:?usage: run_fuzzers.sh FUZZ_BUILD_DIR WORK_DIR [HARNESS...]}"
work="${2:?usage: run_fuzzers.sh FUZZ_BUILD_DIR WORK_DIR [HARNESS...]}"
shift 2
seconds="${VEER_FUZZ_SECONDS:-600}"
jobs="${VEER_FUZZ_JOBS:-2}"
harnesses=("$@")
if [ ${#harnesses[@]} -eq 0 ]; then
  harnesses=(fuzz_cdr fuzz_cdr_typed fuzz_world fuzz_params fuzz_launch fuzz_carmen fuzz_map
             fuzz_movingai fuzz_costmap_handlers fuzz_dwa_handlers fuzz_amcl_handlers
             fuzz_navigator_handlers)
fi

corpus_of() {
  case "$1" in
    fuzz_*_handlers) local s="${1#fuzz_}"; echo "${s%_handlers}" ;;
    *) echo "${1#fuzz_}" ;;
  esac
}

run_one() {
  local h="$1" dir="$work/$1"
  rm -rf "$dir"
  mkdir -p "$dir/corpus" "$dir/tmp"
  cp "$corpus_root/$(corpus_of "$h")"/* "$dir/corpus/"
  # The harnesses write scratch files to TMPDIR (fuzz_common.hpp).
  local start
  start=$(date +%s)
  (cd "$dir" && TMPDIR="$dir/tmp" "$build/$h" -max_total_time="$seconds" -timeout=10 \
     -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1 -artifact_prefix="$dir/" \
     "$dir/corpus" > "$dir/log" 2>&1)
  echo $? > "$dir/rc"
  echo $(( $(date +%s) - start )) > "$dir/seconds"
}

summary() {
  local h="$1" dir="$work/$1" rc execs done cov ft corp rss outcome
  rc=$(cat "$dir/rc" 2>/dev/null || echo "?")
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$dir/log" | awk '{print $2}')
  rss=$(grep -o 'stat::peak_rss_mb: *[0-9]*' "$dir/log" | awk '{print $2}')
  done=$(grep -E '^#[0-9]+' "$dir/log" | tail -n 1)
  cov=$(echo "$done" | grep -o 'cov: [0-9]*' | awk '{print $2}')
  ft=$(echo "$done" | grep -o 'ft: [0-9]*' | awk '{print $2}')
  corp=$(echo "$done" | grep -o 'corp: [0-9]*' | awk '{print $2}')
  if [ "$rc" = 0 ]; then
    outcome="no finding"
  else
    outcome="rc $rc: $(grep -m1 -E '==ERROR|ERROR: libFuzzer|runtime error|SUMMARY' "$dir/log")"
  fi
  local faults
  faults=$(grep -c 'callback fault' "$dir/log")
  printf '%s\t%ss\texecs %s\tcov %s\tft %s\tcorpus %s\trss %s MB\tcallback faults %s\t%s\n' \
    "$h" "$(cat "$dir/seconds" 2>/dev/null || echo "?")" "${execs:-?}" "${cov:-?}" "${ft:-?}" "${corp:-?}" "${rss:-?}" "$faults" \
    "$outcome"
}

mkdir -p "$work"
running=0
for h in "${harnesses[@]}"; do
  if [ ! -x "$build/$h" ]; then
    echo "$h: not built in $build" >&2
    continue
  fi
  run_one "$h" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then
    wait -n
    running=$((running - 1))
  fi
done
wait
for h in "${harnesses[@]}"; do
  [ -f "$work/$h/rc" ] && summary "$h"
done
