// SPDX-License-Identifier: Apache-2.0
#pragma once
// `seakeep sweep SWEEP.toml [--out DIR] [--jobs N] [--resume]`: a case matrix (docs/sweep.md) expanded
// into cases, each a full `seakeep run` into DIR/cases/<id>/, locally in N worker processes or across
// machines with MPI (`mpirun -n K seakeep sweep ...`, rank 0 handing out one case at a time), merged
// into DIR/sweep.csv in case order.
#include <iosfwd>
#include <string>
#include <vector>

namespace seakeep::cli {

/// One case key set to one value by a sweep file.
struct SweepSetting {
  std::string key;    ///< dotted case key (io::case_keys()), e.g. "wave.heading_deg"
  std::string toml;   ///< the value as a TOML literal, what `--set key=value` takes (e.g. "180.0", "\"ittc\"")
  std::string label;  ///< the value in a case id: short and safe in a file name (e.g. "180")
  std::string text;   ///< the value in sweep.csv (strings without quotes)
  long line = 0;      ///< line of the sweep file that gives it
};

/// One case of a sweep: the base case with the sweep's common settings and these.
struct SweepCase {
  std::string id;                     ///< stable, readable, unique: built from the varied values
  std::vector<SweepSetting> settings; ///< the varied values of this case, in column order
  std::string origin;                 ///< where it comes from, for messages ("[matrix] line 7", "[[case]] 2 line 20")
  long line = 0;
};

/// A sweep file, read and expanded.
struct Sweep {
  std::string source;                 ///< the sweep file (as given)
  std::string base;                   ///< the base case file, relative to the sweep file's folder, as a path from here
  std::string title;
  std::vector<SweepSetting> common;   ///< [set]: applied to every case
  std::vector<std::string> columns;   ///< the varied keys, in order of first appearance (sweep.csv columns)
  std::vector<SweepCase> cases;       ///< in case order: each matrix's product (last key fastest), then the [[case]] tables
};

/// Reads and expands a sweep from TOML text; `source` names it in messages and locates the base case
/// file (relative to its folder). Checks every key against io::case_keys() and the shape of every
/// value; throws seakeep::InputError naming the file, the line, the key and what would be valid.
Sweep parse_sweep(const std::string& text, const std::string& source);

/// The same from a file.
Sweep read_sweep(const std::string& path);

/// Reads every case of the sweep as `seakeep run` would (io::parse_case on the base file with the
/// case's overrides) so that a case the case-file parser refuses stops the sweep before anything runs;
/// throws seakeep::InputError naming the sweep file, the case id and its line, and the parser's message.
void check_sweep_cases(const Sweep& sweep);

/// The `--set key=value` overrides of a case: the common ones, then the case's own.
std::vector<std::string> case_overrides(const Sweep& sweep, const SweepCase& c);

/// The exact command line that re-runs one case alone (shell-quoted where needed).
std::string rerun_command(const Sweep& sweep, const SweepCase& c, const std::string& out_dir);

/// Options of `seakeep sweep`.
struct SweepArgs {
  std::string file;
  std::string out = "sweep";
  int jobs = 0;            ///< local worker processes; 0: one per hardware thread
  int threads = 1;         ///< OMP_NUM_THREADS of every case (fixed, so results do not depend on jobs or ranks)
  bool resume = false;     ///< skip cases whose summary.json was written by the same command
  bool in_process = false; ///< run the cases one after another in this process (a plain loop, no workers)
  bool quiet = false;      ///< no line per finished case
  /// The memory this machine gives the sweep, as `seakeep run --memory-limit` takes it ("": 90 % of
  /// MemAvailable when the sweep starts). The cases running at once share it: each gets its part
  /// (the budget over --jobs, or over the MPI ranks on this machine) as its own --memory-limit.
  std::string memory_limit;
};

/// Runs the sweep (under mpirun with several ranks: across the ranks) and writes OUT/sweep.csv;
/// returns 0 when every case finished, 5 when some failed (they are listed with their commands).
int run_sweep(const SweepArgs& args, std::ostream& log);

/// The header of sweep.csv for a sweep (the varied keys, then the result columns of docs/sweep.md).
std::vector<std::string> sweep_csv_columns(const Sweep& sweep);

}  // namespace seakeep::cli
