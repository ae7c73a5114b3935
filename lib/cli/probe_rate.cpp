// SPDX-License-Identifier: Apache-2.0
#include "probe_rate.hpp"

#include <cmath>

namespace seakeep::cli {

double ProbeRate::update(double phi, double t, double fallback) {
  double rate = fallback;
  const double dt1 = t - t_[0], dt2 = t_[0] - t_[1];
  if (!std::isnan(phi_[0]) && dt1 > 0.0) {
    if (!std::isnan(phi_[1]) && std::abs(dt1 - dt2) <= 1e-9 * dt1) {
      rate = (3.0 * phi - 4.0 * phi_[0] + phi_[1]) / (2.0 * dt1);
    } else {
      rate = (phi - phi_[0]) / dt1;
    }
  }
  phi_[1] = phi_[0];
  t_[1] = t_[0];
  phi_[0] = phi;
  t_[0] = t;
  return rate;
}

void ProbeRate::save(StateWriter& w) const {
  for (int k = 0; k < 2; ++k) {
    w.put(phi_[k]);
    w.put(t_[k]);
  }
}

void ProbeRate::restore(StateReader& r) {
  for (int k = 0; k < 2; ++k) {
    phi_[k] = r.get_double();
    t_[k] = r.get_double();
  }
}

}  // namespace seakeep::cli
