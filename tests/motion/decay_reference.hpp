// SPDX-License-Identifier: Apache-2.0
#pragma once
// Zero crossings and extremes of one degree of freedom of a free-decay record, for the decay tests.
#include <cmath>
#include <cstddef>
#include <vector>

#include <seakeep/motion/simulation.hpp>

namespace seakeep::motion::test {

struct CrossingsAndExtremes {
  std::vector<double> crossings;  ///< times of the zero crossings (linear between samples) [s]
  std::vector<double> extremes;   ///< |value| at each extreme (parabola through three samples)
};

inline CrossingsAndExtremes crossings_and_extremes(const std::vector<TimeSample>& samples, int dof) {
  CrossingsAndExtremes out;
  for (std::size_t i = 1; i + 1 < samples.size(); ++i) {
    const double a = samples[i].displacement[dof], b = samples[i + 1].displacement[dof];
    if ((a < 0.0) != (b < 0.0)) out.crossings.push_back(samples[i].t + (samples[i + 1].t - samples[i].t) * a / (a - b));
    const double p = samples[i - 1].displacement[dof];
    if ((a - p) * (b - a) < 0.0) {
      const double denom = p - 2.0 * a + b;
      const double s = 0.5 * (p - b) / denom;
      out.extremes.push_back(std::abs(a - 0.25 * (p - b) * s));
    }
  }
  return out;
}

}  // namespace seakeep::motion::test
