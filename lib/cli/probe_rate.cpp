// SPDX-License-Identifier: Apache-2.0
#include "probe_rate.hpp"

#include <cmath>

#include <seakeep/bem/body_nonlinear_solver.hpp>

namespace seakeep::cli {

double ProbeRate::update(const Points& collocation, const Points& normals, const Eigen::VectorXd& phi,
                         Index nearest, double t, double fallback) {
  if (std::isnan(point_.x())) {
    point_ = collocation.row(nearest).transpose();
    normal_ = normals.row(nearest).transpose();
  }
  const Points target = point_.transpose();
  const Points target_normal = normal_.transpose();
  const double value = bem::carry_to_points(collocation, normals, phi, target, target_normal)(0, 0);
  double rate = fallback;
  const double dt1 = t - t_[0], dt2 = t_[0] - t_[1];
  if (!std::isnan(phi_[0]) && dt1 > 0.0) {
    if (!std::isnan(phi_[1]) && std::abs(dt1 - dt2) <= 1e-9 * dt1) {
      rate = (3.0 * value - 4.0 * phi_[0] + phi_[1]) / (2.0 * dt1);
    } else {
      rate = (value - phi_[0]) / dt1;
    }
  }
  phi_[1] = phi_[0];
  t_[1] = t_[0];
  phi_[0] = value;
  t_[0] = t;
  return rate;
}

void ProbeRate::save(StateWriter& w) const {
  for (int k = 0; k < 3; ++k) {
    w.put(point_[k]);
    w.put(normal_[k]);
  }
  for (int k = 0; k < 2; ++k) {
    w.put(phi_[k]);
    w.put(t_[k]);
  }
}

void ProbeRate::restore(StateReader& r) {
  for (int k = 0; k < 3; ++k) {
    point_[k] = r.get_double();
    normal_[k] = r.get_double();
  }
  for (int k = 0; k < 2; ++k) {
    phi_[k] = r.get_double();
    t_[k] = r.get_double();
  }
}

}  // namespace seakeep::cli
