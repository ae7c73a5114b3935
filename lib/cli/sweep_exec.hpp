// SPDX-License-Identifier: Apache-2.0
#pragma once
// Internals of `seakeep sweep` shared by the local scheduler (sweep.cpp) and the MPI one
// (sweep_mpi.cpp): one case as a child `seakeep run` process, the output folder, the merged table.
#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

#include <sys/types.h>

#include "sweep.hpp"

namespace seakeep::cli::sweep_detail {

/// How a case ended (the status column of sweep.csv).
enum class CaseStatus : int {
  ok = 0,       ///< summary.json written
  error = 1,    ///< the run refused or failed with a seakeep::Error (`seakeep run` exit status 2)
  stopped = 2,  ///< the watchdog stopped it (DivergenceError, exit status 4)
  failed = 3,   ///< anything else: an internal error, a crash, a signal
};

const char* status_name(CaseStatus s);

/// A sweep ready to run: the expanded cases, where they go, and how each is started.
struct Plan {
  Sweep sweep;
  SweepArgs args;
  std::string executable;           ///< the seakeep executable every case runs
  std::vector<std::size_t> pending; ///< indices of the cases to run, in case order
  std::size_t skipped = 0;          ///< finished cases skipped by --resume
  std::size_t case_memory = 0;      ///< the --memory-limit of every case [B]: this machine's budget over its workers
  std::string case_memory_source;   ///< how case_memory came about, for the log
};

/// Reads and checks the sweep of `args` (every rank does, identically).
Plan read_plan(const SweepArgs& args);

/// Creates (or, with --resume, checks) the output folder and fills plan.pending; only one process does.
void prepare_output(Plan& plan, std::ostream& log);

/// DIR/cases/<id>.
std::string case_dir(const Plan& plan, std::size_t index);

/// Prepares the case's folder and starts `seakeep run` for it as a child process; returns its pid.
pid_t start_case(const Plan& plan, std::size_t index);

/// Records how the child of `start_case` ended (`wait_status` from waitpid): error.txt on failure.
CaseStatus finish_case(const Plan& plan, std::size_t index, int wait_status);

/// start_case and wait for it (the MPI workers); returns the status.
CaseStatus run_one(const Plan& plan, std::size_t index);

/// A line for the log about a finished case.
void report_case(const Plan& plan, std::size_t index, CaseStatus status, double seconds, std::size_t done,
                 std::size_t total, const std::string& where, std::ostream& log);

/// Runs the pending cases here, --jobs child processes at a time (or, --in-process, one after
/// another in this process); returns false when interrupted (SIGINT / SIGTERM).
bool run_local(const Plan& plan, std::ostream& log);

/// Writes DIR/sweep.csv from the case folders (case order) and prints the outcome; returns the
/// exit status of the sweep (0, or 5 when a case failed).
int merge_and_report(const Plan& plan, double seconds, std::ostream& log);

/// Signals: SIGINT / SIGTERM set a flag that the schedulers check (they stop their children).
void install_signal_handlers();
bool interrupted();

/// Sends SIGTERM to a child and reaps it.
void stop_child(pid_t pid);

#if SEAKEEP_HAVE_MPI
/// The sweep across the ranks of MPI_COMM_WORLD (sweep_mpi.cpp).
int run_sweep_mpi(const SweepArgs& args, std::ostream& log);
#endif

}  // namespace seakeep::cli::sweep_detail
