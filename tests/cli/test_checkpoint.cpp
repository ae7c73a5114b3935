// SPDX-License-Identifier: Apache-2.0
// `seakeep run --checkpoint-every N`, `--stop-after N`, Ctrl-C and `--resume` end to end: a run
// stopped at a step drawn at random and resumed writes the same timeseries.csv, byte for byte, and
// the same summary.json (but its wall time) as the uninterrupted run; SIGINT to the executable
// writes a checkpoint and exits 130, and the resumed run again equals the uninterrupted one; a
// checkpoint of another case or level is refused; levels 3 and 4 resume to the same bytes as well.
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

#include <seakeep/core/error.hpp>
#include <seakeep/core/state_archive.hpp>

#include "cli_files.hpp"
#include "run_case.hpp"

namespace fs = std::filesystem;
using seakeep::cli_test::read_text;
using namespace seakeep;

namespace {

fs::path fresh_dir(const std::string& name) { return seakeep::cli_test::scratch("test_ckpt", name); }

/// summary.json without what measures the process rather than the run (wall time, peak memory).
std::string summary_without_wall_time(const fs::path& dir) {
  return std::regex_replace(read_text(dir / "summary.json"), std::regex("\"(wall_time_s|peak_memory_mib)\": [^,]*,"), "");
}

/// The Wigley hull, coarse, in a regular head wave at level `level`: 110 steps of 0.15 s.
std::string case_text(int level, double duration) {
  return "title = \"checkpoint\"\nlevel = " + std::to_string(level) +
         "\n[hull]\nname = \"wigley\"\npanels_length = 8\npanels_girth = 3\n"
         "[wave]\ntype = \"regular\"\nlength_ratio = 1.2\nsteepness = 0.04\n"
         "[time]\ndt = 0.15\nduration = " + std::to_string(duration) + "\nramp = 5.0\n[output]\ntransient = 5.0\n";
}

fs::path write_case(const fs::path& dir, const std::string& text) {
  const fs::path path = dir / "case.toml";
  std::ofstream(path) << text;
  return path;
}

cli::RunArgs args_for(const fs::path& case_file, const fs::path& out) {
  cli::RunArgs a;
  a.case_file = case_file.string();
  a.out = out.string();
  a.progress = false;
  a.quiet = true;
  return a;
}

}  // namespace

TEST_CASE("seakeep run: stopped at a random step and resumed, the outputs equal the uninterrupted run's",
          "[cli][checkpoint][heavy]") {
  const fs::path root = fresh_dir("random");
  for (const int level : {1, 2}) {
    const fs::path case_file = write_case(root, case_text(level, 16.5));
    std::ostringstream log;
    const fs::path full = root / ("full" + std::to_string(level));
    REQUIRE(cli::run_case(args_for(case_file, full), log) == 0);

    std::mt19937 draw(static_cast<unsigned>(1213 + level));
    const int stop = std::uniform_int_distribution<int>(2, 105)(draw);
    INFO("level " << level << ", stopped after step " << stop);
    const fs::path part = root / ("part" + std::to_string(level));
    cli::RunArgs first = args_for(case_file, part);
    first.checkpoint_every = 9;
    first.stop_after = stop;
    REQUIRE(cli::run_case(first, log) == cli::exit_interrupted);
    REQUIRE(fs::exists(cli::checkpoint_path(part.string())));
    CHECK_FALSE(fs::exists(part / "summary.json"));
    CHECK_FALSE(fs::exists(fs::path(cli::checkpoint_path(part.string()) + ".tmp")));
    // The series so far: the header and the samples 0 … stop.
    const std::string head = read_text(part / "timeseries.csv");
    CHECK(std::count(head.begin(), head.end(), '\n') == stop + 2);
    // Rows beyond the checkpoint (as a run killed later would leave) are cut back on resume.
    std::ofstream(part / "timeseries.csv", std::ios::app) << "9,9,9\n";

    cli::RunArgs second = args_for(case_file, part);
    second.resume = true;
    second.checkpoint_every = 9;
    REQUIRE(cli::run_case(second, log) == 0);
    CHECK(read_text(part / "timeseries.csv") == read_text(full / "timeseries.csv"));
    CHECK(summary_without_wall_time(part) == summary_without_wall_time(full));
    CHECK_FALSE(fs::exists(cli::checkpoint_path(part.string())));  // a finished run leaves none
  }
}

TEST_CASE("seakeep run at levels 3 and 4: stopped at a random step and resumed, the outputs equal the uninterrupted run's",
          "[cli][checkpoint][level3][heavy]") {
  const fs::path root = fresh_dir("random_level3");
  for (const int level : {3, 4}) {
    // 30 steps of 0.3 s on 6 × 2 panels a side (the harmonic summary over the whole run).
    const fs::path case_file = write_case(root, case_text(level, 9.0));
    const std::vector<std::string> overrides{"time.dt=0.3", "output.transient=0", "hull.panels_length=6",
                                             "hull.panels_girth=2"};
    std::ostringstream log;
    const fs::path full = root / ("full" + std::to_string(level));
    cli::RunArgs whole = args_for(case_file, full);
    whole.overrides = overrides;
    whole.vtk_every = 7;
    REQUIRE(cli::run_case(whole, log) == 0);

    std::mt19937 draw(static_cast<unsigned>(1214 + level));
    const int stop = std::uniform_int_distribution<int>(2, 28)(draw);
    INFO("level " << level << ", stopped after step " << stop);
    const fs::path part = root / ("part" + std::to_string(level));
    cli::RunArgs first = args_for(case_file, part);
    first.overrides = overrides;
    first.vtk_every = 7;
    first.checkpoint_every = 4;
    first.stop_after = stop;
    REQUIRE(cli::run_case(first, log) == cli::exit_interrupted);
    REQUIRE(fs::exists(cli::checkpoint_path(part.string())));
    CHECK_FALSE(fs::exists(part / "summary.json"));

    cli::RunArgs second = args_for(case_file, part);
    second.overrides = overrides;
    second.vtk_every = 7;
    second.resume = true;
    REQUIRE(cli::run_case(second, log) == 0);
    CHECK(read_text(part / "timeseries.csv") == read_text(full / "timeseries.csv"));
    // The summary (the bounds of every step's re-panelised mesh included) but the process's times.
    const std::regex times("\"(wall_time_s|peak_memory_mib|[a-z]+_s)\": [^,}]*[,}]");
    CHECK(std::regex_replace(read_text(part / "summary.json"), times, "") ==
          std::regex_replace(read_text(full / "summary.json"), times, ""));
    // The VTK files written after the resume are the uninterrupted run's, byte for byte.
    CHECK(read_text(part / "run.pvd") == read_text(full / "run.pvd"));
    const std::string last = "vtk/hull_000028.vtp";
    REQUIRE(fs::exists(full / last));
    CHECK(read_text(part / last) == read_text(full / last));
    CHECK_FALSE(fs::exists(cli::checkpoint_path(part.string())));
  }
}

TEST_CASE("seakeep run --resume: a checkpoint of another case or level, or none, is refused",
          "[cli][checkpoint]") {
  const fs::path root = fresh_dir("refuse");
  const fs::path case_file = write_case(root, case_text(1, 6.0));
  std::ostringstream log;
  cli::RunArgs first = args_for(case_file, root / "out");
  first.stop_after = 5;
  REQUIRE(cli::run_case(first, log) == cli::exit_interrupted);

  cli::RunArgs other = args_for(case_file, root / "out");
  other.resume = true;
  other.overrides = {"wave.steepness=0.05"};
  CHECK_THROWS_WITH(cli::run_case(other, log), Catch::Contains("--set values") && Catch::Contains("without --resume"));
  // Single-precision coefficients round the memory sums otherwise: not the same run either.
  cli::RunArgs single = args_for(case_file, root / "out");
  single.resume = true;
  single.single_storage = true;
  CHECK_THROWS_WITH(cli::run_case(single, log), Catch::Contains("--single-storage") && Catch::Contains("without --resume"));
  cli::RunArgs none = args_for(case_file, root / "empty");
  none.resume = true;
  CHECK_THROWS_WITH(cli::run_case(none, log), Catch::Contains("there is no checkpoint") && Catch::Contains("--checkpoint-every"));
  // A damaged file: the header of a checkpoint and nothing else.
  const std::string bytes = read_file_bytes(cli::checkpoint_path((root / "out").string()));
  write_file_atomically(cli::checkpoint_path((root / "out").string()), bytes.substr(0, 40));
  cli::RunArgs damaged = args_for(case_file, root / "out");
  damaged.resume = true;
  CHECK_THROWS_WITH(cli::run_case(damaged, log), Catch::Contains("truncated"));

  // A level-3 checkpoint is refused at level 4 (another --set value), and at level 3 by another
  // seakeep's format.
  const fs::path level3 = write_case(root, case_text(3, 3.0));
  cli::RunArgs l3 = args_for(level3, root / "l3");
  l3.overrides = {"time.dt=0.3", "output.transient=0"};
  l3.stop_after = 4;
  REQUIRE(cli::run_case(l3, log) == cli::exit_interrupted);
  cli::RunArgs l4 = l3;
  l4.stop_after = 0;
  l4.resume = true;
  l4.overrides.push_back("level=4");
  CHECK_THROWS_WITH(cli::run_case(l4, log), Catch::Contains("--set values") && Catch::Contains("without --resume"));
  const std::string ckpt = cli::checkpoint_path((root / "l3").string());
  std::string older = read_file_bytes(ckpt);
  // The format number, an integer (tag 'I', 8 bytes) right after the "seakeep checkpoint" string.
  const std::string magic = "seakeep checkpoint";
  const auto at = older.find(magic);
  REQUIRE(at != std::string::npos);
  REQUIRE(older.at(at + magic.size()) == 'I');
  const std::size_t format_at = at + magic.size() + 1;
  std::int64_t format = 0;
  std::memcpy(&format, older.data() + format_at, sizeof format);
  CHECK(format == 4);
  format = 3;
  std::memcpy(older.data() + format_at, &format, sizeof format);
  write_file_atomically(ckpt, older);
  cli::RunArgs l3_resume = l3;
  l3_resume.stop_after = 0;
  l3_resume.resume = true;
  CHECK_THROWS_WITH(cli::run_case(l3_resume, log), Catch::Contains("checkpoint format 3, this seakeep reads format 4"));
}

TEST_CASE("seakeep run: Ctrl-C (SIGINT) or SIGTERM writes a checkpoint and exits 130 or 143, and --resume completes the run",
          "[cli][checkpoint][heavy]") {
  const int signal_number = GENERATE(SIGINT, SIGTERM);
  INFO("signal " << signal_number);
  const fs::path root = fresh_dir(signal_number == SIGINT ? "sigint" : "sigterm");
  const fs::path case_file = write_case(root, case_text(1, 60.0));  // 400 steps: a second or more, not milliseconds
  const fs::path out = root / "out";
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    const std::string c = case_file.string(), o = out.string();
    execl(SEAKEEP_CLI_EXE, SEAKEEP_CLI_EXE, "run", c.c_str(), "--out", o.c_str(), "--quiet", "--checkpoint-every", "20",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // Interrupt once the first periodic checkpoint is there (the run is under way).
  const auto start = std::chrono::steady_clock::now();
  while (!fs::exists(cli::checkpoint_path(out.string())) && std::chrono::steady_clock::now() - start < std::chrono::seconds(60)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  REQUIRE(kill(pid, signal_number) == 0);
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == (signal_number == SIGINT ? cli::exit_interrupted : cli::exit_terminated));
  CHECK(WEXITSTATUS(status) == 128 + signal_number);
  CHECK_FALSE(fs::exists(out / "summary.json"));

  std::ostringstream log;
  cli::RunArgs resume = args_for(case_file, out);
  resume.resume = true;
  REQUIRE(cli::run_case(resume, log) == 0);
  cli::RunArgs full = args_for(case_file, root / "full");
  REQUIRE(cli::run_case(full, log) == 0);
  CHECK(read_text(out / "timeseries.csv") == read_text(root / "full" / "timeseries.csv"));
  CHECK(summary_without_wall_time(out) == summary_without_wall_time(root / "full"));
}

TEST_CASE("docs/outputs.md documents the checkpoint flags of `seakeep run --help` and the exit status", "[cli][docs][checkpoint]") {
  const std::string docs = read_text(fs::path(SEAKEEP_DATA_DIR) / ".." / "docs" / "outputs.md");
  const std::string readme = read_text(fs::path(SEAKEEP_DATA_DIR) / ".." / "README.md");
  std::string help;
  {
    std::FILE* pipe = popen((std::string(SEAKEEP_CLI_EXE) + " run --help").c_str(), "r");
    REQUIRE(pipe != nullptr);
    char buffer[4096];
    std::size_t got = 0;
    while ((got = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) help.append(buffer, got);
    REQUIRE(pclose(pipe) == 0);
  }
  for (const char* flag : {"--checkpoint-every", "--resume", "--stop-after"}) {
    INFO(flag);
    CHECK(help.find(flag) != std::string::npos);
    CHECK(docs.find(std::string("`") + flag) != std::string::npos);
    CHECK(readme.find(flag) != std::string::npos);
  }
  CHECK(help.find("130") != std::string::npos);
  CHECK(docs.find("| `" + std::to_string(cli::exit_interrupted) + "` |") != std::string::npos);
  CHECK(docs.find("| `" + std::to_string(cli::exit_terminated) + "` |") != std::string::npos);
  CHECK(help.find("143") != std::string::npos);
  CHECK(docs.find("checkpoint.skc") != std::string::npos);
  CHECK(fs::path(cli::checkpoint_path("DIR")).filename() == "checkpoint.skc");
}
