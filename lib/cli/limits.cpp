// SPDX-License-Identifier: Apache-2.0
// The memory budget of `seakeep run` (issue 8, "limits are explicit"): --memory-limit, else 90 % of
// the memory the kernel says is available now.
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include <seakeep/core/error.hpp>

#include "run_case.hpp"

namespace seakeep::cli {

namespace {

/// MemAvailable of /proc/meminfo [bytes]; 0 when it cannot be read.
std::size_t available_memory() {
  std::ifstream in("/proc/meminfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("MemAvailable:", 0) != 0) continue;
    std::istringstream fields(line.substr(13));
    double kib = 0.0;
    if (fields >> kib && kib > 0.0) return static_cast<std::size_t>(kib * 1024.0);
  }
  return 0;
}

}  // namespace

MemoryBudget memory_budget(const std::string& memory_limit) {
  constexpr double mib = 1048576.0;
  if (memory_limit.empty()) {
    const std::size_t available = available_memory();
    if (available == 0) return {std::size_t{4} << 30, "the default of 4 GiB (/proc/meminfo unreadable); --memory-limit sets it"};
    const auto bytes = static_cast<std::size_t>(0.9 * static_cast<double>(available));
    return {bytes, fmt::format("90 % of the {:.1f} MiB MemAvailable in /proc/meminfo; --memory-limit sets it",
                               static_cast<double>(available) / mib)};
  }
  // A number with an optional binary unit: K, M, G, T (or KiB, MiB, GiB, TiB; also KB, MB, ...: 1024-based).
  std::size_t end = 0;
  double value = 0.0;
  try {
    value = std::stod(memory_limit, &end);
  } catch (const std::exception&) {
    end = 0;
  }
  std::string unit = memory_limit.substr(end);
  for (auto& ch : unit) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  double scale = 0.0;
  if (unit.empty() || unit == "B") scale = 1.0;
  for (const auto& [prefix, factor] : {std::pair<const char*, double>{"K", 1024.0}, {"M", mib}, {"G", 1024.0 * mib}, {"T", 1048576.0 * mib}}) {
    const std::string p(prefix);
    if (unit == p || unit == p + "B" || unit == p + "IB") scale = factor;
  }
  const double bytes = value * scale;
  if (end == 0 || scale == 0.0 || !std::isfinite(bytes) || bytes < 1.0 || bytes > 1.8e19) {
    throw ParameterError(fmt::format("--memory-limit '{}': give a positive size in bytes or with a unit K, M, G or T "
                                     "(1024-based), e.g. 8G or 512M",
                                     memory_limit));
  }
  return {static_cast<std::size_t>(bytes), fmt::format("--memory-limit {}", memory_limit)};
}

}  // namespace seakeep::cli
