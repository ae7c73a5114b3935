// SPDX-License-Identifier: Apache-2.0
// `seakeep green-eval` contract: header, 15 significant digits, comments/blank lines, and every
// malformed-line case (error names the line, no row printed, non-zero status).
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <seakeep/green/transient.hpp>

#include "green_eval.hpp"

namespace {

struct Run {
  int status;
  std::string out, err;
};

Run run(const std::string& input, double g = 9.81) {
  std::istringstream in(input);
  std::ostringstream out, err;
  const int status = seakeep::cli::run_green_eval(in, out, err, g);
  return {status, out.str(), err.str()};
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream ss(text);
  std::string line;
  while (std::getline(ss, line)) lines.push_back(line);
  return lines;
}

std::vector<double> fields_of(const std::string& row) {
  std::vector<double> v;
  std::istringstream ss(row);
  std::string field;
  while (std::getline(ss, field, ',')) v.push_back(std::stod(field));
  return v;
}

const char* const header = "R,Z,t,Gf,Gf_t,dGft_dR,dGft_dZ";

}  // namespace

TEST_CASE("green-eval writes the header and one row per data line", "[cli][green]") {
  const Run r = run("# a comment\n\n2 -1 0.8\n   \n  # indented comment\n5\t-0.5\t7\n0 -3 4\r\n");
  CHECK(r.status == 0);
  CHECK(r.err.empty());
  const auto lines = lines_of(r.out);
  REQUIRE(lines.size() == 4);
  CHECK(lines[0] == header);
  const double in[3][3] = {{2, -1, 0.8}, {5, -0.5, 7}, {0, -3, 4}};
  for (int i = 0; i < 3; ++i) {
    const auto v = fields_of(lines[i + 1]);
    REQUIRE(v.size() == 7);
    CHECK(v[0] == in[i][0]);
    CHECK(v[1] == in[i][1]);
    CHECK(v[2] == in[i][2]);
    const auto e = seakeep::green::transient_green(in[i][0], in[i][1], in[i][2], 9.81);
    // 15 significant digits: relative agreement to 1e-14.
    CHECK(v[3] == Approx(e.Gf).epsilon(1e-14));
    CHECK(v[4] == Approx(e.Gf_t).epsilon(1e-14));
    CHECK(v[5] == Approx(e.dGft_dR).epsilon(1e-14));
    CHECK(v[6] == Approx(e.dGft_dZ).epsilon(1e-14));
  }
}

TEST_CASE("green-eval prints values with 15 significant digits", "[cli][green]") {
  const Run r = run("1.5 -2.25 3.1\n");
  const auto lines = lines_of(r.out);
  REQUIRE(lines.size() == 2);
  const auto e = seakeep::green::transient_green(1.5, -2.25, 3.1, 9.81);
  char expected[64];
  std::snprintf(expected, sizeof expected, "%.15g", e.Gf_t);
  CHECK(lines[1].find(std::string(",") + expected + ",") != std::string::npos);
}

TEST_CASE("green-eval definitions: t = 0 is zero, large t gives Gf = 2/r0, g is honoured", "[cli][green]") {
  const auto zero = fields_of(lines_of(run("3 -4 0\n").out).at(1));
  CHECK(zero[3] == 0.0);
  CHECK(zero[4] == 0.0);
  const auto late = fields_of(lines_of(run("3 -4 5000\n").out).at(1));
  CHECK(late[3] == Approx(2.0 / 5.0).epsilon(1e-6));
  // Gf_t = 2 sqrt(g/r0^3) F(mu, t sqrt(g/r0)): with g scaled by 4 and t halved, Gf_t doubles.
  const auto a = fields_of(lines_of(run("3 -4 2\n", 9.81).out).at(1));
  const auto b = fields_of(lines_of(run("3 -4 1\n", 4 * 9.81).out).at(1));
  CHECK(b[4] == Approx(2.0 * a[4]).epsilon(1e-13));
  CHECK(b[3] == Approx(a[3]).epsilon(1e-13));
}

TEST_CASE("green-eval rejects malformed lines by line number, prints nothing for them", "[cli][green]") {
  struct Case {
    const char* line;
    const char* reason;
  };
  const std::vector<Case> cases = {
      {"1 -1", "three numbers"},          {"1 -1 2 3", "three numbers"},   {"a -1 2", "not a number"},
      {"1 -1x 2", "not a number"},        {"1 0.5 2", "Z = 0.5"},          {"-1 -1 2", "R = -1"},
      {"1 -1 -0.1", "t = -0.1"},          {"nan -1 2", "finite"},          {"1 NaN 2", "finite"},
      {"1 -1 inf", "finite"},             {"0 0 1", "singular"},           {"1,-1,2", "three numbers"},
      {"1 -1 1e999", "not a number"},
      {"1e-94 0 3", "overflows double precision"},  // found by fuzzing: r0 = 1e-94 m
  };
  for (const Case& c : cases) {
    INFO("input line: " << c.line);
    // The bad line is line 3, between a comment and a good line, followed by another good line.
    const Run r = run(std::string("# header comment\n2 -1 0.5\n") + c.line + "\n4 -2 1\n");
    CHECK(r.status != 0);
    CHECK(r.err.find("line 3") != std::string::npos);
    CHECK(r.err.find(c.reason) != std::string::npos);
    const auto lines = lines_of(r.out);
    REQUIRE(lines.size() == 3);  // header + the two good lines, nothing for the bad one
    CHECK(fields_of(lines[1])[0] == 2.0);
    CHECK(fields_of(lines[2])[0] == 4.0);
  }
}

TEST_CASE("green-eval accepts the boundary values and rejects a bad g", "[cli][green]") {
  const Run ok = run("0 -1 1\n1 0 1\n1 -1 0\n0 0 0\n1 -0 1\n");
  CHECK(ok.status == 0);
  CHECK(lines_of(ok.out).size() == 6);
  for (double g : {0.0, -9.81, std::nan(""), HUGE_VAL}) {
    const Run bad = run("1 -1 1\n", g);
    CHECK(bad.status == 2);
    CHECK(bad.out.empty());
    CHECK(bad.err.find("--g") != std::string::npos);
  }
  const Run empty = run("");
  CHECK(empty.status == 0);
  CHECK(empty.out == std::string(header) + "\n");
}
