// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: `seakeep green-eval` input (lines "R Z t"). Its contract is per line: every
// data line gives one CSV row of finite values or one "line N: reason" message, nothing throws,
// and the status is 0 (all good) or 1 (some rejected).
#include <cmath>
#include <sstream>
#include <string>

#include "fuzz_common.hpp"
#include "green_eval.hpp"

namespace {

long count_lines(const std::string& text) {
  long n = 0;
  for (char c : text) n += c == '\n' ? 1 : 0;
  return n;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::istringstream in(input);
  std::ostringstream out, err;
  int status = -1;
  try {
    status = seakeep::cli::run_green_eval(in, out, err, 9.81);
  } catch (const std::exception& e) {
    seakeep::fuzz::contract_violation("green-eval threw", e.what());
  }
  if (status != 0 && status != 1) seakeep::fuzz::contract_violation("green-eval", "status not 0 or 1");
  // Data lines: not blank, first non-blank character not '#' (the reader's rule, restated).
  std::istringstream lines(input);
  std::string line;
  long data_lines = 0;
  while (std::getline(lines, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first != std::string::npos && line[first] != '#') ++data_lines;
  }
  const std::string rows = out.str();
  const long produced = count_lines(rows) - 1 + count_lines(err.str());
  if (produced != data_lines) seakeep::fuzz::contract_violation("green-eval", "a data line gave no row and no message");
  if ((status == 1) != !err.str().empty()) seakeep::fuzz::contract_violation("green-eval", "status disagrees with messages");
  // Every value written is a finite number.
  std::istringstream csv(rows);
  std::getline(csv, line);  // header
  while (std::getline(csv, line)) {
    std::istringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) {
      if (!std::isfinite(std::strtod(field.c_str(), nullptr))) {
        seakeep::fuzz::contract_violation("green-eval", ("non-finite value in row: " + line).c_str());
      }
    }
  }
  return 0;
}
