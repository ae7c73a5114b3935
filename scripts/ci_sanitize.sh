#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The test suite under AddressSanitizer + UndefinedBehaviorSanitizer: the CMakePresets.json
# `sanitize` configuration (RelWithDebInfo at -O1 -g1, -fsanitize=address,undefined, g++) built in its own
# directory, build-asan/. Any sanitizer report fails its test: UBSan halts on the first error
# (it only warns by default), ASan aborts, LeakSanitizer checks every process at exit.
#
# In CI (the default) it builds and runs the layers every parser and kernel lives in: core, geometry,
# waves, green, io, post and architecture. Left out of CI: validation, cli, bem, forces, motion, the
# examples and the packaging tests. Under ASan + UBSan the time-domain tests run about 20 times slower
# than in release (measured, docs/robustness.md), and building the solver layers and the command line
# instrumented took over 20 minutes on the 2-core CI machine (measured 2026-12-13, with the cli and
# validation labels in), which put CI past its 30 minutes. SEAKEEP_SANITIZE_ALL=1 builds and runs
# everything (a longer, off-CI check; the cli label alone ran clean, docs/robustness.md).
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
labels=(core geometry waves green io post architecture)
if [[ ${SEAKEEP_SANITIZE_ALL:-0} == 1 ]]; then
  cmake --build "$build" -j 2
  selection=()
else
  targets=()
  for l in "${labels[@]}"; do
    if [[ -d tests/$l && $l != architecture ]]; then targets+=("test_$l"); fi
  done
  cmake --build "$build" -j 2 --target "${targets[@]}"
  selection=(-L "^($(IFS='|'; echo "${labels[*]}"))\$")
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
