// SPDX-License-Identifier: Apache-2.0
// A regular head-sea surface elevation for the re-panelisation tests of tests/geometry.
#pragma once

#include <cmath>

#include <seakeep/core/constants.hpp>
#include <seakeep/geometry/panelise.hpp>

namespace seakeep::geometry_test {

/// A head wave of length λ and amplitude A (travelling towards −x) at phase ε.
inline geometry::SurfaceElevation head_wave(double length, double amplitude, double phase) {
  const double k = 2.0 * pi / length;
  return [k, amplitude, phase](double x, double) { return amplitude * std::cos(-k * x + phase); };
}

}  // namespace seakeep::geometry_test
