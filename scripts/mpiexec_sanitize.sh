#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# mpiexec for the instrumented build (scripts/ci_sanitize.sh configures it as MPIEXEC_EXECUTABLE, which
# the mpirun test of `seakeep sweep` launches). Open MPI and its components are built without frame
# pointers, so LeakSanitizer's fast unwinder stops at their first frame ("<unknown module>") and the
# suppressions of scripts/lsan_openmpi.supp, which match Open MPI's modules, cannot apply: the ranks
# unwind fully on malloc instead (slower, and only for these processes).
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}fast_unwind_on_malloc=0"
exec mpiexec "$@"
