#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The test suite under AddressSanitizer + UndefinedBehaviorSanitizer: the CMakePresets.json
# `sanitize` configuration (clang++, RelWithDebInfo at -O1 -g1, -fsanitize=address,undefined) built in
# its own directory, build-asan/. Any sanitizer report fails its test: UBSan halts on the first error
# (it only warns by default), ASan aborts, LeakSanitizer checks every process at exit.
#
# In CI (the default) every layer and the command line are built instrumented and every Catch2 test
# case runs except the hidden ones and those tagged [heavy] (SEAKEEP_TEST_SPEC="~[heavy]~[.]": the
# cases of geometry, bem, forces, motion, cli and validation that take over 1.5 s each in release, 4-22
# times that instrumented; the lighter cases run the same code paths on smaller meshes and shorter
# records). The libraries are unity builds (the preset; one translation unit each). Left out of CI: the
# [heavy] cases, the example smoke tests, the packaging tests (a fresh CMake build of the project)
# and the Python script tests. The same build directory also holds the libFuzzer targets
# (SEAKEEP_FUZZ=ON adds coverage instrumentation), so that scripts/ci_fuzz.sh can reuse its libraries
# (SEAKEEP_FUZZ_BUILD=build-asan) instead of compiling them a second time.
# SEAKEEP_SANITIZE_ALL=1 registers every test case and builds the examples too (a longer, off-CI check);
# SEAKEEP_SANITIZE_HEAVY=1 registers only the [heavy] cases, the ones CI leaves out (docs/robustness.md
# has the cost of both). Extra arguments go to ctest.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake clang libclang-rt-14-dev libomp-14-dev libeigen3-dev libboost-math-dev
          libfmt-dev catch2 libcli11-dev libtomlplusplus-dev libbenchmark-dev)
source scripts/install_missing.sh
install_missing ci_sanitize "${packages[@]}"

build=build-asan
start=$SECONDS
# A build directory configured with another compiler (g++ before 2026-12-14) cannot switch: start afresh.
if [[ -f $build/CMakeCache.txt ]] && ! grep -q '^CMAKE_CXX_COMPILER:[A-Z]*=.*clang++' "$build/CMakeCache.txt"; then
  rm -rf "$build"
fi
if [[ ${SEAKEEP_SANITIZE_ALL:-0} == 1 ]]; then
  options=(-DSEAKEEP_TEST_SPEC= -DSEAKEEP_BUILD_EXAMPLES=ON)
  selection=()
elif [[ ${SEAKEEP_SANITIZE_HEAVY:-0} == 1 ]]; then
  # The complement of CI's selection among the Catch2 cases: only the [heavy] ones.
  options=("-DSEAKEEP_TEST_SPEC=[heavy]~[.]" -DSEAKEEP_BUILD_EXAMPLES=OFF)
  selection=(-LE '^(package|scripts|docs|architecture)$')
else
  options=("-DSEAKEEP_TEST_SPEC=~[heavy]~[.]" -DSEAKEEP_BUILD_EXAMPLES=OFF)
  selection=(-LE '^(package|scripts)$')
fi
# The mpirun test of `seakeep sweep` launches its ranks through scripts/mpiexec_sanitize.sh (full
# unwinding on malloc, so that scripts/lsan_openmpi.supp can match Open MPI's own leaks).
cmake --preset sanitize -B "$build" -DSEAKEEP_FUZZ=ON "-DMPIEXEC_EXECUTABLE=$PWD/scripts/mpiexec_sanitize.sh" \
  "${options[@]}" >/dev/null
cmake --build "$build" -j 2
echo "ci_sanitize: build $((SECONDS - start)) s" >&2

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
# Open MPI's allocations that it keeps until exit (the file says which); nothing of seakeep's.
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/scripts/lsan_openmpi.supp}
# The packaging tests (SEAKEEP_SANITIZE_ALL=1) build examples/consumer with a fresh CMake;
# CXX and CXXFLAGS make that build use the same compiler and sanitizers, so it links against the
# instrumented libraries.
export CXX=clang++
export CXXFLAGS="-fsanitize=address,undefined -fno-omit-frame-pointer"
suite=$SECONDS
ctest --test-dir "$build" -j 2 --output-on-failure --timeout 1800 "${selection[@]}" "$@"
echo "ci_sanitize: suite $((SECONDS - suite)) s, total $((SECONDS - start)) s" >&2
