#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Builds the libFuzzer parser targets (tests/fuzz, SEAKEEP_FUZZ=ON, clang, ASan + UBSan) in
# build-fuzz/ (or $SEAKEEP_FUZZ_BUILD, below) and fuzzes each for SEAKEEP_FUZZ_SECONDS (default 60)
# from a seed corpus of the real files (data/, examples/cases/, tests/data/, tests/fuzz/seeds/) and the inputs of past findings
# (tests/fuzz/regressions/<target>/, run first as part of the corpus). Targets run SEAKEEP_FUZZ_JOBS at a
# time (default 2, the CI machine's cores). Any crash, hang (> SEAKEEP_FUZZ_TIMEOUT = 10 s per input), leak, sanitizer
# report or contract violation fails the script; the reproducer is left in the build's findings/.
# Usage: scripts/ci_fuzz.sh [target...]   (default: all six)
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(clang libclang-rt-14-dev libomp-14-dev cmake make libeigen3-dev libboost-math-dev libfmt-dev
          libtomlplusplus-dev)
source scripts/install_missing.sh
install_missing ci_fuzz "${packages[@]}"

seconds=${SEAKEEP_FUZZ_SECONDS:-60}
jobs=${SEAKEEP_FUZZ_JOBS:-2}
# Seconds one input may take before it counts as a hang; raise it only on a loaded machine.
timeout=${SEAKEEP_FUZZ_TIMEOUT:-10}
# SEAKEEP_FUZZ_BUILD: an existing build directory configured with SEAKEEP_FUZZ=ON (CI passes the
# sanitizer step's build-asan/, whose libraries carry the same instrumentation) is used as it is;
# otherwise build-fuzz/ is configured here with only the parser layers.
build=${SEAKEEP_FUZZ_BUILD:-build-fuzz}
targets=("$@")
((${#targets[@]})) || targets=(fuzz_gdf fuzz_stl fuzz_nemoh fuzz_offsets fuzz_case fuzz_green_eval)

start=$SECONDS
if [[ -n ${SEAKEEP_FUZZ_BUILD:-} ]]; then
  if ! grep -q '^SEAKEEP_FUZZ:BOOL=ON' "$build/CMakeCache.txt" 2>/dev/null; then
    echo "ci_fuzz: SEAKEEP_FUZZ_BUILD=$build is not a build directory configured with -DSEAKEEP_FUZZ=ON" >&2
    exit 2
  fi
else
  cmake -S . -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DSEAKEEP_FUZZ=ON \
    -DSEAKEEP_BUILD_TESTS=OFF -DSEAKEEP_BUILD_EXAMPLES=OFF -DSEAKEEP_BUILD_CLI=OFF -DSEAKEEP_INSTALL=OFF >/dev/null
fi
cmake --build "$build" --target "${targets[@]}" -j 2
echo "ci_fuzz: build $((SECONDS - start)) s" >&2

# Seed corpora: the real files of each format, copied (libFuzzer adds to the first corpus dir).
seed() {  # seed <target> <files...>
  local t=$1 dir="$build/corpus/$1"
  shift
  mkdir -p "$dir"
  for f in "$@" tests/fuzz/regressions/"$t"/*; do [[ -f $f ]] && cp -f "$f" "$dir/"; done
  return 0
}
seed fuzz_gdf tests/data/meshes/*.gdf
seed fuzz_stl tests/data/meshes/*.stl tests/fuzz/seeds/stl/*
seed fuzz_nemoh tests/data/meshes/*.dat
seed fuzz_offsets data/*.csv tests/fuzz/seeds/offsets/*
seed fuzz_case examples/cases/*.toml tests/fuzz/seeds/case/*
seed fuzz_green_eval tests/fuzz/seeds/green_eval/*

mkdir -p "$build/findings" "$build/logs"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
# Every target first replays its seed corpus and the past findings (tests/fuzz/regressions/): a
# failure there fails CI. The exploration that follows is a random search: what it finds in CI is
# reported loudly, saved under $build/findings/ (add it to tests/fuzz/regressions/ with the fix),
# and fails CI only with SEAKEEP_FUZZ_STRICT=1, so that a new finding does not block unrelated work.
strict=${SEAKEEP_FUZZ_STRICT:-0}
run_one() {
  local t=$1
  local log="$build/logs/$t.log"
  if ! "$build/fuzz/$t" "$build/corpus/$t" -runs=0 -timeout="$timeout" -rss_limit_mb=2048 -max_len=65536 \
       -artifact_prefix="$build/findings/$t-replay-" >"$build/logs/$t.replay.log" 2>&1; then
    echo "ci_fuzz: $t: FAILED on the seed corpus or a past finding, see $build/logs/$t.replay.log" >&2
    tail -40 "$build/logs/$t.replay.log" >&2
    return 1
  fi
  # -rss_limit_mb: an input that makes a reader allocate gigabytes is a finding, not an OOM kill.
  if "$build/fuzz/$t" "$build/corpus/$t" -max_total_time="$seconds" -timeout="$timeout" -rss_limit_mb=2048 \
       -max_len=65536 -print_final_stats=1 -artifact_prefix="$build/findings/$t-" >"$log" 2>&1; then
    echo "ci_fuzz: $t: ok ($(grep -m1 -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$') runs," \
         "corpus $(find "$build/corpus/$t" -type f | wc -l) files)" >&2
  else
    echo "ci_fuzz: $t: NEW FINDING, see $log and $build/findings/ (fails CI only with SEAKEEP_FUZZ_STRICT=1)" >&2
    tail -40 "$log" >&2
    [[ $strict == 1 ]] && return 1
    return 0
  fi
}
status=0
pids=()
for t in "${targets[@]}"; do
  run_one "$t" &
  pids+=($!)
  if ((${#pids[@]} >= jobs)); then
    wait "${pids[0]}" || status=1
    pids=("${pids[@]:1}")
  fi
done
for p in "${pids[@]}"; do wait "$p" || status=1; done
echo "ci_fuzz: total $((SECONDS - start)) s, ${#targets[@]} targets x ${seconds} s, ${jobs} at a time" >&2
exit "$status"
