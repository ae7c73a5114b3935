#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The test suite under AddressSanitizer + UndefinedBehaviorSanitizer: the CMakePresets.json
# `sanitize` configuration (RelWithDebInfo, -fsanitize=address,undefined, g++) built in its own
# directory, build-asan/. Any sanitizer report fails its test: UBSan halts on the first error
# (it only warns by default), ASan aborts, LeakSanitizer checks every process at exit.
#
# In CI (the default) it runs the labels whose tests are fast under the sanitizers: core, geometry,
# validation, waves, green, io, post, cli (which runs `seakeep run` end to end, so the bem, forces
# and motion code runs instrumented too) and architecture. The bem, forces and motion unit tests,
# the examples and the packaging tests are left out: under ASan + UBSan the time-domain tests
# run about 20 times slower than in release (measured, docs/robustness.md), which would put CI over
# its 30 minutes. SEAKEEP_SANITIZE_ALL=1 builds and runs everything (a longer, off-CI check).
# Extra arguments go to ctest.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake libeigen3-dev libboost-math-dev libfmt-dev catch2 libcli11-dev
          libtomlplusplus-dev libbenchmark-dev)
source scripts/install_missing.sh
install_missing ci_sanitize "${packages[@]}"

build=build-asan
start=$SECONDS
cmake --preset sanitize -B "$build" >/dev/null
labels=(core geometry validation waves green io post cli architecture)
if [[ ${SEAKEEP_SANITIZE_ALL:-0} == 1 ]]; then
  cmake --build "$build" -j 2
  selection=()
else
  targets=(seakeep_cli)
  for l in "${labels[@]}"; do
    if [[ -d tests/$l && $l != architecture ]]; then targets+=("test_$l"); fi
  done
  cmake --build "$build" -j 2 --target "${targets[@]}"
  # The validation label's time-domain RAO comparison (about 24 s of CPU in release, so some 8 min
  # instrumented) runs the same bem/forces/motion code as the cli runs: left to the release suite.
  selection=(-L "^($(IFS='|'; echo "${labels[*]}"))\$" -E "level-1 time-domain heave and pitch RAOs")
fi
echo "ci_sanitize: build $((SECONDS - start)) s" >&2

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
# The packaging tests (SEAKEEP_SANITIZE_ALL=1) build examples/consumer with a fresh CMake;
# CXXFLAGS makes that build use the same sanitizers, so it links against the instrumented libraries.
export CXXFLAGS="-fsanitize=address,undefined -fno-omit-frame-pointer"
suite=$SECONDS
ctest --test-dir "$build" -j 2 --output-on-failure --timeout 1800 "${selection[@]}" "$@"
echo "ci_sanitize: suite $((SECONDS - suite)) s, total $((SECONDS - start)) s" >&2
