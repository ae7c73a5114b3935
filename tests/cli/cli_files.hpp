// SPDX-License-Identifier: Apache-2.0
#pragma once
// Files and folders of the command-line tests (tests/cli): the scratch folders the runs write into
// and the files they read back, and `seakeep run` of an example case. One copy for every test file
// of the folder.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>

namespace seakeep::cli_test {

/// The whole file, bytes as written; "" when it cannot be opened (a missing output then fails the
/// comparison that reads it, naming the file's content as empty).
inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

/// The whole file; the test stops here when it does not exist.
inline std::string read_text(const std::filesystem::path& path) {
  INFO("reading " << path.string());
  REQUIRE(std::filesystem::exists(path));
  return slurp(path);
}

/// A fresh, empty folder <temp>/seakeep_<group>_<pid>/<name> (the pid keeps concurrent ctest
/// processes of one build apart).
inline std::filesystem::path scratch(const std::string& group, const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("seakeep_" + group + "_" + std::to_string(getpid())) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// The named columns of a timeseries.csv text, in the order asked.
inline std::vector<std::vector<double>> read_columns(const std::string& csv, const std::vector<std::string>& wanted) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string cell; std::getline(header, cell, ',');) names.push_back(cell);
  std::vector<std::size_t> at;
  for (const auto& w : wanted) {
    const auto it = std::find(names.begin(), names.end(), w);
    REQUIRE(it != names.end());
    at.push_back(static_cast<std::size_t>(it - names.begin()));
  }
  std::vector<std::vector<double>> out(wanted.size());
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::vector<double> v;
    for (std::string cell; std::getline(row, cell, ',');) v.push_back(std::stod(cell));
    for (std::size_t k = 0; k < at.size(); ++k) out[k].push_back(v[at[k]]);
  }
  return out;
}

/// The largest |column| of timeseries.csv from `t_from` on.
inline double largest(const std::string& csv, const std::string& column, double t_from) {
  const auto c = read_columns(csv, {"t", column});
  double m = 0.0;
  for (std::size_t i = 0; i < c[0].size(); ++i) {
    if (c[0][i] >= t_from) m = std::max(m, std::abs(c[1][i]));
  }
  return m;
}

/// `seakeep run` of examples/cases/<case_name> on one OpenMP thread, --quiet, with extra options and
/// --set overrides, into <out>/run (its stderr into <out>/stderr.txt); the exit status (-1 when it
/// did not exit).
inline int run_cli(const std::string& case_name, const std::vector<std::string>& overrides, const std::filesystem::path& out,
                   const std::string& options = "") {
  const std::string source_dir = std::filesystem::path(SEAKEEP_DATA_DIR).parent_path().string();
  std::string command = "OMP_NUM_THREADS=1 \"" + std::string(SEAKEEP_CLI_EXE) + "\" run \"" + source_dir +
                        "/examples/cases/" + case_name + "\" --quiet " + options;
  for (const auto& o : overrides) command += " --set " + o;
  command += " --out \"" + (out / "run").string() + "\" 2> \"" + (out / "stderr.txt").string() + "\"";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace seakeep::cli_test
