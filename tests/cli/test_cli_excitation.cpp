// SPDX-License-Identifier: Apache-2.0
// The contract of `seakeep excitation` (CSV omega,heading_deg,mode,re,im,abs,phase_deg per unit
// wave amplitude) and of --wamit on `seakeep radiation` and `seakeep excitation`: values that
// could be wrong (heave against Hulme through the energy relation, symmetry, phase), the WAMIT
// files as HydroDyn reads them, and clear errors for bad input.
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <seakeep/core/constants.hpp>
#include <seakeep/core/error.hpp>

#include "commands.hpp"

#include "cli_files.hpp"

using namespace seakeep;
using namespace seakeep::cli;
namespace fs = std::filesystem;
using seakeep::cli_test::slurp;

namespace {

constexpr double rho = 1025.0;
constexpr double g = 9.81;

std::vector<std::vector<double>> numeric_rows(std::istream& in) {
  std::vector<std::vector<double>> out;
  std::string line;
  while (std::getline(in, line)) {
    for (char& c : line) c = c == ',' ? ' ' : c;  // CSV or WAMIT's blank-separated columns
    std::istringstream s(line);
    std::vector<double> r;
    double v = 0.0;
    while (s >> v) r.push_back(v);
    if (!r.empty()) out.push_back(r);
  }
  return out;
}

}  // namespace

TEST_CASE("excitation CSV: header, six modes per frequency, heave against Hulme through the energy relation", "[cli][heavy]") {
  // Hemisphere a = 1 m, about 100 panels, waves travelling to +x (heading 0), ka = 0.5 and 1.0.
  // Reference: Hulme's (1982) B33 with B33 = ω³|X3|²/(2ρg³) gives |X3| = √(4π b/(3 ka))/π ρgπa²
  // (b = B33/(ρω 2/3 πa³)): 0.5365 and 0.3247 at ka 0.5 and 1.0; tolerance 6 % on this coarse
  // mesh (measured −3.6 % and −3.9 % on --panels 100, −4.7 % and −5.0 % on 64; on the 144-panel
  // grid of tests/bem/test_excitation.cpp −1.6 % and −1.8 %).
  ExcitationArgs args;
  args.hull = "hemisphere:radius=1";
  args.omega = fmt::format("{},{}", std::sqrt(0.5 * g), std::sqrt(1.0 * g));
  args.heading = 0.0;
  args.panels = 100;
  args.dt = 0.064;        // 0.2 √(a/g)
  args.duration = 16.0;   // the packet (ω_p 2.65 rad/s) has passed by 6.4 s
  args.progress = false;
  std::ostringstream out;
  REQUIRE(run_excitation(args, out) == 0);
  std::istringstream in(out.str());
  std::string header;
  std::getline(in, header);
  CHECK(header == "omega,heading_deg,mode,re,im,abs,phase_deg");
  const auto rows = numeric_rows(in);
  REQUIRE(rows.size() == 12u);
  const double reference[2] = {0.5365, 0.3247};
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const auto& row = rows[r];
    REQUIRE(row.size() == 7u);
    CHECK(row[1] == 0.0);
    CHECK(static_cast<int>(row[2]) == static_cast<int>(r % 6) + 1);
    const std::complex<double> x(row[3], row[4]);
    CHECK(row[5] == Approx(std::abs(x)).epsilon(1e-9));
    if (std::abs(x) > 0.0) CHECK(std::abs(std::remainder(row[6] - std::arg(x) * 180.0 / pi, 360.0)) < 1e-6);
  }
  for (std::size_t f = 0; f < 2; ++f) {
    const auto& surge = rows[6 * f];
    const auto& sway = rows[6 * f + 1];
    const auto& heave = rows[6 * f + 2];
    const double x3 = heave[5] / (rho * g * pi);
    INFO("ka " << (f == 0 ? 0.5 : 1.0) << ": |X3| " << x3 << " ρgπa², Hulme via energy " << reference[f]);
    CHECK(std::abs(x3 / reference[f] - 1.0) < 0.06);
    CHECK(sway[5] < 1e-6 * surge[5]);  // port–starboard symmetry
    // Surge follows the horizontal acceleration under the crest: it leads the elevation by about 90°.
    CHECK(std::abs(surge[6] - 90.0) < 15.0);
  }
}

TEST_CASE("excitation and radiation --wamit write .3 and .1 files that read back to the CSV values", "[cli]") {
  const fs::path dir = fs::temp_directory_path() / "seakeep_cli_wamit";
  fs::create_directories(dir);
  const std::string prefix = (dir / "hemi").string();
  const std::string exe = SEAKEEP_CLI_EXE;
  const std::string omega = fmt::format("{},{}", std::sqrt(0.5 * g), std::sqrt(1.0 * g));
  REQUIRE(std::system((exe + " excitation hemisphere:radius=1 --panels 64 --dt 0.064 --duration 8 --heading 180 --omega " + omega + " --wamit " +
                       prefix + " > " + (dir / "x.csv").string() + " 2> /dev/null")
                          .c_str()) == 0);
  REQUIRE(std::system((exe + " radiation hemisphere:radius=1 --panels 64 --duration 6 --omega " + omega + " --wamit " +
                       prefix + " > " + (dir / "ab.csv").string() + " 2> /dev/null")
                          .c_str()) == 0);
  // .3: PER BETA I Mod Pha Re Im, X/(ρ g A L^m), L = 1 m.
  std::istringstream x_csv(slurp(dir / "x.csv"));
  std::string header;
  std::getline(x_csv, header);
  const auto x = numeric_rows(x_csv);
  std::ifstream three(prefix + ".3");
  const auto w3 = numeric_rows(three);
  REQUIRE(w3.size() == 12u);
  REQUIRE(x.size() == 12u);
  for (std::size_t r = 0; r < 12; ++r) {
    REQUIRE(w3[r].size() == 7u);
    CHECK(w3[r][0] == Approx(2.0 * pi / x[r][0]).epsilon(1e-6));
    CHECK(w3[r][1] == 180.0);
    CHECK(w3[r][2] == x[r][2]);
    const double scale = rho * g;  // L = 1 m: ρ g L² and ρ g L³ alike
    CHECK(w3[r][5] * scale == Approx(x[r][3]).margin(1e-6 * x[r][5] + 1e-9));
    CHECK(w3[r][6] * scale == Approx(x[r][4]).margin(1e-6 * x[r][5] + 1e-9));
  }
  // .1: the two limits (36 rows each, A only), then PER I J A/(ρL^k) B/(ρL^k ω) for each ω.
  std::istringstream ab_csv(slurp(dir / "ab.csv"));
  std::getline(ab_csv, header);
  const auto ab = numeric_rows(ab_csv);
  std::ifstream one(prefix + ".1");
  const auto w1 = numeric_rows(one);
  REQUIRE(w1.size() == 4u * 36u);
  CHECK(w1[0][0] == -1.0);
  CHECK(w1[36][0] == 0.0);
  for (std::size_t r = 0; r < 72; ++r) CHECK(w1[r].size() == 4u);
  std::map<std::pair<int, int>, double> a_inf;
  for (std::size_t r = 36; r < 72; ++r) a_inf[{static_cast<int>(w1[r][1]), static_cast<int>(w1[r][2])}] = w1[r][3];
  // A33∞ of the hemisphere is about ρπa³/3 (64 panels: a few % low).
  CHECK(a_inf[{3, 3}] == Approx(pi / 3.0).epsilon(0.08));
  for (std::size_t r = 0; r < 72; ++r) {
    const auto& row = w1[72 + r];
    const auto& csv = ab[r];
    REQUIRE(row.size() == 5u);
    CHECK(row[0] == Approx(2.0 * pi / csv[0]).epsilon(1e-6));
    CHECK(row[1] == csv[1]);
    CHECK(row[2] == csv[2]);
    const double scale = rho;  // L = 1 m
    CHECK(row[3] * scale == Approx(csv[3]).margin(1e-6 * std::abs(csv[3]) + 1e-3));
    CHECK(row[4] * scale * csv[0] == Approx(csv[4]).margin(1e-6 * std::abs(csv[4]) + 1e-3));
  }
  fs::remove_all(dir);
}

TEST_CASE("excitation: bad input names the value and what is valid", "[cli]") {
  auto message = [](ExcitationArgs args) {
    args.progress = false;
    std::ostringstream out;
    try {
      run_excitation(args, out);
    } catch (const seakeep::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  ExcitationArgs args;
  args.hull = "hemisphere:radius=1";
  args.omega = "1,2";
  args.panels = 64;
  ExcitationArgs wide = args;
  wide.omega = "0.1,5";
  CHECK_THAT(message(wide), Catch::Contains("a ratio of 50") && Catch::Contains("at most 10:1"));
  ExcitationArgs bad_list = args;
  bad_list.omega = "1,x";
  CHECK_THAT(message(bad_list), Catch::Contains("'x' is not a positive number"));
  ExcitationArgs coarse = args;
  coarse.dt = 0.5;
  CHECK_THAT(message(coarse), Catch::Contains("--dt 0.5 s is too coarse") && Catch::Contains("at most 0.25 s"));
  ExcitationArgs short_run = args;
  short_run.duration = 1.0;
  CHECK_THAT(message(short_run), Catch::Contains("duration 1 s ends before the wave packet"));
  ExcitationArgs heading = args;
  heading.heading = std::nan("");
  CHECK_THAT(message(heading), Catch::Contains("--heading nan"));
  ExcitationArgs ulen = args;
  ulen.wamit = "x";
  ulen.wamit_length = -1.0;
  CHECK_THAT(message(ulen), Catch::Contains("--wamit-ulen -1"));
  // Through the executable: a clear message and a non-zero exit status.
  const std::string exe = SEAKEEP_CLI_EXE;
  CHECK(std::system((exe + " excitation hemisphere:radius=1 --omega 0.1,5 --heading 0 > /dev/null 2>&1").c_str()) != 0);
  CHECK(std::system((exe + " excitation hemisphere:radius=1 --omega 1 > /dev/null 2>&1").c_str()) != 0);  // no heading
}
