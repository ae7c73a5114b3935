// SPDX-License-Identifier: Apache-2.0
#include <seakeep/io/wamit.hpp>

#include <cmath>
#include <fstream>
#include <ostream>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <seakeep/core/error.hpp>

namespace seakeep::io {

namespace {

void check_scales(const WamitScales& s) {
  SEAKEEP_VERIFY(std::isfinite(s.rho) && s.rho > 0.0, "WAMIT output: density {} kg/m³ must be positive", s.rho);
  SEAKEEP_VERIFY(std::isfinite(s.g) && s.g > 0.0, "WAMIT output: gravity {} m/s² must be positive", s.g);
  SEAKEEP_VERIFY(std::isfinite(s.length) && s.length > 0.0, "WAMIT output: length scale ULEN {} m must be positive",
                 s.length);
}

void check_frequencies(const std::vector<double>& omega) {
  for (double w : omega) {
    SEAKEEP_VERIFY(std::isfinite(w) && w > 0.0, "WAMIT output: frequency {} rad/s must be positive", w);
  }
}

std::ofstream open(const std::string& path) {
  std::ofstream file(path);
  if (!file) throw InputError(path, 0, fmt::format("cannot open '{}' for writing", path));
  return file;
}

void close(std::ofstream& file, const std::string& path) {
  file.flush();
  if (!file) throw InputError(path, 0, fmt::format("writing '{}' failed", path));
}

}  // namespace

int wamit_radiation_exponent(int i, int j) { return 3 + (i > 3 ? 1 : 0) + (j > 3 ? 1 : 0); }

void write_wamit_1(std::ostream& out, const WamitRadiation& data, const WamitScales& scales) {
  check_scales(scales);
  check_frequencies(data.omega);
  SEAKEEP_VERIFY(data.added_mass.size() == data.omega.size() && data.damping.size() == data.omega.size(),
                 "WAMIT .1: {} frequencies but {} added-mass and {} damping matrices", data.omega.size(),
                 data.added_mass.size(), data.damping.size());
  const auto limit = [&](double per, const Mat6& a) {
    for (int i = 1; i <= 6; ++i) {
      for (int j = 1; j <= 6; ++j) {
        const double scale = scales.rho * std::pow(scales.length, wamit_radiation_exponent(i, j));
        fmt::print(out, "{:14.6E} {:5d} {:5d} {:14.6E}\n", per, i, j, a(i - 1, j - 1) / scale);
      }
    }
  };
  if (data.added_mass_zero) limit(-1.0, *data.added_mass_zero);
  if (data.added_mass_infinite) limit(0.0, *data.added_mass_infinite);
  for (std::size_t f = 0; f < data.omega.size(); ++f) {
    const double w = data.omega[f];
    const double per = 2.0 * pi / w;
    for (int i = 1; i <= 6; ++i) {
      for (int j = 1; j <= 6; ++j) {
        const double scale = scales.rho * std::pow(scales.length, wamit_radiation_exponent(i, j));
        fmt::print(out, "{:14.6E} {:5d} {:5d} {:14.6E} {:14.6E}\n", per, i, j, data.added_mass[f](i - 1, j - 1) / scale,
                   data.damping[f](i - 1, j - 1) / (scale * w));
      }
    }
  }
}

void write_wamit_3(std::ostream& out, const WamitExcitation& data, const WamitScales& scales) {
  check_scales(scales);
  check_frequencies(data.omega);
  SEAKEEP_VERIFY(data.force.size() == data.heading_deg.size(), "WAMIT .3: {} headings but {} force tables",
                 data.heading_deg.size(), data.force.size());
  for (std::size_t h = 0; h < data.force.size(); ++h) {
    SEAKEEP_VERIFY(std::isfinite(data.heading_deg[h]), "WAMIT .3: heading {} deg must be finite", data.heading_deg[h]);
    SEAKEEP_VERIFY(data.force[h].size() == data.omega.size(), "WAMIT .3: heading {} deg has {} forces for {} frequencies",
                   data.heading_deg[h], data.force[h].size(), data.omega.size());
  }
  for (std::size_t f = 0; f < data.omega.size(); ++f) {
    const double per = 2.0 * pi / data.omega[f];
    for (std::size_t h = 0; h < data.heading_deg.size(); ++h) {
      for (int i = 1; i <= 6; ++i) {
        if (!data.modes[static_cast<std::size_t>(i - 1)]) continue;
        const double scale = scales.rho * scales.g * std::pow(scales.length, i <= 3 ? 2 : 3);
        const std::complex<double> x = data.force[h][f](i - 1) / scale;
        fmt::print(out, "{:14.6E} {:12.4f} {:5d} {:14.6E} {:12.4f} {:14.6E} {:14.6E}\n", per, data.heading_deg[h], i,
                   std::abs(x), std::arg(x) * 180.0 / pi, x.real(), x.imag());
      }
    }
  }
}

void write_wamit_1(const std::string& path, const WamitRadiation& data, const WamitScales& scales) {
  std::ofstream file = open(path);
  write_wamit_1(file, data, scales);
  close(file, path);
}

void write_wamit_3(const std::string& path, const WamitExcitation& data, const WamitScales& scales) {
  std::ofstream file = open(path);
  write_wamit_3(file, data, scales);
  close(file, path);
}

}  // namespace seakeep::io
