// SPDX-License-Identifier: Apache-2.0
// WAMIT .1 and .3 files read back the way OpenFAST HydroDyn reads them (list-directed, then
// redimensionalised with ρ L^k, ρ L^k ω and ρ g L^m), so that the round trip recovers SI values.
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <seakeep/core/constants.hpp>
#include <seakeep/core/error.hpp>
#include <seakeep/io/wamit.hpp>

using namespace seakeep;

namespace {

std::vector<std::vector<double>> rows(const std::string& text) {
  std::vector<std::vector<double>> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::vector<double> r;
    double v = 0.0;
    while (s >> v) r.push_back(v);
    if (!r.empty()) out.push_back(r);
  }
  return out;
}

Mat6 pattern(double base) {
  Mat6 m;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) m(i, j) = base * (1.0 + i) * (2.0 + j) * ((i + j) % 3 == 0 ? -1.0 : 1.0);
  }
  return m;
}

}  // namespace

TEST_CASE("WAMIT .1: limits first (PER -1, 0), then PER I J A/(rho L^k) B/(rho L^k w)", "[io][wamit]") {
  io::WamitRadiation data;
  data.omega = {0.5, 2.0};
  data.added_mass = {pattern(1.0e4), pattern(2.0e4)};
  data.damping = {pattern(3.0e3), pattern(4.0e3)};
  data.added_mass_zero = pattern(5.0e4);
  data.added_mass_infinite = pattern(6.0e4);
  const io::WamitScales scales{1000.0, 9.80665, 2.5};
  std::ostringstream out;
  io::write_wamit_1(out, data, scales);
  const auto r = rows(out.str());
  REQUIRE(r.size() == 4u * 36u);
  for (std::size_t n = 0; n < r.size(); ++n) {
    const auto block = n / 36;
    const int i = static_cast<int>(r[n][1]), j = static_cast<int>(r[n][2]);
    REQUIRE((i >= 1 && i <= 6 && j >= 1 && j <= 6));
    const int k = 3 + (i > 3) + (j > 3);
    const double dim = scales.rho * std::pow(scales.length, k);
    if (block < 2) {
      REQUIRE(r[n].size() == 4u);  // added mass only at the limits
      CHECK(r[n][0] == (block == 0 ? -1.0 : 0.0));
      const Mat6& a = block == 0 ? *data.added_mass_zero : *data.added_mass_infinite;
      CHECK(r[n][3] * dim == Approx(a(i - 1, j - 1)).epsilon(1e-6));
    } else {
      REQUIRE(r[n].size() == 5u);
      const std::size_t f = block - 2;
      const double w = data.omega[f];
      CHECK(r[n][0] == Approx(2.0 * pi / w).epsilon(1e-6));
      CHECK(r[n][3] * dim == Approx(data.added_mass[f](i - 1, j - 1)).epsilon(1e-6));
      CHECK(r[n][4] * dim * w == Approx(data.damping[f](i - 1, j - 1)).epsilon(1e-6));
    }
  }
  CHECK(io::wamit_radiation_exponent(1, 1) == 3);
  CHECK(io::wamit_radiation_exponent(3, 5) == 4);
  CHECK(io::wamit_radiation_exponent(6, 2) == 4);
  CHECK(io::wamit_radiation_exponent(4, 6) == 5);
}

TEST_CASE("WAMIT .3: PER BETA I Mod Pha(deg) Re Im of X/(rho g A L^m), frequency-major", "[io][wamit]") {
  io::WamitExcitation data;
  data.omega = {0.8, 1.6, 3.2};
  data.heading_deg = {0.0, 180.0};
  data.modes = {true, false, true, false, true, false};
  for (std::size_t h = 0; h < 2; ++h) {
    std::vector<io::Force6c> per_frequency;
    for (std::size_t f = 0; f < 3; ++f) {
      io::Force6c x;
      const auto fd = static_cast<double>(f), hd = static_cast<double>(h);
      for (int j = 0; j < 6; ++j) x(j) = std::polar(1.0e5 * (1.0 + j + fd), 0.3 * (j + 1) - 1.7 * hd + 0.5 * fd);
      per_frequency.push_back(x);
    }
    data.force.push_back(per_frequency);
  }
  const io::WamitScales scales{1025.0, 9.81, 3.0};
  std::ostringstream out;
  io::write_wamit_3(out, data, scales);
  const auto r = rows(out.str());
  REQUIRE(r.size() == 3u * 2u * 3u);  // frequencies × headings × written modes
  std::size_t n = 0;
  for (std::size_t f = 0; f < 3; ++f) {
    for (std::size_t h = 0; h < 2; ++h) {
      for (int i : {1, 3, 5}) {
        const auto& row = r[n++];
        REQUIRE(row.size() == 7u);
        CHECK(row[0] == Approx(2.0 * pi / data.omega[f]).epsilon(1e-6));
        CHECK(row[1] == data.heading_deg[h]);
        CHECK(static_cast<int>(row[2]) == i);
        const double dim = scales.rho * scales.g * std::pow(scales.length, i <= 3 ? 2 : 3);
        const std::complex<double> x = data.force[h][f](i - 1);
        CHECK(row[3] * dim == Approx(std::abs(x)).epsilon(1e-6));
        CHECK(row[4] == Approx(std::arg(x) * 180.0 / pi).margin(1e-3));
        CHECK(row[5] * dim == Approx(x.real()).epsilon(1e-6).margin(1e-6 * std::abs(x)));
        CHECK(row[6] * dim == Approx(x.imag()).epsilon(1e-6).margin(1e-6 * std::abs(x)));
        // Mod/Pha and Re/Im describe the same number.
        CHECK(row[3] * std::cos(row[4] * pi / 180.0) == Approx(row[5]).margin(1e-5 * row[3]));
      }
    }
  }
}

TEST_CASE("WAMIT writers refuse inconsistent data and unwritable files", "[io][wamit]") {
  io::WamitRadiation data;
  data.omega = {1.0, -2.0};
  data.added_mass = {Mat6::Zero(), Mat6::Zero()};
  data.damping = {Mat6::Zero(), Mat6::Zero()};
  std::ostringstream out;
  CHECK_THROWS_WITH(io::write_wamit_1(out, data), Catch::Contains("frequency -2 rad/s must be positive"));
  data.omega = {1.0};
  CHECK_THROWS_WITH(io::write_wamit_1(out, data), Catch::Contains("1 frequencies but 2 added-mass"));
  data.added_mass.pop_back();
  data.damping.pop_back();
  CHECK_THROWS_WITH(io::write_wamit_1(out, data, {1025.0, 9.81, 0.0}), Catch::Contains("ULEN 0 m must be positive"));
  CHECK_THROWS_AS(io::write_wamit_1("/nonexistent-dir/x.1", data), InputError);
  io::WamitExcitation x;
  x.omega = {1.0};
  x.heading_deg = {0.0, 90.0};
  x.force = {{io::Force6c::Zero()}};
  CHECK_THROWS_WITH(io::write_wamit_3(out, x), Catch::Contains("2 headings but 1 force tables"));
}
