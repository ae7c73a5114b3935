// SPDX-License-Identifier: Apache-2.0
// The [nonlinear] keys of a case (docs/case-file.md) reach the level-3 model through `seakeep run`:
// a memory length as long as the record gives the direct run byte for byte and one of a single step
// another; so do the far-history coarsening beyond the record and from 1.5 s on, the far history on
// the mean wetted surface beyond the record and from 2 s on, and the carry's
// neighbour count at its default and at 12 (summary.json echoes all three); the dry-point rule
// `continued` gives another run than the paper's φ = 0 where body points were dry (a steep wave,
// kA 0.12, on 8 × 3 panels per side, 16 steps of 0.5 s).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <sys/wait.h>

#include "cli_files.hpp"

namespace fs = std::filesystem;
using seakeep::cli_test::read_text;

namespace {

const std::string source_dir = fs::path(SEAKEEP_DATA_DIR).parent_path().string();

/// The time series of a tiny level-3 run of the fig06 case with `extra` --set options (and its
/// summary.json in `summary` when given).
std::string level3_series(const std::string& name, const std::string& extra, std::string* summary = nullptr) {
  const fs::path dir = seakeep::cli_test::scratch("nonlinear_keys", name);
  const std::string command = "OMP_NUM_THREADS=1 \"" + std::string(SEAKEEP_CLI_EXE) + "\" run \"" + source_dir +
                              "/examples/cases/fig06_wigley_fn020_wl12_ka008.toml\" --quiet --set level=3 "
                              "--set hull.panels_length=8 --set hull.panels_girth=3 --set hull.fk_subdivision=1 "
                              "--set time.duration=8 --set time.ramp=1 --set time.dt=0.5 --set output.transient=1 " +
                              extra + " --out \"" + (dir / "run").string() + "\" 2> \"" + (dir / "stderr.txt").string() + "\"";
  const int status = std::system(command.c_str());
  INFO(seakeep::cli_test::slurp(dir / "stderr.txt"));
  REQUIRE((WIFEXITED(status) && WEXITSTATUS(status) == 0));
  if (summary != nullptr) *summary = read_text(dir / "run" / "summary.json");
  return read_text(dir / "run" / "timeseries.csv");
}

}  // namespace

TEST_CASE("case file [nonlinear]: memory length, far-history coarsening, dry-point rule and pressure terms reach the level-3 run", "[cli][level3][heavy]") {
  const std::string direct = level3_series("direct", "");
  std::string whole, on;
  CHECK(level3_series("whole", "--set nonlinear.memory_length=8", &whole) == direct);
  CHECK(level3_series("one_step", "--set nonlinear.memory_length=0.5") != direct);
  // The far-history coarsening: beyond the record it leaves the run as it is; from 1.5 s (3 steps) on it changes it.
  CHECK(level3_series("far_off", "--set nonlinear.far_history_lag=8 --set nonlinear.far_history_stride=5") == direct);
  CHECK(level3_series("far_on", "--set nonlinear.far_history_lag=1.5", &on) != direct);
  // summary.json says which approximations ran (null: off).
  CHECK(on.find("\"far_history_lag\": 1.5,") != std::string::npos);
  CHECK(on.find("\"far_history_stride\": 3,") != std::string::npos);
  CHECK(on.find("\"memory_length\": null,") != std::string::npos);
  CHECK(whole.find("\"memory_length\": 8,") != std::string::npos);
  CHECK(whole.find("\"far_history_lag\": null,") != std::string::npos);
  CHECK(whole.find("\"carry_neighbours\": 6,") != std::string::npos);
  CHECK(whole.find("\"reference_lag\": null,") != std::string::npos);
  // The far history on the mean wetted surface: beyond the record the run as it is; from 2 s on another.
  std::string referenced;
  CHECK(level3_series("reference_off", "--set nonlinear.reference_lag=8") == direct);
  CHECK(level3_series("reference_on", "--set nonlinear.reference_lag=2", &referenced) != direct);
  CHECK(referenced.find("\"reference_lag\": 2,") != std::string::npos);
  // The carry's neighbour count: the default given explicitly is the default run, another count another.
  std::string wide;
  CHECK(level3_series("carry6", "--set nonlinear.carry_neighbours=6") == direct);
  CHECK(level3_series("carry12", "--set nonlinear.carry_neighbours=12", &wide) != direct);
  CHECK(wide.find("\"carry_neighbours\": 12,") != std::string::npos);
  // The convective term of eq. (20) (on by default) and the quadratic pressure of eq. (15) (off).
  std::string convective_off, quadratic_on;
  CHECK(level3_series("convective_on", "--set nonlinear.convective_term=true") == direct);
  CHECK(level3_series("convective_off", "--set nonlinear.convective_term=false", &convective_off) != direct);
  CHECK(convective_off.find("\"convective_term\": false,") != std::string::npos);
  CHECK(whole.find("\"convective_term\": true,") != std::string::npos);
  CHECK(whole.find("\"quadratic_pressure\": false,") != std::string::npos);
  CHECK(level3_series("quadratic_on", "--set nonlinear.quadratic_pressure=true", &quadratic_on) != direct);
  CHECK(quadratic_on.find("\"quadratic_pressure\": true,") != std::string::npos);
  const std::string steep = level3_series("steep", "--set wave.steepness=0.12");
  CHECK(level3_series("steep_zero", "--set wave.steepness=0.12 --set 'nonlinear.dry_points=\"zero\"'") == steep);
  CHECK(level3_series("steep_continued", "--set wave.steepness=0.12 --set 'nonlinear.dry_points=\"continued\"'") != steep);
}
