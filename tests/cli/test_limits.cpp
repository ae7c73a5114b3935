// SPDX-License-Identifier: Apache-2.0
// Limits (issue 8): the memory a run needs (the convolution history, the influence matrices and the
// memory sum) is computed before it starts and checked against a budget (--memory-limit, else 90 %
// of MemAvailable); a run over it is refused with the numbers and what would fit (exit status 9); at
// levels 3-4 the history of past wetted surfaces likewise.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <seakeep/bem/convolution_history.hpp>
#include <seakeep/core/watchdog.hpp>
#include <seakeep/forces/body_nonlinear_force_model.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/geometry/panelise.hpp>

#include "cli_files.hpp"
#include "run_case.hpp"

namespace fs = std::filesystem;
using seakeep::cli_test::run_cli;
using seakeep::cli_test::slurp;
using namespace seakeep;

namespace {

fs::path scratch(const std::string& name) { return seakeep::cli_test::scratch("limits", name); }

/// The main job's case (examples/cases), run by cli_test::run_cli.
const std::string fig06 = "fig06_wigley_fn020_wl12_ka008.toml";

}  // namespace

TEST_CASE("limits: the history refuses a run over its budget and names the record that fits", "[cli][limits]") {
  const bem::BemPanels panels = bem::prepare_panels(geometry::panelise_wetted(geometry::WigleyHull(), {16, 4}));
  bem::HistoryOptions opt;
  opt.dt = 0.1;
  opt.steps = 400;
  opt.speed = 6.0;  // three matrices a step
  const bem::ConvolutionHistory unlimited(panels, opt);
  const std::size_t ns = static_cast<std::size_t>(panels.source_count());
  CHECK(unlimited.bytes_required() == 3 * ns * ns * sizeof(double) * 400);
  CHECK(unlimited.bytes_solver() > 4 * ns * ns * sizeof(double));  // the matrices and their LU at least
  opt.memory_budget_bytes = unlimited.bytes_required() / 2;
  std::string message;
  try {
    bem::ConvolutionHistory refused(panels, opt);
    FAIL("a history over its budget was accepted");
  } catch (const ResourceError& e) {
    message = e.what();
  }
  INFO(message);
  CHECK(message.find("over the budget") != std::string::npos);
  CHECK(message.find("single-precision storage") != std::string::npos);
  std::smatch m;
  REQUIRE(std::regex_search(message, m, std::regex("a record of at most ([0-9]+) steps")));
  const int fitting = std::stoi(m[1]);
  CHECK(fitting > 150);  // about half the record, less the solver's share
  CHECK(fitting < 200);
  opt.steps = fitting;
  CHECK_NOTHROW(bem::ConvolutionHistory(panels, opt));  // what the message offers does fit
  // Single storage halves the history: the full record then fits in a budget that double refuses.
  opt.steps = 400;
  opt.memory_budget_bytes = unlimited.bytes_required() * 6 / 10 + unlimited.bytes_solver();
  CHECK_THROWS_AS(bem::ConvolutionHistory(panels, opt), ResourceError);
  opt.storage = bem::CoefficientStorage::single_precision;
  CHECK_NOTHROW(bem::ConvolutionHistory(panels, opt));
}

TEST_CASE("limits: --memory-limit sizes and the MemAvailable default", "[cli][limits]") {
  CHECK(cli::memory_budget("512M").bytes == std::size_t{512} << 20);
  CHECK(cli::memory_budget("8G").bytes == std::size_t{8} << 30);
  CHECK(cli::memory_budget("1.5GiB").bytes == std::size_t{3} << 29);
  CHECK(cli::memory_budget("4096").bytes == 4096);
  CHECK(cli::memory_budget("2kb").bytes == 2048);
  for (const char* bad : {"lots", "-1G", "0", "5X", "G", "1e30"}) {
    INFO(bad);
    CHECK_THROWS_AS(cli::memory_budget(bad), ParameterError);
  }
  const cli::MemoryBudget available = cli::memory_budget("");
  CHECK(available.bytes > (std::size_t{64} << 20));  // this machine has more than 64 MiB free
  CHECK(available.source.find("MemAvailable") != std::string::npos);
}

TEST_CASE("limits: seakeep run is refused over --memory-limit and runs with --single-storage", "[cli][limits]") {
  // 16 × 4 panels per side at Fn 0.2 for 8 s: a 31.9 MB double history (15.9 MB single), 2.4 MB more.
  const std::vector<std::string> small = {"time.duration=8.0", "output.transient=0", "hull.panels_length=16",
                                          "hull.panels_girth=4"};
  const fs::path refused = scratch("refused"), single = scratch("single"), bad = scratch("bad");
  CHECK(run_cli(fig06, small, refused, "--memory-limit 25M") == 9);
  const std::string err = slurp(refused / "stderr.txt");
  INFO(err);
  CHECK(err.find("budget of 25.0 MiB") != std::string::npos);
  CHECK(err.find("--memory-limit 25M") != std::string::npos);
  CHECK(err.find("--single-storage") != std::string::npos);
  CHECK_FALSE(fs::exists(refused / "run" / "timeseries.csv"));
  CHECK(run_cli(fig06, small, single, "--memory-limit 25M --single-storage") == 0);
  CHECK(fs::exists(single / "run" / "summary.json"));
  CHECK(run_cli(fig06, small, bad, "--memory-limit lots") == 2);
  CHECK(slurp(bad / "stderr.txt").find("--memory-limit 'lots'") != std::string::npos);
}

TEST_CASE("limits: a level-3 run whose past-surface history would not fit is refused before the first step",
          "[cli][limits][level3][heavy]") {
  // fig06 (Wigley, Fn 0.2) at level 3 on 12 × 3 panels per side (72 panels, 24 waterline segments at
  // speed) for 9 s at dt 0.3: 31 stored surfaces (the harmonic summary needs one encounter period, 6 s).
  const std::vector<std::string> small = {"level=3", "time.duration=9.0", "time.dt=0.3", "output.transient=0",
                                          "hull.panels_length=12", "hull.panels_girth=3"};
  const cli::Level3Memory estimate = cli::level3_memory(72, 24, 30);
  // Per surface at least the doubles the solver keeps: points and strengths of the 96 sources (4 each)
  // and 15 per panel (density, 4 corners, near distance, radius): 1464 doubles.
  CHECK(estimate.per_step >= 1464 * sizeof(double));
  CHECK(estimate.per_step < 1464 * sizeof(double) * 12 / 10);  // the rest is small beside them
  CHECK(estimate.history == 31 * estimate.per_step);
  CHECK(estimate.matrices == 2 * 4 * 72 * 72 * sizeof(double));  // 324 KiB
  // With the reference far history (nonlinear.reference_lag): one lag's coefficients a step, 4 × 72 × 96
  // doubles, and the 96 lumped strengths.
  const cli::Level3Memory referenced = cli::level3_memory(72, 24, 30, true);
  CHECK(referenced.per_step >= estimate.per_step + (4 * 72 * 96 + 96) * sizeof(double));
  CHECK(referenced.per_step < estimate.per_step + (4 * 72 * 96 + 96) * sizeof(double) + 64);
  const std::size_t budget = 644 * 1024;                           // --memory-limit 644K
  CHECK(estimate.total() > budget);
  const fs::path refused = scratch("level3_refused"), offered = scratch("level3_offered"), generous = scratch("level3_generous");
  CHECK(run_cli(fig06, small, refused, "--memory-limit 644K") == 9);
  const std::string err = slurp(refused / "stderr.txt");
  INFO(err);
  CHECK(err.find("history of past wetted surfaces") != std::string::npos);
  CHECK(err.find("31 surfaces of 72 panels and 24 waterline segments") != std::string::npos);
  CHECK(err.find(fmt::format("{} bytes each", estimate.per_step)) != std::string::npos);
  CHECK(err.find("budget of 0.6 MiB (--memory-limit 644K)") != std::string::npos);
  CHECK_FALSE(fs::exists(refused / "run" / "timeseries.csv"));  // before the first step and any output
  // What the message offers at this mesh fits, and one step more would not: that many steps run
  // under the same budget.
  std::smatch m;
  REQUIRE(std::regex_search(err, m, std::regex("at 72 panels at most ([0-9]+) steps")));
  const int fitting = std::stoi(m[1]);
  CHECK(cli::level3_memory(72, 24, fitting).total() <= budget);
  CHECK(cli::level3_memory(72, 24, fitting + 1).total() > budget);
  CHECK(fitting >= 20);
  CHECK(fitting < 30);
  std::vector<std::string> shorter = small;
  shorter[1] = fmt::format("time.duration={:.1f}", 0.3 * fitting);
  CHECK(run_cli(fig06, shorter, offered, "--memory-limit 644K") == 0);
  // And the panels it offers for the 30 steps fit them.
  REQUIRE(std::regex_search(err, m, std::regex("for 30 steps at most ([0-9]+) panels")));
  const long panels = std::stol(m[1]);
  CHECK(panels < 72);
  CHECK(cli::level3_memory(panels, std::lround(static_cast<double>(panels) / 3.0), 30).total() <= budget);
  // A generous budget runs the whole case.
  CHECK(run_cli(fig06, small, generous, "--memory-limit 1G") == 0);
  CHECK(fs::exists(generous / "run" / "summary.json"));
}

TEST_CASE("limits: the reference far history is counted for one of each mirror pair where the solver keeps only those",
          "[cli][limits][level3]") {
  // The Wigley's mean wetted mesh, 12 × 3 panels a side (72 panels, all off y = 0, in 36 mirror pairs).
  geometry::PanelisationOptions options;
  options.panels_length = 12;
  options.panels_girth = 3;
  const geometry::PanelMesh mean = geometry::panelise_wetted(geometry::WigleyHull(), options);
  REQUIRE(mean.panel_count() == 72);
  // 30 steps: 72² · 30² / 2 = 2.3e6 kernel evaluations, beyond the automatic rule's 5e5, so the kernel
  // table and with it the mirrored sums (bem::BodyNonlinearOptions::mirror_symmetry).
  CHECK(forces::uses_kernel_table(forces::KernelChoice::automatic, 72, 30));
  CHECK(cli::level3_reference_rows(mean, 30) == 36);
  // 9 steps: 2.1e5 evaluations, the exact kernel, whose sums take every row.
  CHECK_FALSE(forces::uses_kernel_table(forces::KernelChoice::automatic, 72, 9));
  CHECK(cli::level3_reference_rows(mean, 9) == 72);
  // A mesh that is not symmetric: one panel moved 1 mm across.
  geometry::PanelMesh skewed = mean;
  skewed.centroids(5, 1) += 1e-3;
  CHECK(cli::level3_reference_rows(skewed, 30) == 72);
  // Per step, the coefficients of one lag: 4 × rows × (panels + segments) doubles.
  const cli::Level3Memory all = cli::level3_memory(72, 24, 30, true);
  const cli::Level3Memory mirrored = cli::level3_memory(72, 24, 30, true, 36);
  CHECK(all.reference_rows == 72);
  CHECK(mirrored.reference_rows == 36);
  CHECK(all.per_step - mirrored.per_step == 4 * 36 * 96 * sizeof(double));
  CHECK(cli::level3_memory(72, 24, 30, false, 36).per_step == cli::level3_memory(72, 24, 30).per_step);
}
