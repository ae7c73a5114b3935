// SPDX-License-Identifier: Apache-2.0
// `seakeep sweep` end to end on tiny cases (the Wigley hull on 8 x 3 panels per side, 48 steps): the
// merged table is byte-identical with 1 and 2 worker processes (and, when seakeep is built with
// MPI, with 1, 2 and 4 ranks under mpirun); a failing case is recorded with its diagnosis and its
// re-run command while the others finish; a sweep killed midway resumes and skips finished cases.
#include <catch2/catch.hpp>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include "cli_files.hpp"

namespace fs = std::filesystem;
using seakeep::cli_test::slurp;

namespace {

// A regular head wave at zero speed, 12 s (more than one period of the λ/L 1.0 wave after the
// transient) in 48 steps.
const char* base_case = R"(title = "sweep test"
level = 1
[hull]
name = "wigley"
panels_length = 8
panels_girth = 3
[wave]
type = "regular"
length_ratio = 1.2
steepness = 0.04
[time]
dt = 0.25
duration = 12.0
ramp = 3.0
[output]
transient = 3.0
)";

// Four matrix cases and a case the run refuses (the time step far beyond the integrator's stability
// bound, which the parser cannot know: `seakeep run` checks it when it sets the simulation up).
const char* sweep_file = R"(base = "base.toml"
title = "test sweep"
[matrix]
wave.heading_deg = [180.0, 150.0]
wave.length_ratio = [1.0, 0.7]
[[case]]
id = "coarse"
time.dt = 6.0
)";

const std::vector<std::string> good_ids{"head180_wl1", "head180_wl0.7", "head150_wl1", "head150_wl0.7"};

/// A fresh folder with base.toml and sweep.toml.
fs::path setup(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("seakeep_test_sweep_run_" + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "base.toml") << base_case;
  std::ofstream(dir / "sweep.toml") << sweep_file;
  return dir;
}

int exit_code(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }

/// `seakeep sweep DIR/sweep.toml --out DIR/OUT ARGS`, stderr to DIR/OUT.log; returns the exit status.
int sweep(const fs::path& dir, const std::string& out, const std::string& args, const std::string& launcher = "") {
  const std::string command = launcher + " \"" + std::string(SEAKEEP_CLI_EXE) + "\" sweep \"" + (dir / "sweep.toml").string() +
                              "\" --out \"" + (dir / out).string() + "\" " + args + " > \"" + (dir / (out + ".log")).string() +
                              "\" 2>&1";
  return exit_code(std::system(command.c_str()));
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

/// The fields of one CSV line (no quoted commas in these tables).
std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  std::string f;
  while (std::getline(in, f, ',')) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

/// Checks a finished sweep.csv of the test sweep: rows in case order, four ok with RAOs, the coarse
/// case recorded as an error.
void check_table(const std::string& csv) {
  const auto rows = lines(csv);
  REQUIRE(rows.size() == 6);
  const auto header = fields(rows[0]);
  REQUIRE(header.size() >= 12);
  CHECK(header[0] == "id");
  CHECK(header[1] == "wave.heading_deg");
  CHECK(header[2] == "wave.length_ratio");
  CHECK(header[3] == "time.dt");
  CHECK(header[4] == "status");
  auto column = [&](const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return i;
    }
    FAIL("no column " << name);
    return std::size_t{0};
  };
  for (std::size_t r = 0; r < 4; ++r) {
    const auto f = fields(rows[r + 1]);
    REQUIRE(f.size() == header.size());
    CHECK(f[0] == good_ids[r]);
    CHECK(f[3] == "0.25");  // not varied by this case: the base file's value
    CHECK(f[4] == "ok");
    const double heave_rao = std::stod(f[column("heave_rao")]);
    CHECK(heave_rao > 0.05);
    CHECK(heave_rao < 3.0);
    CHECK(std::stod(f[column("heave_amplitude")]) / std::stod(f[column("wave_amplitude")]) == Approx(heave_rao).epsilon(1e-6));
    CHECK_FALSE(f[column("pitch_phase_deg")].empty());
    CHECK(f[column("heave_std")].empty());  // regular waves: harmonics, not statistics
  }
  CHECK(fields(rows[1])[1] == "180.0");
  CHECK(fields(rows[3])[1] == "150.0");
  const auto coarse = fields(rows[5]);
  CHECK(coarse[0] == "coarse");
  CHECK(coarse[3] == "6.0");
  CHECK(coarse[4] == "error");
  CHECK(coarse[column("heave_amplitude")].empty());
}

}  // namespace

TEST_CASE("sweep: 1 and 2 jobs give a byte-identical sweep.csv, a failing case is recorded and the others finish",
          "[cli][sweep]") {
  const fs::path dir = setup("jobs");
  CHECK(sweep(dir, "one", "--jobs 1") == 5);  // 5: some case failed
  CHECK(sweep(dir, "two", "--jobs 2") == 5);
  const std::string one = slurp(dir / "one" / "sweep.csv");
  const std::string two = slurp(dir / "two" / "sweep.csv");
  check_table(one);
  CHECK(one == two);
  for (const auto& id : good_ids) {
    CHECK(fs::exists(dir / "two" / "cases" / id / "summary.json"));
    CHECK(fs::exists(dir / "two" / "cases" / id / "timeseries.csv"));
    CHECK_FALSE(fs::exists(dir / "two" / "cases" / id / "error.txt"));
  }
  // The failed case: its diagnosis (the run's own message) and the command that re-runs it alone.
  const fs::path coarse = dir / "two" / "cases" / "coarse";
  CHECK_FALSE(fs::exists(coarse / "summary.json"));
  const std::string error = slurp(coarse / "error.txt");
  CHECK_THAT(error, Catch::Contains("status: error (exit status 2)") && Catch::Contains("diagnosis: seakeep: error:") &&
                        Catch::Contains("re-run alone: seakeep run ") && Catch::Contains("--set time.dt=6.0"));
  const std::string log = slurp(dir / "two.log");
  CHECK_THAT(log, Catch::Contains("5 cases: 4 finished") && Catch::Contains("1 failed") && Catch::Contains("coarse: error:") &&
                      Catch::Contains("re-run alone: seakeep run"));
  // The printed command re-runs the case alone, with the same diagnosis.
  std::string rerun;
  for (const auto& line : lines(error)) {
    if (line.rfind("re-run alone: seakeep ", 0) == 0) rerun = line.substr(std::string("re-run alone: seakeep ").size());
  }
  REQUIRE_FALSE(rerun.empty());
  const int status = exit_code(std::system(("\"" + std::string(SEAKEEP_CLI_EXE) + "\" " + rerun + " 2> \"" +
                                            (dir / "rerun.log").string() + "\"").c_str()));
  CHECK(status == 2);
  CHECK_THAT(error, Catch::Contains(lines(slurp(dir / "rerun.log")).front()));
  // A second sweep into the same folder is refused without --resume.
  CHECK(sweep(dir, "two", "--jobs 2") == 2);
  CHECK_THAT(slurp(dir / "two.log"), Catch::Contains("--resume"));
  fs::remove_all(dir);
}

TEST_CASE("sweep: a sweep killed midway resumes, skipping the finished cases, to the same sweep.csv", "[cli][sweep][heavy]") {
  const fs::path dir = setup("resume");
  CHECK(sweep(dir, "reference", "--jobs 2") == 5);
  const std::string reference = slurp(dir / "reference" / "sweep.csv");
  check_table(reference);

  // Kill the sweep (and its workers: its process group) once a case has finished.
  const fs::path out = dir / "killed";
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    setpgid(0, 0);
    const std::string log = (dir / "killed.log").string();
    std::freopen(log.c_str(), "w", stderr);
    execl(SEAKEEP_CLI_EXE, SEAKEEP_CLI_EXE, "sweep", (dir / "sweep.toml").c_str(), "--out", out.c_str(), "--jobs", "1",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  setpgid(child, child);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  bool some_finished = false;
  while (!some_finished && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    some_finished = fs::exists(out / "cases" / good_ids[0] / "summary.json");
  }
  kill(-child, SIGKILL);
  int st = 0;
  waitpid(child, &st, 0);
  REQUIRE(some_finished);
  CHECK_FALSE(fs::exists(out / "sweep.csv"));
  std::set<std::string> finished;
  for (const auto& id : good_ids) {
    if (fs::exists(out / "cases" / id / "summary.json")) finished.insert(id);
  }
  REQUIRE(finished.size() < good_ids.size());  // killed midway
  const std::string first = slurp(out / "cases" / good_ids[0] / "summary.json");

  CHECK(sweep(dir, "killed", "--jobs 2 --resume") == 5);
  CHECK(slurp(dir / "killed" / "sweep.csv") == reference);
  const std::string log = slurp(dir / "killed.log");
  CHECK_THAT(log, Catch::Contains(std::to_string(finished.size()) + " finished before (skipped)"));
  for (const auto& id : finished) CHECK_THAT(log, !Catch::Contains("] " + id + ":"));  // not run again
  CHECK(slurp(out / "cases" / good_ids[0] / "summary.json") == first);

  // Resuming a finished sweep runs only the failed case again.
  CHECK(sweep(dir, "killed", "--jobs 2 --resume") == 5);
  const std::string again = slurp(dir / "killed.log");
  CHECK_THAT(again, Catch::Contains("4 finished before (skipped); 1 to run") && Catch::Contains("] coarse: error"));
  CHECK(slurp(dir / "killed" / "sweep.csv") == reference);
  // A case whose command changed is not finished: a [set] added to the sweep runs every case again
  // (with the default slam coefficient: the same table).
  std::ofstream(dir / "sweep.toml", std::ios::app) << "[set]\n\"output.slam_coefficient\" = 1.0\n";
  CHECK(sweep(dir, "killed", "--jobs 2 --resume") == 5);
  CHECK_THAT(slurp(dir / "killed.log"), Catch::Contains("5 cases from") && Catch::Contains("; 5 to run"));
  CHECK(slurp(dir / "killed" / "sweep.csv") == reference);
  fs::remove_all(dir);
}

#ifdef SEAKEEP_TEST_MPIEXEC
TEST_CASE("sweep: mpirun with 1, 2 and 4 ranks gives the same sweep.csv as a local sweep", "[cli][sweep][mpi][heavy]") {
  const fs::path dir = setup("mpi");
  CHECK(sweep(dir, "local", "--jobs 2") == 5);
  const std::string local = slurp(dir / "local" / "sweep.csv");
  check_table(local);
  for (const int ranks : {1, 2, 4}) {
    const std::string out = "ranks" + std::to_string(ranks);
    const std::string launcher = std::string("\"") + SEAKEEP_TEST_MPIEXEC + "\" --oversubscribe --allow-run-as-root -n " +
                                 std::to_string(ranks);
    const int status = sweep(dir, out, "", launcher);
    INFO(slurp(dir / (out + ".log")));
    CHECK(status == 5);
    CHECK(slurp(dir / out / "sweep.csv") == local);
    const std::string log = slurp(dir / (out + ".log"));
    CHECK_THAT(log, Catch::Contains("5 cases: 4 finished"));
    if (ranks > 1) CHECK_THAT(log, Catch::Contains("(rank 1)"));  // the workers ran cases
  }
  fs::remove_all(dir);
}
#endif
