// SPDX-License-Identifier: Apache-2.0
#include "green_eval.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <istream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include <seakeep/green/transient.hpp>

namespace seakeep::cli {

namespace {

/// Parses one whole token as a double; false when any character is left over or nothing parses.
bool parse_number(const std::string& token, double& value) {
  const char* begin = token.c_str();
  char* end = nullptr;
  errno = 0;
  value = std::strtod(begin, &end);
  return end != begin && *end == '\0' && errno != ERANGE;
}

/// Checks one data line; on failure returns the reason (empty when good).
std::string parse_line(const std::string& line, double& R, double& Z, double& t) {
  std::istringstream tokens(line);
  std::vector<std::string> fields;
  std::string token;
  while (tokens >> token) fields.push_back(token);
  if (fields.size() != 3) {
    return fmt::format("expected three numbers 'R Z t', found {} field{}", fields.size(),
                       fields.size() == 1 ? "" : "s");
  }
  double v[3];
  const char* names[3] = {"R", "Z", "t"};
  for (int i = 0; i < 3; ++i) {
    if (!parse_number(fields[i], v[i])) return fmt::format("{} = '{}' is not a number (or out of double range)", names[i], fields[i]);
    if (!std::isfinite(v[i])) return fmt::format("{} = {} is not a finite number", names[i], fields[i]);
  }
  R = v[0];
  Z = v[1];
  t = v[2];
  if (R < 0.0) return fmt::format("R = {} must be >= 0 (horizontal distance)", fields[0]);
  if (Z > 0.0) return fmt::format("Z = {} must be <= 0 (Z = z + zeta, both points in the fluid)", fields[1]);
  if (t < 0.0) return fmt::format("t = {} must be >= 0 (time lag t - tau)", fields[2]);
  if (R == 0.0 && Z == 0.0 && t > 0.0) {
    return "R = Z = 0 with t > 0: the Green function is singular there (r0 = 0)";
  }
  return {};
}

}  // namespace

int run_green_eval(std::istream& in, std::ostream& out, std::ostream& err, double g) {
  if (!(g > 0.0) || !std::isfinite(g)) {
    err << fmt::format("green-eval: --g {} must be a positive finite acceleration [m/s^2]\n", g);
    return 2;
  }
  out << "R,Z,t,Gf,Gf_t,dGft_dR,dGft_dZ\n";
  std::string line;
  long line_number = 0;
  int status = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();  // tolerate CRLF input
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    double R = 0.0, Z = 0.0, t = 0.0;
    const std::string reason = parse_line(line, R, Z, t);
    if (!reason.empty()) {
      err << fmt::format("green-eval: line {}: {}\n", line_number, reason);
      status = 1;
      continue;
    }
    const green::TransientGreen v = green::transient_green(R, Z, t, g);
    if (!std::isfinite(v.Gf) || !std::isfinite(v.Gf_t) || !std::isfinite(v.dGft_dR) || !std::isfinite(v.dGft_dZ)) {
      // Gf_t grows like r0^(-3/2) and its derivatives like r0^(-5/2) towards R = Z = 0: points
      // closer than about 1e-120 m overflow double precision (found by fuzzing).
      err << fmt::format("green-eval: line {}: R = {}, Z = {} is so close to the singular point R = Z = 0 that "
                         "the kernel overflows double precision (r0 = {:.3g} m); give points farther apart\n",
                         line_number, R, Z, std::hypot(R, Z));
      status = 1;
      continue;
    }
    out << fmt::format("{:.15g},{:.15g},{:.15g},{:.15g},{:.15g},{:.15g},{:.15g}\n", R, Z, t, v.Gf, v.Gf_t,
                       v.dGft_dR, v.dGft_dZ);
  }
  return status;
}

}  // namespace seakeep::cli
