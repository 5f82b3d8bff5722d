#!/usr/bin/env bash
# Runs every libFuzzer target of the sanitizer build (preset asan) for a bounded time each, from
# its seed corpus and its regressions (dsn~fuzz-targets~1). Usage:
#   tests/fuzz/run.sh [seconds per target, default 60] [build folder, default build/asan]
# New interesting inputs go to <build>/fuzz-corpus/<name>/ (not into the source tree); a crash
# is written to <build>/fuzz-artifacts/ and makes this script fail: copy it into
# tests/fuzz/regressions/<name>/, fix the defect, and the replay test keeps it fixed.
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-60}
build=${2:-build/asan}
shopt -s nullglob
targets=()
for target in "${build}"/tests/fuzz/andi_fuzz_*; do
  # the replay executables of ctest (andi_fuzz_<name>_replay) are in the same folder
  [[ -x "${target}" && "${target}" != *_replay ]] && targets+=("${target}")
done
if [ ${#targets[@]} -eq 0 ]; then
  echo "fuzz: no targets in ${build}/tests/fuzz (cmake --preset asan && cmake --build --preset asan)" >&2
  exit 2
fi
mkdir -p "${build}/fuzz-artifacts"
# The targets run side by side (each is one process; -max_total_time is wall time), so the step
# takes the seconds of one target, not of all; their summaries are printed in the targets' order.
pids=()
for target in "${targets[@]}"; do
  name=${target##*/andi_fuzz_}
  work="${build}/fuzz-corpus/${name}"
  mkdir -p "${work}"
  inputs=("tests/fuzz/corpus/${name}")
  [ -d "tests/fuzz/regressions/${name}" ] && inputs+=("tests/fuzz/regressions/${name}")
  rm -f "${build}/fuzz-artifacts/${name}-"*
  echo "== fuzz ${name}: ${seconds} s"
  "${target}" -max_total_time="${seconds}" -print_final_stats=1 -timeout=10 -rss_limit_mb=2048 \
    -artifact_prefix="${build}/fuzz-artifacts/${name}-" \
    "${work}" "${inputs[@]}" >"${build}/fuzz-${name}.log" 2>&1 &
  pids+=($!)
done
status=0
for i in "${!targets[@]}"; do
  name=${targets[$i]##*/andi_fuzz_}
  log="${build}/fuzz-${name}.log"
  rc=0
  wait "${pids[$i]}" || rc=$?
  echo "== fuzz ${name}:"
  grep -E "^stat::(number_of_executed_units|new_units_added|peak_rss_mb)|DONE|SUMMARY|Test unit written" "${log}" || true
  if [ ${rc} -ne 0 ]; then
    echo "fuzz ${name}: exit ${rc}; log ${log}, inputs in ${build}/fuzz-artifacts/" >&2
    status=1
  fi
done
exit ${status}
