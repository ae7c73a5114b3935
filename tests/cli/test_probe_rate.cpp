// SPDX-License-Identifier: Apache-2.0
// rw2's ∂φ/∂t at levels 3–4 (lib/cli/probe_rate.hpp): φ fitted at one fixed point of re-panelised
// meshes and differenced over the samples, against the analytic rate of a field linear in space.
#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

#include <seakeep/core/state_archive.hpp>

#include "probe_rate.hpp"

namespace {

using seakeep::Index;
using seakeep::Points;
using seakeep::Vec3;

/// Collocation points of a panelised strip of the plane y = 1 (x in [−5, 5], z in [−3, 0]) with nx × nz
/// panels, shifted by `offset` along x: a mesh that changes count and spacing from sample to sample.
struct Sample {
  Points points, normals;
};

Sample strip(int nx, int nz, double offset) {
  Sample s;
  s.points.resize(nx * nz, 3);
  s.normals.resize(nx * nz, 3);
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < nz; ++j) {
      const Index k = i * nz + j;
      s.points.row(k) << -5.0 + (i + 0.5) * 10.0 / nx + offset, 1.0, -3.0 + (j + 0.5) * 3.0 / nz;
      s.normals.row(k) << 0.0, 1.0, 0.0;
    }
  return s;
}

/// φ = sin(ω t) (1 + 0.3 x + 0.2 z): its rate at a fixed point is ω cos(ω t) (1 + 0.3 x + 0.2 z).
double field(const Vec3& x, double t, double omega) { return std::sin(omega * t) * (1.0 + 0.3 * x.x() + 0.2 * x.z()); }

Index nearest(const Points& p, const Vec3& q) {
  Index best = 0;
  for (Index i = 1; i < p.rows(); ++i)
    if ((p.row(i).transpose() - q).norm() < (p.row(best).transpose() - q).norm()) best = i;
  return best;
}

}  // namespace

TEST_CASE("ProbeRate: the fitted potential's BDF2 rate at a fixed point on meshes that change every sample",
          "[cli][probe]") {
  const double omega = 1.0, dt = 0.05;
  const Vec3 probe(4.6, 1.0, 0.0);
  seakeep::cli::ProbeRate rate;
  seakeep::cli::ProbeRate restored;
  double worst = 0.0, worst_nearest = 0.0;
  for (int n = 0; n <= 60; ++n) {
    const double t = n * dt;
    // 10, 11 or 9 panels along, 4 or 5 down, shifted by up to ±0.35 m: the panel nearest the probe
    // changes from sample to sample, as on a re-panelised hull.
    const Sample s = strip(10 + (n % 3 == 1) - (n % 3 == 2), 4 + (n % 2), 0.35 * std::sin(1.7 * n));
    Eigen::VectorXd phi(s.points.rows()), rate_at_panels(s.points.rows());
    for (Index i = 0; i < s.points.rows(); ++i) {
      phi[i] = field(s.points.row(i).transpose(), t, omega);
      rate_at_panels[i] = omega * std::cos(omega * t) * (1.0 + 0.3 * s.points(i, 0) + 0.2 * s.points(i, 2));
    }
    const Index k = nearest(s.points, probe);
    const double got = rate.update(s.points, s.normals, phi, k, t, rate_at_panels[k]);
    const Vec3 p = rate.point();
    const double exact = omega * std::cos(omega * t) * (1.0 + 0.3 * p.x() + 0.2 * p.z());
    if (n == 0) {
      CHECK(got == rate_at_panels[k]);  // the fallback until a second sample exists
      CHECK((p - s.points.row(k).transpose()).norm() == 0.0);
    }
    if (n >= 2) worst = std::max(worst, std::abs(got - exact));
    // The nearest panel's own (exact) rate is the rate at another point at every sample: what the
    // panel values' rw2 would give.
    worst_nearest = std::max(worst_nearest, std::abs(rate_at_panels[k] - exact));
    if (n == 30) {  // a checkpoint: the restored estimator continues bit for bit
      seakeep::StateWriter w;
      rate.save(w);
      const std::string bytes = w.bytes();
      seakeep::StateReader r(bytes, "probe-rate test");
      restored.restore(r);
      CHECK(r.at_end());
    }
    if (n > 30) CHECK(restored.update(s.points, s.normals, phi, k, t, 0.0) == got);
  }
  // The fit is exact for a linear field, so what is left is BDF2's truncation, at most the third time
  // derivative's size times dt^2/3.
  const Vec3 p = rate.point();
  const double bdf2 = omega * omega * omega * dt * dt / 3.0 * (1.0 + 0.3 * p.x() + 0.2 * p.z());
  INFO("worst rate error " << worst << " (BDF2 bound " << bdf2 << "); the nearest panel's rate is off by up to "
                           << worst_nearest);
  CHECK(worst <= 1.01 * bdf2);
  CHECK(worst_nearest > 0.05);
}
