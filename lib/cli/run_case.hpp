// SPDX-License-Identifier: Apache-2.0
#pragma once
// `seakeep run CASE.toml [--set key=value ...] [--out DIR] [--vtk-every N] [--checkpoint-every N]
// [--resume] [--stop-after N] [--memory-limit SIZE] [--single-storage] [--quiet]`: one simulation from
// a case file.
#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

namespace seakeep::geometry {
struct PanelMesh;
}  // namespace seakeep::geometry

namespace seakeep::cli {

struct RunArgs {
  std::string case_file;
  std::vector<std::string> overrides;  ///< key=value
  std::string out = "out";
  bool progress = true;  ///< the progress bar (drawn only when stderr is a terminal)
  bool quiet = false;    ///< no bar and no opening line: only the final summary line on the log
  /// Every N steps (and at t = 0) write the wetted hull and the incident-wave patch as VTK XML
  /// PolyData files under OUT/vtk/, listed in the ParaView collection OUT/run.pvd; 0: none.
  int vtk_every = 0;
  /// Every N steps write the restartable state of the run to OUT/checkpoint.skc (atomically);
  /// 0: none (Ctrl-C still writes one). Levels 1–2.
  int checkpoint_every = 0;
  /// Continue the run from OUT/checkpoint.skc (same case file and --set values): OUT/timeseries.csv
  /// is cut back to the checkpoint's step and continued; the result is that of the uninterrupted run.
  bool resume = false;
  /// Stop after step N (counted from t = 0) as Ctrl-C does: checkpoint, time series so far,
  /// exit_interrupted (a batch job inside a time limit; tests); 0: run to the end.
  int stop_after = 0;
  /// Catch SIGINT (Ctrl-C) and SIGTERM while stepping: a final checkpoint, the time series so far, and
  /// run_case returns exit_interrupted or exit_terminated (set by `seakeep run`; off for in-process sweeps).
  bool catch_interrupt = false;
  /// Memory budget of the run, e.g. "8G", "512M", "1.5GiB" or bytes; empty: 90 % of MemAvailable in
  /// /proc/meminfo (4 GiB where that cannot be read). A run that would not fit is refused up front.
  std::string memory_limit;
  /// Keep the memory coefficients in single precision (half the memory; memory sums to ~1e-6).
  bool single_storage = false;
};

/// The exit status of a run stopped by Ctrl-C (SIGINT) after writing its checkpoint: 128 + SIGINT,
/// the shell's status for a command ended by that signal.
constexpr int exit_interrupted = 130;
/// The exit status of a run stopped by SIGTERM (a batch scheduler's time limit, `kill`) after writing
/// its checkpoint, as at Ctrl-C: 128 + SIGTERM.
constexpr int exit_terminated = 143;

/// The checkpoint file of a run in OUT.
std::string checkpoint_path(const std::string& out);

/// The budget `seakeep run` uses [bytes] and where it came from (for the message of a refused run):
/// --memory-limit parsed (ParameterError naming the value when malformed), else 90 % of MemAvailable.
struct MemoryBudget {
  std::size_t bytes = 0;
  std::string source;
};
MemoryBudget memory_budget(const std::string& memory_limit);

/// Levels 3–4: the memory of the run estimated before it starts (issue 8). The part that grows with
/// the run is the history of past wetted surfaces bem::BodyNonlinearSolver keeps, one
/// bem::PastSurface per accepted step (t = 0 and every step): per panel its collocation point (3
/// doubles), strength, density, 4 corners (12), near-pair distance and radius (19 doubles), per
/// waterline segment at forward speed a point and a strength (4); with it, per step, the samples the
/// simulation keeps (motion::TimeSample), the force model's mesh record and memory force, and the
/// driver's 16 time-series columns. The current mesh's Rankine system (P, A, D_x and the LU of A, N × N
/// each) is counted twice: the next step's is assembled while it lives.
struct Level3Memory {
  long panels = 0;              ///< panels per step (the mean wetted mesh's: the re-panelised meshes keep its counts)
  long waterline_segments = 0;  ///< waterline segments per step at forward speed (0 at zero speed)
  int surfaces = 0;             ///< past surfaces the run stores: steps + 1
  bool reference = false;       ///< the reference far history's coefficients are counted
  long reference_rows = 0;      ///< their rows a lag: panels, or one of each mirror pair (level3_memory)
  std::size_t per_step = 0;     ///< bytes one accepted step adds [B] (with the reference far history: its lag's coefficients too)
  std::size_t history = 0;      ///< surfaces × per_step [B]
  std::size_t matrices = 0;     ///< the Rankine systems [B]
  [[nodiscard]] std::size_t total() const noexcept { return history + matrices; }
};
/// reference: the far history on the mean surface (nonlinear.reference_lag) is on; its coefficients,
/// 4 × rows × points doubles a lag, are counted for every step (an upper bound: lags up to T_ref
/// keep none). reference_rows: the points of the mean surface they are kept for, all its panels, or
/// one of each mirror pair where it is symmetric in y = 0 and the kernel table is used
/// (bem::BodyNonlinearOptions::mirror_symmetry; level3_reference_rows); < 0 (default): `panels`.
Level3Memory level3_memory(long panels, long waterline_segments, int steps, bool reference = false,
                           long reference_rows = -1);

/// The rows level 3 keeps of the reference far history's coefficients on the mean wetted mesh `mean`
/// for a run of `steps` steps with the default force-model options: its panels, or one of each mirror
/// pair in y = 0 where the mesh has the symmetry and the memory sums use the kernel table
/// (forces::uses_kernel_table), as bem::BodyNonlinearSolver keeps them.
long level3_reference_rows(const geometry::PanelMesh& mean, int steps);

/// Refuses (seakeep::ResourceError, exit status 9) a level-3/4 run whose level3_memory() exceeds the
/// budget, before the first step, with the numbers: panels, steps, bytes, the budget and its source,
/// and what would fit (the steps and duration at this mesh, the panels for this run length).
void check_level3_memory(const Level3Memory& memory, const MemoryBudget& budget, double dt, const std::string& source);

/// The columns of OUT/timeseries.csv, in order (docs/outputs.md).
const std::vector<std::string>& timeseries_columns();

/// The version `seakeep --version` prints and summary.json records.
const char* seakeep_version();

/// Runs the case; writes OUT/timeseries.csv as it goes (and the VTK collection when asked) and
/// OUT/summary.json at the end; returns the exit status. Errors (bad case, bad value) are thrown as seakeep::Error.
int run_case(const RunArgs& args, std::ostream& log);

}  // namespace seakeep::cli
