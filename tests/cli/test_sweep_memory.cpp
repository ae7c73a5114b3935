// SPDX-License-Identifier: Apache-2.0
// `seakeep sweep --memory-limit` (issue 8, "limits are explicit"): the cases that run at once share
// the machine's budget. Two cases of 128 panels × 81 steps each need 32.5 MiB (the budget check of
// `seakeep run`, lib/cli/limits.cpp): under a 50 MiB sweep budget they are refused at two at a
// time (25 MiB each: status error, exit 9, with run's numbers) and run at one at a time (50 MiB).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <sys/wait.h>

#include "cli_files.hpp"

namespace fs = std::filesystem;
using seakeep::cli_test::read_text;
using seakeep::cli_test::slurp;

namespace {

const std::string source_dir = fs::path(SEAKEEP_DATA_DIR).parent_path().string();

/// `seakeep sweep` of two 8 s cases of the fig06 case on 16 × 4 panels per side; returns the exit status.
int sweep(const fs::path& dir, const std::string& options) {
  std::ofstream(dir / "sweep.toml") << "base = \"" << source_dir << "/examples/cases/fig06_wigley_fn020_wl12_ka008.toml\"\n"
                                    << "[matrix]\nwave.length_ratio = [1.2, 1.0]\ntime.duration = [8.0]\n"
                                    << "output.transient = [0.0]\nhull.panels_length = [16]\nhull.panels_girth = [4]\n";
  const std::string command = "OMP_NUM_THREADS=1 \"" + std::string(SEAKEEP_CLI_EXE) + "\" sweep \"" +
                              (dir / "sweep.toml").string() + "\" --quiet --out \"" + (dir / "out").string() + "\" " +
                              options + " > \"" + (dir / "log.txt").string() + "\" 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

const char* first_case = "wl1.2_dur8_transient0_nl16_ng4";

}  // namespace

TEST_CASE("sweep: the cases running at once share --memory-limit", "[cli][sweep][limits][heavy]") {
  const fs::path two = seakeep::cli_test::scratch("sweep_memory", "two_at_a_time");
  CHECK(sweep(two, "--jobs 2 --memory-limit 50M") == 5);  // some cases failed
  const std::string log = slurp(two / "log.txt");
  INFO(log);
  CHECK(log.find("memory budget 25.0 MiB a case: 50.0 MiB (--memory-limit 50M) over 2 cases at a time") != std::string::npos);
  const std::string error = read_text(two / "out" / "cases" / first_case / "error.txt");
  CHECK(error.find("status: error (exit status 9)") != std::string::npos);
  CHECK(error.find("32.5 MiB in all, over the budget of 25.0 MiB") != std::string::npos);
  // The budget is not part of the case's command: a case re-run alone has the machine to itself,
  // and --resume does not see a changed command when the machine's memory changed.
  CHECK(slurp(two / "out" / "cases" / first_case / "command.txt").find("--memory-limit") == std::string::npos);

  const fs::path one = seakeep::cli_test::scratch("sweep_memory", "one_at_a_time");
  CHECK(sweep(one, "--jobs 1 --memory-limit 50M") == 0);
  CHECK(slurp(one / "log.txt").find("memory budget 50.0 MiB a case") != std::string::npos);
  CHECK(fs::exists(one / "out" / "cases" / first_case / "summary.json"));

  const fs::path bad = seakeep::cli_test::scratch("sweep_memory", "bad");
  CHECK(sweep(bad, "--memory-limit lots") == 2);
  CHECK(slurp(bad / "log.txt").find("--memory-limit 'lots'") != std::string::npos);
}
