// SPDX-License-Identifier: Apache-2.0
// Limits (issue 8): the memory a run needs (the convolution history, the influence matrices and the
// memory sum) is computed before it starts and checked against a budget (--memory-limit, else 90 %
// of MemAvailable); a run over it is refused with the numbers and what would fit (exit status 9).
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <seakeep/bem/convolution_history.hpp>
#include <seakeep/core/watchdog.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/geometry/panelise.hpp>

#include "cli_files.hpp"
#include "run_case.hpp"

namespace fs = std::filesystem;
using seakeep::cli_test::slurp;
using namespace seakeep;

namespace {

const std::string source_dir = fs::path(SEAKEEP_DATA_DIR).parent_path().string();

fs::path scratch(const std::string& name) { return seakeep::cli_test::scratch("limits", name); }

int run_cli(const std::vector<std::string>& overrides, const fs::path& out, const std::string& options) {
  std::string command = "OMP_NUM_THREADS=1 \"" + std::string(SEAKEEP_CLI_EXE) + "\" run \"" + source_dir +
                        "/examples/cases/fig06_wigley_fn020_wl12_ka008.toml\" --quiet " + options;
  for (const auto& o : overrides) command += " --set " + o;
  command += " --out \"" + (out / "run").string() + "\" 2> \"" + (out / "stderr.txt").string() + "\"";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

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
  CHECK(run_cli(small, refused, "--memory-limit 25M") == 9);
  const std::string err = slurp(refused / "stderr.txt");
  INFO(err);
  CHECK(err.find("budget of 25.0 MiB") != std::string::npos);
  CHECK(err.find("--memory-limit 25M") != std::string::npos);
  CHECK(err.find("--single-storage") != std::string::npos);
  CHECK_FALSE(fs::exists(refused / "run" / "timeseries.csv"));
  CHECK(run_cli(small, single, "--memory-limit 25M --single-storage") == 0);
  CHECK(fs::exists(single / "run" / "summary.json"));
  CHECK(run_cli(small, bad, "--memory-limit lots") == 2);
  CHECK(slurp(bad / "stderr.txt").find("--memory-limit 'lots'") != std::string::npos);
}
